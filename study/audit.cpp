#include "study/audit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "body/fitness.hpp"
#include "core/step.hpp"
#include "study/statistics.hpp"
#include "study/time_step.hpp"

namespace springbok::study {

namespace {

struct Variant {
  std::string name, what, sensitive_to;
  std::vector<ModelSpec> specs;  // one, or one per noise draw
};

std::string seconds(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", x);
  return buf;
}

std::string percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f%%", 100.0 * x);
  return buf;
}

}  // namespace

AuditReport run_audit(const ModelSpec& robot, const AuditConfig& config) {
  if (!(config.settle >= 0.0) || !(config.duration > 0.0))
    throw std::invalid_argument("audit: settle must be >= 0 and the measured duration > 0");
  if (config.noise_draws < 1) throw std::invalid_argument("audit: noise_draws must be at least 1");
  if (!(config.tolerance > 0.0)) throw std::invalid_argument("audit: tolerance must be positive");

  // 1. the variants; every one keeps the scene's damping per second
  std::vector<Variant> variants;
  variants.push_back({"dt/4", "dt " + seconds(robot.sim.dt) + " -> " + seconds(robot.sim.dt / 4.0) + ", damping per second held",
                      "integration error", {perturbed(robot, Perturbation::quarter_dt)}});
  const Integrator other = cross_check_integrator(robot.sim.integrator);
  variants.push_back({std::string(integrator_name(other)),
                      std::string(integrator_name(robot.sim.integrator)) + " -> " + std::string(integrator_name(other)),
                      "the integrator", {perturbed(robot, Perturbation::integrator)}});
  Variant noise{"spring noise", std::to_string(config.noise_draws) + " draws of " + percent(config.noise).substr(1) +
                                    " multiplicative noise on every spring's k, b, c",
                "the exact spring parameters", {}};
  for (int d = 0; d < config.noise_draws; ++d)
    noise.specs.push_back(with_spring_noise(robot, config.noise, config.seed, static_cast<std::uint32_t>(d)));
  variants.push_back(std::move(noise));
  const bool applied = robot.ground.normal == FrictionNormal::applied;
  variants.push_back({applied ? "normal=reaction" : "normal=applied",
                      applied ? "friction normal force: applied -> reaction (K_G depth)"
                              : "friction normal force: reaction -> applied",
                      "the friction rule", {with_other_friction_normal(robot)}});

  // 2. one batch: the robot, then every variant's specs
  std::vector<ModelSpec> all{robot};
  for (const Variant& v : variants) all.insert(all.end(), v.specs.begin(), v.specs.end());
  FitnessConfig fitness;
  fitness.settle = config.settle;
  fitness.duration = config.duration;
  BatchOptions batch;
  batch.threads = config.threads;
  const std::vector<Fitness> measured = measure_fitness(all, fitness, batch);

  // 3. the checks
  AuditReport report;
  report.baseline_valid = measured[0].valid;
  report.baseline = measured[0].valid ? measured[0].distance : 0.0;
  report.baseline_cause = measured[0].cause;
  std::size_t next = 1;
  for (const Variant& v : variants) {
    AuditCheck c;
    c.name = v.name;
    c.what = v.what;
    c.valid = true;
    for (std::size_t k = 0; k < v.specs.size(); ++k, ++next) {
      const Fitness& f = measured[next];
      if (!f.valid) {
        c.valid = false;
        if (c.cause.empty()) c.cause = f.cause;
        continue;
      }
      c.draws.push_back(f.distance);
    }
    if (!c.valid || !report.baseline_valid) {
      c.verdict = !report.baseline_valid ? "no verdict: the robot itself diverged (" + report.baseline_cause + ")"
                                         : "FAILS: diverged (" + c.cause + "); the result depends on " + v.sensitive_to;
      ++report.failed;
      report.checks.push_back(c);
      continue;
    }
    c.fitness = median(c.draws);
    c.spread_lo = *std::min_element(c.draws.begin(), c.draws.end());
    c.spread_hi = *std::max_element(c.draws.begin(), c.draws.end());
    c.change = c.fitness - report.baseline;
    c.relative = report.baseline != 0.0 ? c.change / std::abs(report.baseline) : std::numeric_limits<double>::infinity();
    c.holds = std::abs(c.relative) <= config.tolerance;
    c.verdict = c.holds ? "holds: " + percent(c.relative) + " is within " + percent(config.tolerance).substr(1)
                        : "FAILS: " + percent(c.relative) + " is beyond " + percent(config.tolerance).substr(1) +
                              "; the distance depends on " + v.sensitive_to;
    if (!c.holds) ++report.failed;
    report.checks.push_back(c);
  }
  return report;
}

}  // namespace springbok::study
