#include "core/batch.hpp"

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "core/lane_kernel.hpp"
#include "core/lane_schedule.hpp"

namespace springbok {

namespace {

void check_sizes(std::span<const Model> models, std::size_t states, const char* what) {
  if (models.size() != states)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(models.size()) +
                                " models but " + std::to_string(states) + " states");
}

// Roughly the time a unit takes: its steps times the springs and masses of its
// shape (lanes side by side cost little more than one).
double estimated_cost(const LaneUnit& unit, std::span<const Model> models) {
  const Model& first = models[unit.robots[0]];
  const double step = unit.group ? step_cost(unit.group->union_springs(), unit.group->union_masses())
                                 : step_cost(first.n_springs, first.n_masses);
  return static_cast<double>(run_steps(first)) * step;
}

// Largest first: the threads then end together, on the small ones, instead of
// one thread finishing a large robot while the others wait.
void order_largest_first(std::vector<LaneUnit>& units, std::span<const Model> models) {
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t u = 0; u < units.size(); ++u) order.push_back({-estimated_cost(units[u], models), u});
  std::stable_sort(order.begin(), order.end());
  std::vector<LaneUnit> sorted;
  sorted.reserve(units.size());
  for (const auto& [cost, u] : order) sorted.push_back(std::move(units[u]));
  units = std::move(sorted);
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
    e.threads = r.threads;
    e.lanes = r.lanes;
    e.lane_fill = r.lane_fill;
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
  run_options.threads = options.threads;  // 0: a large model chooses as it goes
  std::vector<RunResult> results(models.size());

  // large models: one at a time, each spread over the threads
  std::vector<std::size_t> small;
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (models[i].n_springs < options.parallel_min_springs) small.push_back(i);
    else results[i] = run(models[i], states[i], run_options);
  }

  // small models: one unit per thread, handed out as threads come free
  const LaneKernels& kernels = lane_kernels(options.simd ? *options.simd : default_simd_target());
  run_options.simd = kernels.target;
  const std::size_t width =
      options.share_lanes ? (options.max_lanes > 0 ? std::min(options.max_lanes, kernels.max_width)
                                                   : kernels.max_width)
                          : 1;
  std::vector<LaneUnit> units =
      plan_lanes(models, states, small, width, options.min_fill, options.min_own_fill);
  order_largest_first(units, models);
  const auto n_units = static_cast<std::int64_t>(units.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::int64_t u = 0; u < n_units; ++u) {
    LaneUnit& unit = units[static_cast<std::size_t>(u)];
    if (!unit.group) {
      results[unit.robots[0]] = run(models[unit.robots[0]], states[unit.robots[0]], run_options);
      continue;
    }
    std::vector<State*> together;
    for (const std::size_t i : unit.robots) together.push_back(&states[i]);
    const std::vector<RunResult> each = unit.group->run(together, run_options, kernels);
    for (std::size_t r = 0; r < unit.robots.size(); ++r) results[unit.robots[r]] = each[r];
  }
  return results;
}

}  // namespace springbok
