#include "core/batch.hpp"

#include <omp.h>

#include <cstddef>
#include <stdexcept>

namespace springbok {

namespace {

Evaluation evaluate_one(const Model& model, const State& initial, const RunOptions& options) {
  State state = initial;
  const RunResult r = run(model, state, options);
  Evaluation e;
  e.status = r.status;
  e.cause = r.cause;
  e.displacement = r.displacement;
  e.com_start = r.com_start;
  e.com_end = r.com_end;
  e.steps = r.steps;
  e.wall_s = r.wall_s;
  return e;
}

}  // namespace

std::vector<Evaluation> evaluate_batch(std::span<const Model> models,
                                       std::span<const State> initial,
                                       const BatchOptions& options) {
  if (models.size() != initial.size())
    throw std::invalid_argument("evaluate_batch: " + std::to_string(models.size()) +
                                " models but " + std::to_string(initial.size()) + " states");
  for (std::size_t i = 0; i < models.size(); ++i)
    if (initial[i].size() != models[i].n_masses)
      throw std::invalid_argument("evaluate_batch: state " + std::to_string(i) + " has " +
                                  std::to_string(initial[i].size()) + " masses, its model " +
                                  std::to_string(models[i].n_masses));

  std::vector<Evaluation> results(models.size());
  for_each_model(models, options, [&](std::size_t i, const RunOptions& run_options) {
    results[i] = evaluate_one(models[i], initial[i], run_options);
  });
  return results;
}

void for_each_model(std::span<const Model> models, const BatchOptions& options,
                    const std::function<void(std::size_t i, const RunOptions& run_options)>& job) {
  RunOptions run_options;
  run_options.track_energy = false;
  run_options.parallel_min_springs = options.parallel_min_springs;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  run_options.threads = threads;

  // large models: one at a time, each spread over the threads
  std::vector<std::size_t> small;
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (models[i].n_springs < options.parallel_min_springs) {
      small.push_back(i);
      continue;
    }
    job(i, run_options);
  }

  // small models: one per thread, handed out as threads come free
  const auto n_small = static_cast<std::int64_t>(small.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::int64_t j = 0; j < n_small; ++j) job(small[static_cast<std::size_t>(j)], run_options);
}

}  // namespace springbok
