// What springbok.simulate returns: the run's report and its frames as numpy
// arrays (springbok.Result).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "core/simulation.hpp"

namespace springbok::python {

namespace py = pybind11;

// Keeps every frame a run shows it: time, positions, optionally velocities,
// the centre of mass and the energy ledger's terms.
class Frames final : public FrameObserver {
 public:
  Frames(const Model& model, bool velocities);
  void on_frame(const Model& model, const State& state, const LedgerSample& ledger) override;

  bool keep_velocities = false;
  std::size_t masses = 0, count = 0;
  std::vector<double> t, positions, velocities, com;
  std::vector<double> kinetic, gravity, spring, ground, dissipated, actuation;
};

struct SimulationResult {
  RunResult run;
  std::size_t masses = 0, springs = 0;
  double dt = 0.0;
  std::string integrator;
  py::object times, positions, velocities, com, ledger;   // numpy arrays; velocities None unless asked
};

SimulationResult make_result(const Model& model, const RunResult& run, Frames&& frames);

// springbok.Result
void bind_results(py::module_& m);

}  // namespace springbok::python
