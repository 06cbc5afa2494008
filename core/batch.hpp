// Evaluating many models at once, the call evolution's workers make: each model
// runs from its initial state for its own duration, with the energy ledger off.
// Small models run one unit per thread, largest first, a unit being robots side
// by side in the lanes of the SIMD target's registers (core/lane_schedule.hpp: a
// gait population's bodies, or bodies cut from one grid) or one robot alone; a model
// of parallel_min_springs springs or more runs alone with its loops spread over
// the threads. Each result depends only on its own model and state:
// bit-identical whatever the thread count, the SIMD target, the order of the
// batch and who shares lanes with whom.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/simd_target.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"

namespace springbok {

struct Evaluation {
  RunStatus status = RunStatus::ok;
  std::string cause;            // why it diverged
  double displacement = 0.0;    // horizontal distance of the centre of mass [m]
  Vec3 com_start{}, com_end{};  // [m]
  std::uint64_t steps = 0;
  double wall_s = 0.0;          // wall time of this model's run [s]
  int threads = 1;              // threads it ran on (RunResult::threads)
  std::size_t lanes = 1;        // robots stepped side by side with it (RunResult::lanes)
  double lane_fill = 1.0;       // how full their lanes were
};

struct BatchOptions {
  int threads = 0;                              // 0: OpenMP's default
  std::uint64_t parallel_min_springs = 10000;   // from this size a model runs alone, in parallel
  bool share_lanes = true;                      // small robots side by side in registers
  std::optional<SimdTarget> simd = std::nullopt;  // empty: default_simd_target()
  std::size_t max_lanes = 0;                    // robots per register at most; 0: the target's widest
  // robots of different shapes share lanes while their union is at least this
  // full of real springs (core/lane_schedule.hpp): four robots side by side
  // cost about 1.2 times one alone on AVX2, so 0.4 leaves a margin
  double min_fill = 0.4;
  // robots whose spring orders conflict (each lane then sums some masses in
  // its own order, core/lane_group.hpp) share lanes while their union is this
  // full: at 75%, default.toml's spheres bodies took 14% more instructions
  // than alone (callgrind, generations 0 and 1, AVX2); at 90%, as many
  double min_own_fill = 0.9;
};

// What a step of a body costs, roughly, in units of one spring's force: its
// springs and masses. Orders work largest first here and on the master, which
// sizes the genomes it sends.
inline double step_cost(std::size_t springs, std::size_t masses) {
  return static_cast<double>(springs + masses);
}

// models[i] starts from initial[i]; returns one Evaluation per model, in order.
std::vector<Evaluation> evaluate_batch(std::span<const Model> models,
                                       std::span<const State> initial,
                                       const BatchOptions& options = {});

// The runs under evaluate_batch, for callers that keep the final states: runs
// every model i from states[i] for its duration and leaves its final state there
// (when diverged, the state of the step that was caught), returning what run()
// returns for it.
std::vector<RunResult> run_batch(std::span<const Model> models, std::span<State> states,
                                 const BatchOptions& options = {});

}  // namespace springbok
