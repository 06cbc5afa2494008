#include "study/fitness_fidelity.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "body/perturbation.hpp"
#include "body/random.hpp"
#include "study/statistics.hpp"
#include "study/time_step.hpp"

namespace springbok::study {

namespace {

struct Measured {
  std::vector<double> value;   // -inf where invalid
  int invalid = 0;
  double wall_s = 0.0;
};

FidelityRow compare(const Measured& m, const Measured& ref, double dt) {
  FidelityRow row;
  row.dt = dt;
  row.spearman = spearman(m.value, ref.value);
  std::vector<double> rel;
  for (std::size_t g = 0; g < m.value.size(); ++g)
    if (std::isfinite(m.value[g]) && std::isfinite(ref.value[g]) && ref.value[g] != 0.0)
      rel.push_back(std::abs(m.value[g] - ref.value[g]) / std::abs(ref.value[g]));
  row.median_rel_error = rel.empty() ? std::numeric_limits<double>::infinity() : median(rel);
  row.invalid = m.invalid;
  row.wall_s = m.wall_s;
  return row;
}

// The largest dt of the rows that, with every smaller one, passes `within`; null: none.
template <class Within>
const FidelityRow* largest_within(const std::vector<FidelityRow>& rows, Within within) {
  std::vector<const FidelityRow*> order;
  for (const FidelityRow& r : rows) order.push_back(&r);
  std::sort(order.begin(), order.end(), [](const FidelityRow* a, const FidelityRow* b) { return a->dt < b->dt; });
  const FidelityRow* chosen = nullptr;
  for (const FidelityRow* r : order) {
    if (!within(*r)) break;
    chosen = r;
  }
  return chosen;
}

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

  // 3. the chaos floor: the reference again, perturbed far below any physical meaning
  const double saturated = config.floor_noises.empty()
                              ? 0.0
                              : *std::max_element(config.floor_noises.begin(), config.floor_noises.end());
  for (double noise : config.floor_noises)
    for (int d = 0; d < config.floor_draws; ++d) {
      std::vector<ModelSpec> perturbed;
      for (const ModelSpec& g : gaits)
        perturbed.push_back(with_spring_noise(g, noise, config.seed, static_cast<std::uint32_t>(d)));
      FidelityRow row = compare(measure(perturbed, config.reference_dt, config, 1), ref, config.reference_dt);
      row.noise = noise;
      out.floor.push_back(row);
      if (noise != saturated) continue;
      out.floor_spearman = std::min(out.floor_spearman, row.spearman);
      out.floor_median_error = std::max(out.floor_median_error, row.median_rel_error);
    }

  // 4. the sweep
  for (double dt : config.dts) {
    const Measured m = measure(gaits, dt, config, config.repeats);
    FidelityRow row = compare(m, ref, dt);
    row.within = row.spearman >= config.min_correlation && row.median_rel_error <= config.max_median_error;
    out.rows.push_back(row);
    out.fitness.push_back(m.value);
  }

  // 5. the defaults: walk up from the finest dt while the bounds hold
  const FidelityRow* baseline = nullptr;
  for (const FidelityRow& r : out.rows)
    if (std::abs(r.dt - config.baseline_dt) <= 1e-12 * config.baseline_dt) baseline = &r;
  auto speedups = [&](const FidelityRow* chosen, double& dt, double& wall, double& steps) {
    if (!chosen) return;
    dt = chosen->dt;
    steps = chosen->dt / config.baseline_dt;
    if (baseline && chosen->wall_s > 0.0) wall = baseline->wall_s / chosen->wall_s;
  };
  speedups(largest_within(out.rows, [](const FidelityRow& r) { return r.within; }), out.chosen_dt, out.speedup_wall,
           out.speedup_steps);
  if (config.floor_draws > 0 && !config.floor_noises.empty()) {
    // Both statistics of a dt and of the floor are estimates from the same n
    // gaits, so "no worse than the floor" allows two standard errors of their
    // difference (sqrt 2 times one). Spearman: the Fisher z of rho has standard
    // error 1.06 / sqrt(n - 3) (Fieller, Hartley and Pearson 1957), which is
    // (1 - rho^2) 1.06 / sqrt(n - 3) back on rho. Median: for half-normal
    // errors the median's standard error is 0.117 of the median
    // (1 / (2 f(m) sqrt n) with n = 100 gives 0.117; it scales as 1 / sqrt n).
    const double n = static_cast<double>(config.gaits);
    const double rho = out.floor_spearman;
    const double se_rho = (1.0 - rho * rho) * 1.06 / std::sqrt(n - 3.0);
    const double se_median = 1.17 / std::sqrt(n);
    out.floor_spearman_bound = rho - 2.0 * std::sqrt(2.0) * se_rho;
    out.floor_median_bound = out.floor_median_error * (1.0 + 2.0 * std::sqrt(2.0) * se_median);
    speedups(largest_within(out.rows,
                            [&](const FidelityRow& r) {
                              return r.spearman >= out.floor_spearman_bound &&
                                     r.median_rel_error <= out.floor_median_bound;
                            }),
             out.floor_dt, out.floor_speedup_wall, out.floor_speedup_steps);
  }
  return out;
}

}  // namespace springbok::study
