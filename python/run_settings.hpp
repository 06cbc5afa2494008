// What every run from Python takes besides its scene: the command line's
// overrides (dt, duration, integrator, allow_unstable_dt), threads and the
// SIMD target; and running with the GIL released, Ctrl-C stopping the run.
#pragma once

#include <string>

#include "core/batch.hpp"
#include "core/model.hpp"
#include "core/scene.hpp"
#include "core/simulation.hpp"

namespace springbok::python {

struct RunSettings {
  SceneOverrides overrides;
  int threads = 0;     // 0: OpenMP's default
  std::string simd;    // empty: SPRINGBOK_SIMD's, or the widest this CPU runs
};

// Applies the overrides to `scene`, resolves its time step (its warnings
// become Python warnings) and builds its model. Throws SceneError.
Model prepare(Scene& scene, const RunSettings& settings);

RunOptions run_options(const RunSettings& settings);
BatchOptions batch_options(const RunSettings& settings);

// run() with the GIL released. Ctrl-C (SIGINT) ends it within 4096 steps and
// raises KeyboardInterrupt here, the trajectory written up to then.
RunResult run_interruptibly(const Model& model, State& state, RunOptions options);

}  // namespace springbok::python
