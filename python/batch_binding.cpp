// springbok.simulate_batch: many scenes in one call through the batch API
// evolution's workers use (core/batch.hpp): same-shape robots share SIMD
// lanes, the GIL is released, and each result is bit-identical to the scene
// run alone, whatever the threads.
#include <chrono>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "core/batch.hpp"
#include "core/model.hpp"
#include "core/state.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/errors.hpp"
#include "python/run_settings.hpp"

namespace springbok::python {

namespace {

const char* const kBatchDoc = R"(Runs every scene from its initial state for its duration, side by side, with
the energy ledger off: the call evolution's workers make. Returns a dict:
  displacement  (n,) horizontal distance of each centre of mass [m], NaN where diverged
  status        list of "ok" / "diverged"; cause: list of why ("" when ok)
  steps         (n,) steps each ran
  lanes         (n,) robots stepped side by side with each, itself included
  wall_s        the call's wall time [s]; spring_evals_per_s: springs x steps / wall_s
  positions, velocities  lists of (n_masses, 3) final states, when final_state
threads: OpenMP threads (0: OpenMP's default).)";

struct Batch {
  std::vector<Model> models;
  std::vector<State> states;
  double spring_steps = 0.0;
};

Batch prepare_batch(const std::vector<Scene>& scenes, const RunSettings& settings) {
  Batch b;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    Scene scene = scenes[i];
    try {
      b.models.push_back(prepare(scene, settings));
    } catch (const SceneError& e) {
      throw SceneError("scenes[" + std::to_string(i) + "]: " + e.what());
    }
    b.states.push_back(initial_state(scene.spec));
  }
  return b;
}

py::list final_states(const std::vector<State>& states, bool velocities) {
  py::list out;
  for (const State& s : states) {
    std::vector<double> v;
    for (std::size_t i = 0; i < s.size(); ++i)
      velocities ? v.insert(v.end(), {s.vx[i], s.vy[i], s.vz[i]}) : v.insert(v.end(), {s.x[i], s.y[i], s.z[i]});
    out.append(take_array(std::move(v), {static_cast<py::ssize_t>(s.size()), 3}));
  }
  return out;
}

py::dict simulate_batch(const std::vector<Scene>& scenes, const RunSettings& settings, bool share_lanes,
                        bool final_state, bool raise_on_divergence) {
  Batch b = prepare_batch(scenes, settings);
  BatchOptions options = batch_options(settings);
  options.share_lanes = share_lanes;
  std::vector<RunResult> results;
  const auto start = std::chrono::steady_clock::now();
  {
    py::gil_scoped_release free;
    results = run_batch(b.models, b.states, options);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  py::dict out;
  std::vector<double> displacement, steps, lanes;
  py::list status, cause;
  double spring_steps = 0.0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const RunResult& r = results[i];
    const bool diverged = r.status == RunStatus::diverged;
    if (diverged && raise_on_divergence) throw Diverged("scenes[" + std::to_string(i) + "]: " + r.cause, r.t_end);
    displacement.push_back(diverged ? std::numeric_limits<double>::quiet_NaN() : r.displacement);
    steps.push_back(static_cast<double>(r.steps));
    lanes.push_back(static_cast<double>(r.lanes));
    status.append(std::string(run_status_name(r.status)));
    cause.append(r.cause);
    spring_steps += static_cast<double>(b.models[i].n_springs) * static_cast<double>(r.steps);
  }
  const auto n = static_cast<py::ssize_t>(results.size());
  out["displacement"] = take_array(std::move(displacement), {n});
  out["status"] = status;
  out["cause"] = cause;
  out["steps"] = take_array(std::move(steps), {n}).attr("astype")("int64");
  out["lanes"] = take_array(std::move(lanes), {n}).attr("astype")("int64");
  out["wall_s"] = wall;
  out["spring_evals_per_s"] = wall > 0 ? spring_steps / wall : 0.0;
  if (final_state) out["positions"] = final_states(b.states, false), out["velocities"] = final_states(b.states, true);
  return out;
}

}  // namespace

void bind_batch(py::module_& m) {
  m.def(
      "simulate_batch",
      [](const std::vector<Scene>& scenes, std::optional<double> duration, std::optional<double> dt,
         const std::string& integrator, bool allow_unstable_dt, int threads, const std::string& simd, bool share_lanes,
         bool final_state, bool raise_on_divergence) {
        const RunSettings settings{
            {.dt = dt, .duration = duration, .integrator = integrator, .allow_unstable_dt = allow_unstable_dt},
            threads, simd};
        return simulate_batch(scenes, settings, share_lanes, final_state, raise_on_divergence);
      },
      py::arg("scenes"), py::kw_only(), py::arg("duration") = py::none(), py::arg("dt") = py::none(),
      py::arg("integrator") = "", py::arg("allow_unstable_dt") = false, py::arg("threads") = 0,
      py::arg("simd") = "", py::arg("share_lanes") = true, py::arg("final_state") = false,
      py::arg("raise_on_divergence") = false, kBatchDoc);
}

}  // namespace springbok::python
