#include "study/fitness_fidelity.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "evolution/random.hpp"
#include "study/statistics.hpp"
#include "study/time_step.hpp"

namespace springbok::study {

namespace {

struct Measured {
  std::vector<double> value;   // -inf where invalid
  int invalid = 0;
  double wall_s = 0.0;
};

Measured measure(const std::vector<ModelSpec>& gaits, double dt, const FidelityConfig& config, int repeats) {
  std::vector<ModelSpec> specs;
  specs.reserve(gaits.size());
  for (const ModelSpec& g : gaits) specs.push_back(at_time_step(g, dt));
  BatchOptions batch;
  batch.threads = config.threads;
  Measured m;
  std::vector<double> walls;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Fitness> f = measure_fitness(specs, config.fitness, batch);
    walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (r > 0) continue;  // the same bits every time: only the timing repeats
    for (const Fitness& x : f) {
      m.value.push_back(x.valid ? x.value : -std::numeric_limits<double>::infinity());
      if (!x.valid) ++m.invalid;
    }
  }
  m.wall_s = median(walls);
  return m;
}

}  // namespace

FidelityResult run_fitness_fidelity(const GenomeSpace& space, const FidelityConfig& config) {
  if (config.gaits < 2) throw std::invalid_argument("fitness fidelity: needs at least two gaits");
  if (config.dts.empty()) throw std::invalid_argument("fitness fidelity: no dt to compare");
  if (config.repeats < 1) throw std::invalid_argument("fitness fidelity: repeats must be at least 1");

  // 1. the random gaits, with the config's physics (its dt defines the damping per second)
  std::vector<ModelSpec> gaits;
  for (int g = 0; g < config.gaits; ++g) {
    Rng rng({config.seed, 0, 0, static_cast<std::uint32_t>(g), Stream::initial});
    gaits.push_back(space.decode(space.random(rng)));
  }

  // 2. the reference
  FidelityResult out;
  out.reference_dt = config.reference_dt;
  const Measured ref = measure(gaits, config.reference_dt, config, 1);
  out.reference = ref.value;
  out.reference_wall_s = ref.wall_s;
  out.reference_invalid = ref.invalid;

  // 3. the sweep
  for (double dt : config.dts) {
    const Measured m = measure(gaits, dt, config, config.repeats);
    FidelityRow row;
    row.dt = dt;
    row.spearman = spearman(m.value, ref.value);
    std::vector<double> rel;
    for (std::size_t g = 0; g < gaits.size(); ++g)
      if (std::isfinite(m.value[g]) && std::isfinite(ref.value[g]) && ref.value[g] != 0.0)
        rel.push_back(std::abs(m.value[g] - ref.value[g]) / std::abs(ref.value[g]));
    row.median_rel_error = rel.empty() ? std::numeric_limits<double>::infinity() : median(rel);
    row.invalid = m.invalid;
    row.wall_s = m.wall_s;
    row.within = row.spearman >= config.min_correlation && row.median_rel_error <= config.max_median_error;
    out.rows.push_back(row);
    out.fitness.push_back(m.value);
  }

  // 4. the default: walk up from the finest dt while the bounds hold
  std::vector<std::size_t> order(out.rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return out.rows[a].dt < out.rows[b].dt; });
  const FidelityRow* chosen = nullptr;
  for (std::size_t i : order) {
    if (!out.rows[i].within) break;
    chosen = &out.rows[i];
  }
  const FidelityRow* baseline = nullptr;
  for (const FidelityRow& r : out.rows)
    if (std::abs(r.dt - config.baseline_dt) <= 1e-12 * config.baseline_dt) baseline = &r;
  if (chosen) {
    out.chosen_dt = chosen->dt;
    out.speedup_steps = chosen->dt / config.baseline_dt;
    if (baseline && chosen->wall_s > 0.0) out.speedup_wall = baseline->wall_s / chosen->wall_s;
  }
  return out;
}

}  // namespace springbok::study
