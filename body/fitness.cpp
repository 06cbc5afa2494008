#include "body/fitness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <utility>

#include "core/batch.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"

namespace springbok {

Fitness Fitness::invalid(std::string cause) {
  Fitness f;
  f.cause = std::move(cause);
  return f;
}

std::string fitness_text(const Fitness& f, const char* unit) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4f %s", f.value, unit);
  return f.valid ? buffer : "invalid";
}

double body_length(const ModelSpec& spec) {
  if (spec.masses.empty()) return 0.0;
  double lo[2] = {spec.masses[0].position[0], spec.masses[0].position[1]};
  double hi[2] = {lo[0], lo[1]};
  for (const MassSpec& m : spec.masses)
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], m.position[a]);
      hi[a] = std::max(hi[a], m.position[a]);
    }
  return std::max(hi[0] - lo[0], hi[1] - lo[1]);
}

namespace {

double thread_seconds(double wall_s, int threads) { return wall_s * std::max(threads, 1); }

// every spec as it is: the settle and the measured phase
std::vector<Fitness> measure_as_given(std::span<const ModelSpec> specs, const FitnessConfig& config,
                                      const BatchOptions& options, std::vector<EvaluationCost>* costs) {
  std::vector<Fitness> out(specs.size());
  std::vector<EvaluationCost> cost(specs.size());

  // 1. build every model for its settle phase; a spec that does not build is invalid
  std::vector<Model> models;
  std::vector<State> states;
  std::vector<std::size_t> which;   // spec index of models[j]
  for (std::size_t i = 0; i < specs.size(); ++i) {
    ModelSpec spec = specs[i];
    spec.sim.duration = config.settle;
    spec.sim.breathing_ramp = config.settle;
    out[i].body_length = body_length(spec);
    if (config.per_body_length && !(out[i].body_length > 0.0)) {
      out[i] = Fitness::invalid("the body has no horizontal extent");
      continue;
    }
    try {
      models.push_back(build_model(spec));
    } catch (const std::exception& e) {
      out[i] = Fitness::invalid(std::string("model: ") + e.what());
      continue;
    }
    states.push_back(initial_state(spec));
    which.push_back(i);
  }

  // 2. settle
  const std::vector<RunResult> settled = run_batch(models, states, options);

  // 3. measure, from the settled states, the models that survived settling
  std::vector<Model> measured;
  std::vector<State> measured_states;
  std::vector<std::size_t> measured_which;
  for (std::size_t j = 0; j < models.size(); ++j) {
    const std::size_t i = which[j];
    cost[i] = {settled[j].steps, thread_seconds(settled[j].wall_s, settled[j].threads)};
    if (settled[j].status == RunStatus::diverged) {
      out[i] = Fitness::invalid("diverged while settling: " + settled[j].cause);
      continue;
    }
    models[j].sim.duration = config.duration;
    measured.push_back(std::move(models[j]));
    measured_states.push_back(std::move(states[j]));
    measured_which.push_back(i);
  }
  const std::vector<Evaluation> evaluations = evaluate_batch(measured, measured_states, options);

  // 4. fitness
  for (std::size_t j = 0; j < evaluations.size(); ++j) {
    Fitness& f = out[measured_which[j]];
    const Evaluation& e = evaluations[j];
    cost[measured_which[j]].steps += e.steps;
    cost[measured_which[j]].thread_s += thread_seconds(e.wall_s, e.threads);
    cost[measured_which[j]].lanes = static_cast<std::uint32_t>(e.lanes);
    cost[measured_which[j]].lane_fill = e.lane_fill;
    if (e.status == RunStatus::diverged) {
      f = Fitness::invalid("diverged: " + e.cause);
      continue;
    }
    if (!std::isfinite(e.displacement)) {
      f = Fitness::invalid("non-finite displacement");
      continue;
    }
    f.valid = true;
    f.distance = e.displacement;
    f.value = config.per_body_length ? e.displacement / f.body_length : e.displacement;
  }
  if (costs) *costs = std::move(cost);
  return out;
}

}  // namespace

std::vector<Fitness> measure_fitness(std::span<const ModelSpec> specs, const FitnessConfig& config,
                                     const BatchOptions& options, std::vector<EvaluationCost>* costs) {
  if (config.robust.empty()) return measure_as_given(specs, config, options, costs);
  // the robot under each perturbation, a spring-noise draw each its own
  std::vector<std::pair<Perturbation, std::uint32_t>> variants;
  for (const Perturbation p : config.robust) {
    const int draws = p == Perturbation::spring_noise ? config.noise_draws : 1;
    for (int d = 0; d < draws; ++d) variants.emplace_back(p, static_cast<std::uint32_t>(d));
  }
  // spec i is all[i * per], its perturbed copies follow it
  const std::size_t per = 1 + variants.size();
  std::vector<ModelSpec> all;
  all.reserve(specs.size() * per);
  for (const ModelSpec& spec : specs) {
    all.push_back(spec);
    for (const auto& [p, draw] : variants) all.push_back(perturbed(spec, p, draw));
  }
  std::vector<EvaluationCost> all_costs;
  const std::vector<Fitness> measured = measure_as_given(all, config, options, &all_costs);
  std::vector<Fitness> out(specs.size());
  std::vector<EvaluationCost> cost(specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const Fitness& given = measured[i * per];
    out[i] = given;
    cost[i] = all_costs[i * per];   // the robot as given: its lanes
    double largest_change = 0.0;    // of the distance, either way [m]
    for (std::size_t v = 1; v < per; ++v) {
      const Fitness& f = measured[i * per + v];
      cost[i].steps += all_costs[i * per + v].steps;
      cost[i].thread_s += all_costs[i * per + v].thread_s;
      if (!out[i].valid) continue;
      if (!f.valid)
        out[i] = Fitness::invalid("under " + std::string(name_of(variants[v - 1].first)) + ": " + f.cause);
      else if (config.robust_rule == RobustRule::symmetric)
        largest_change = std::max(largest_change, std::abs(f.distance - given.distance));
      else if (f.value < out[i].value)
        out[i] = f;
    }
    if (out[i].valid && config.robust_rule == RobustRule::symmetric) {
      out[i].distance = given.distance - largest_change;
      out[i].value = config.per_body_length ? out[i].distance / given.body_length : out[i].distance;
    }
  }
  if (costs) *costs = std::move(cost);
  return out;
}

}  // namespace springbok
