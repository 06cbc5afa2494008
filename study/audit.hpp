// Champion audit: re-measure a robot's fitness under changes that should not
// matter to a real walker (a finer dt, another integrator, 1% noise on its
// springs, the other reading of the friction normal force) and say, check by
// check, whether its distance survives. Evolution is known to exploit
// integration error and contact rules; an audited result says whether it did.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "body/perturbation.hpp"
#include "core/model_spec.hpp"

namespace springbok::study {

struct AuditConfig {
  double settle = 0.5;          // simulated before measuring [s]
  double duration = 3.0;        // the measured phase [s]
  int noise_draws = 8;          // draws of the spring noise
  double noise = kSpringNoise;  // relative standard deviation of k, b, c [-]
  std::uint64_t seed = 1;       // of the noise draws
  double tolerance = 0.1;       // a check holds when |relative change| <= this [-]
  int threads = 0;              // measure_fitness's batch; 0: OpenMP's default
};

struct AuditCheck {
  std::string name;             // "dt/4", "verlet", "spring noise", "normal=reaction"
  std::string what;             // what was changed, in words
  bool valid = false;           // false: some run diverged
  std::string cause;            // why not valid
  double fitness = 0.0;         // the changed robot's fitness (median over draws) [m]
  double spread_lo = 0.0, spread_hi = 0.0;  // min and max over draws (= fitness for one draw) [m]
  std::vector<double> draws;    // every draw's fitness [m]
  double change = 0.0;          // fitness - baseline [m]
  double relative = 0.0;        // change / |baseline| [-]
  bool holds = false;
  std::string verdict;          // one line
};

struct AuditReport {
  double baseline = 0.0;        // the robot as given [m]
  bool baseline_valid = false;
  std::string baseline_cause;
  std::vector<AuditCheck> checks;
  int failed = 0;               // checks that do not hold
};

// The scene's spec is the robot and its physics (dt, integrator, damping, ground).
AuditReport run_audit(const ModelSpec& robot, const AuditConfig& config);

}  // namespace springbok::study
