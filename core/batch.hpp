// Evaluating many models at once, the call evolution's workers make: each model
// runs from its initial state for its own duration, with the energy ledger off.
// Small models run one per thread; a model of parallel_min_springs springs or
// more runs alone with its loops spread over the threads. Each result depends
// only on its own model and state: bit-identical whatever the thread count and
// the order of the batch.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/model.hpp"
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
};

struct BatchOptions {
  int threads = 0;                              // 0: OpenMP's default
  std::uint64_t parallel_min_springs = 10000;   // from this size a model runs alone, in parallel
};

// models[i] starts from initial[i]; returns one Evaluation per model, in order.
std::vector<Evaluation> evaluate_batch(std::span<const Model> models,
                                       std::span<const State> initial,
                                       const BatchOptions& options = {});

// The scheduling under evaluate_batch, for runs that keep their final state:
// calls job(i, run_options) once for every model i, shared out as above, with
// run_options set from options and the energy ledger off. Jobs run
// concurrently, so each may touch only what belongs to its own i.
void for_each_model(std::span<const Model> models, const BatchOptions& options,
                    const std::function<void(std::size_t i, const RunOptions& run_options)>& job);

}  // namespace springbok
