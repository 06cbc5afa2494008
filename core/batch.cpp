#include "core/batch.hpp"

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "core/lane_pair.hpp"

namespace springbok {

namespace {

constexpr std::size_t kAlone = static_cast<std::size_t>(-1);

void check_sizes(std::span<const Model> models, std::size_t states, const char* what) {
  if (models.size() != states)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(models.size()) +
                                " models but " + std::to_string(states) + " states");
}

// The small models as units of work: (i, j) stepped side by side, or (i, kAlone).
// Models of one shape are brought together first, whatever their order.
std::vector<std::pair<std::size_t, std::size_t>> units_of(std::span<const Model> models,
                                                          std::vector<std::size_t> small,
                                                          bool share_lanes) {
  std::vector<std::pair<std::size_t, std::size_t>> units;
  if (share_lanes)
    std::stable_sort(small.begin(), small.end(), [&](std::size_t i, std::size_t j) {
      const Model &a = models[i], &b = models[j];
      return std::tie(a.n_masses, a.n_springs, a.slot_a, a.slot_b) <
             std::tie(b.n_masses, b.n_springs, b.slot_a, b.slot_b);
    });
  for (std::size_t q = 0; q < small.size(); ++q) {
    if (share_lanes && q + 1 < small.size() &&
        can_share_lanes(models[small[q]], models[small[q + 1]])) {
      units.emplace_back(small[q], small[q + 1]);
      ++q;
    } else {
      units.emplace_back(small[q], kAlone);
    }
  }
  return units;
}

}  // namespace

std::vector<Evaluation> evaluate_batch(std::span<const Model> models,
                                       std::span<const State> initial,
                                       const BatchOptions& options) {
  check_sizes(models, initial.size(), "evaluate_batch");
  std::vector<State> states(initial.begin(), initial.end());
  const std::vector<RunResult> runs = run_batch(models, states, options);
  std::vector<Evaluation> results(models.size());
  for (std::size_t i = 0; i < models.size(); ++i) {
    const RunResult& r = runs[i];
    Evaluation& e = results[i];
    e.status = r.status;
    e.cause = r.cause;
    e.displacement = r.displacement;
    e.com_start = r.com_start;
    e.com_end = r.com_end;
    e.steps = r.steps;
    e.wall_s = r.wall_s;
  }
  return results;
}

std::vector<RunResult> run_batch(std::span<const Model> models, std::span<State> states,
                                 const BatchOptions& options) {
  check_sizes(models, states.size(), "run_batch");
  for (std::size_t i = 0; i < models.size(); ++i)
    if (states[i].size() != models[i].n_masses)
      throw std::invalid_argument("run_batch: state " + std::to_string(i) + " has " +
                                  std::to_string(states[i].size()) + " masses, its model " +
                                  std::to_string(models[i].n_masses));

  RunOptions run_options;
  run_options.track_energy = false;
  run_options.parallel_min_springs = options.parallel_min_springs;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  run_options.threads = threads;
  std::vector<RunResult> results(models.size());

  // large models: one at a time, each spread over the threads
  std::vector<std::size_t> small;
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (models[i].n_springs < options.parallel_min_springs) small.push_back(i);
    else results[i] = run(models[i], states[i], run_options);
  }

  // small models: one unit per thread, handed out as threads come free
  const auto units = units_of(models, std::move(small), options.share_lanes);
  const auto n_units = static_cast<std::int64_t>(units.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::int64_t u = 0; u < n_units; ++u) {
    const auto [i, j] = units[static_cast<std::size_t>(u)];
    if (j != kAlone && states[i].t == states[j].t) {
      if (const auto both = run_lane_pair(models[i], models[j], states[i], states[j], run_options)) {
        results[i] = (*both)[0];
        results[j] = (*both)[1];
        continue;
      }
    }
    // alone, or a pair in which a model diverged: run() says where and why
    results[i] = run(models[i], states[i], run_options);
    if (j != kAlone) results[j] = run(models[j], states[j], run_options);
  }
  return results;
}

}  // namespace springbok
