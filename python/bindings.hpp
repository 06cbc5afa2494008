// The parts of the Python module, one function each, called in module.cpp.
#pragma once

#include <pybind11/pybind11.h>

namespace springbok::python {

namespace py = pybind11;

void bind_errors(py::module_& m);       // DivergedError, RunFileError, C++ errors as Python's (errors.cpp)
void bind_scene(py::module_& m);        // Scene (scene_binding.cpp, scene_arrays.cpp)
void bind_results(py::module_& m);      // Result (frames.cpp)
void bind_simulate(py::module_& m);     // simulate (simulate_binding.cpp)
void bind_batch(py::module_& m);        // simulate_batch (batch_binding.cpp)
void bind_simulation(py::module_& m);   // Simulation, step by step (simulation_binding.cpp)
void bind_genomes(py::module_& m);      // load_config, genomes, fitness (genome_binding.cpp)
void bind_runs(py::module_& m);         // open_run (run_binding.cpp)

}  // namespace springbok::python
