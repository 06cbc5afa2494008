// springbok.simulate_batch: many scenes in one call through the batch API
// evolution's workers use (core/batch.hpp): same-shape robots share SIMD
// lanes, the GIL is released, and each result is bit-identical to the scene
// run alone, whatever the threads.
#include <omp.h>

#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "core/batch.hpp"
#include "core/model.hpp"
#include "core/state.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/errors.hpp"
#include "python/frames.hpp"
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
  trajectories  a list of Result, one per robot with a frame every `every` steps,
                when every is given: each robot then runs alone (the same bits),
                the threads sharing the robots out, and its ledger arrays are zero
threads: OpenMP threads (0: OpenMP's default).)";

struct Batch {
  std::vector<Model> models;
  std::vector<State> states;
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
  for (const State& s : states) out.append(velocities ? interleaved(s.vx, s.vy, s.vz) : interleaved(s.x, s.y, s.z));
  return out;
}

// Each robot alone through run(), side by side over the threads, keeping its
// frames: the bits it has in the batch (tested), without sharing registers.
std::vector<RunResult> run_with_frames(Batch& b, const RunSettings& settings, std::uint64_t every,
                                       std::vector<Frames>& frames) {
  for (const Model& m : b.models) frames.emplace_back(m, false);
  std::vector<RunResult> results(b.models.size());
  std::vector<std::string> errors(b.models.size());
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  py::gil_scoped_release free;
#pragma omp parallel for schedule(dynamic) num_threads(threads)
  for (std::size_t i = 0; i < b.models.size(); ++i) {
    RunOptions o = run_options(settings);
    o.track_energy = false;   // as in the batch
    o.observer = &frames[i];
    o.frame_every = every;
    try {
      results[i] = run(b.models[i], b.states[i], o);
    } catch (const std::exception& e) {   // nothing may leave an OpenMP region
      errors[i] = e.what();
    }
  }
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error(e);
  return results;
}

struct BatchRequest {
  bool share_lanes = true, final_state = false, raise_on_divergence = false;
  std::optional<std::uint64_t> every;   // frames of each robot, every so many steps
};

// What a batch returns of its runs, robot by robot.
py::dict report(const Batch& b, const std::vector<RunResult>& results, double wall, bool raise_on_divergence) {
  std::vector<double> displacement;
  std::vector<std::int64_t> steps, lanes;
  py::list status, cause;
  double spring_steps = 0.0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const RunResult& r = results[i];
    const bool diverged = r.status == RunStatus::diverged;
    if (diverged && raise_on_divergence) throw Diverged("scenes[" + std::to_string(i) + "]: " + r.cause, r.t_end);
    displacement.push_back(diverged ? std::numeric_limits<double>::quiet_NaN() : r.displacement);
    steps.push_back(static_cast<std::int64_t>(r.steps));
    lanes.push_back(static_cast<std::int64_t>(r.lanes));
    status.append(std::string(run_status_name(r.status)));
    cause.append(r.cause);
    spring_steps += static_cast<double>(b.models[i].n_springs) * static_cast<double>(r.steps);
  }
  const auto n = static_cast<py::ssize_t>(results.size());
  py::dict out;
  out["displacement"] = take_array(std::move(displacement), {n});
  out["status"] = status;
  out["cause"] = cause;
  out["steps"] = take_array(std::move(steps), {n});
  out["lanes"] = take_array(std::move(lanes), {n});
  out["wall_s"] = wall;
  out["spring_evals_per_s"] = wall > 0 ? spring_steps / wall : 0.0;
  return out;
}

py::dict simulate_batch(const std::vector<Scene>& scenes, const RunSettings& settings, const BatchRequest& request) {
  Batch b = prepare_batch(scenes, settings);
  BatchOptions options = batch_options(settings);
  options.share_lanes = request.share_lanes;
  if (request.every && *request.every == 0) throw std::invalid_argument("every: must be >= 1 (steps between frames)");
  std::vector<RunResult> results;
  std::vector<Frames> frames;
  const auto start = std::chrono::steady_clock::now();
  if (request.every) {
    results = run_with_frames(b, settings, *request.every, frames);
  } else {
    py::gil_scoped_release free;
    results = run_batch(b.models, b.states, options);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  py::dict out = report(b, results, wall, request.raise_on_divergence);
  if (request.final_state) out["positions"] = final_states(b.states, false), out["velocities"] = final_states(b.states, true);
  if (request.every) {
    py::list trajectories;
    for (std::size_t i = 0; i < results.size(); ++i)
      trajectories.append(make_result(b.models[i], results[i], std::move(frames[i])));
    out["trajectories"] = trajectories;
  }
  return out;
}

}  // namespace

void bind_batch(py::module_& m) {
  m.def(
      "simulate_batch",
      [](const std::vector<Scene>& scenes, std::optional<double> duration, std::optional<double> dt,
         const std::string& integrator, bool allow_unstable_dt, int threads, const std::string& simd, bool share_lanes,
         bool final_state, std::optional<std::uint64_t> every, bool raise_on_divergence) {
        const RunSettings settings{
            {.dt = dt, .duration = duration, .integrator = integrator, .allow_unstable_dt = allow_unstable_dt},
            threads, simd};
        return simulate_batch(scenes, settings, {share_lanes, final_state, raise_on_divergence, every});
      },
      py::arg("scenes"), py::kw_only(), py::arg("duration") = py::none(), py::arg("dt") = py::none(),
      py::arg("integrator") = "", py::arg("allow_unstable_dt") = false, py::arg("threads") = 0,
      py::arg("simd") = "", py::arg("share_lanes") = true, py::arg("final_state") = false,
      py::arg("every") = py::none(), py::arg("raise_on_divergence") = false, kBatchDoc);
}

}  // namespace springbok::python
