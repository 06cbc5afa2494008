#include "python/run_settings.hpp"

#include <atomic>

#include <pybind11/pybind11.h>

#include "core/simd_target.hpp"

namespace springbok::python {

namespace py = pybind11;

namespace {

std::optional<SimdTarget> simd_of(const std::string& name) {
  if (name.empty()) return std::nullopt;
  return parse_simd_target(name, "simd");
}

}  // namespace

Model prepare(Scene& scene, const RunSettings& settings) {
  const SceneOverrides& o = settings.overrides;
  apply_overrides(scene, o, "");
  // a scene is resolved when it is read: again only when its dt or its check changed
  if (o.dt || !o.integrator.empty() || o.allow_unstable_dt) {
    scene.warnings.clear();
    resolve_time_step(scene);
  }
  for (const std::string& warning : scene.warnings)
    if (PyErr_WarnEx(PyExc_UserWarning, warning.c_str(), 2) != 0) throw py::error_already_set();  // warnings as errors
  return build_model(scene.spec);
}

RunOptions run_options(const RunSettings& settings) {
  RunOptions o;
  o.threads = settings.threads;
  o.simd = simd_of(settings.simd);
  return o;
}

BatchOptions batch_options(const RunSettings& settings) {
  BatchOptions o;
  o.threads = settings.threads;
  o.simd = simd_of(settings.simd);
  return o;
}

RunResult run_interruptibly(const Model& model, State& state, RunOptions options) {
  std::atomic<bool> stop{false};
  options.stop = &stop;
  options.progress = [&stop](double) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) stop = true;   // the KeyboardInterrupt stays set
  };
  RunResult result;
  {
    py::gil_scoped_release free;
    result = run(model, state, options);
  }
  if (PyErr_Occurred()) throw py::error_already_set();
  return result;
}

}  // namespace springbok::python
