// `import springbok`: the extension's entry point. Its parts are bound in the
// files named in bindings.hpp; springbok/__init__.py re-exports them.
#include <pybind11/pybind11.h>

#include "core/build_info.hpp"
#include "core/simd_target.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(_springbok, m) {
  using namespace springbok::python;
  m.doc() = "springbok: spring-mass soft robots, simulated and evolved (docs/PYTHON.md)";
  m.attr("__version__") = springbok::build_info().version;
  bind_errors(m);
  bind_scene(m);
  bind_results(m);
  bind_simulate(m);
  bind_batch(m);
  bind_simulation(m);
  bind_genomes(m);
  bind_runs(m);
}
