// Stability: the largest dt at which a method keeps a scene's energy bounded,
// found by bisection, to set beside the linear theory's limit.
#pragma once

#include <string>
#include <vector>

#include "core/model_spec.hpp"
#include "study/study_scenes.hpp"

namespace springbok::study {

// A run at dt is stable when it does not diverge (the simulator's own checks)
// and its total energy never exceeds energy_factor times its start over the
// scene's duration. The factor is large on purpose: below their limit the
// energy of symplectic Euler oscillates up to 1 / (1 - omega dt / 2) times
// its start, so a factor of 2 would find omega dt = 1, not the limit 2; with
// 100 the bounded oscillation passes up to omega dt = 1.98.
struct StabilityConfig {
  double energy_factor = 100.0;   // [-]
  double dt_start = 1e-4;         // first dt tried [s]
  double dt_min = 1e-7;           // give up below: unstable everywhere tried [s]
  double dt_max = 0.05;           // give up above: stable everywhere tried [s]
  double resolution = 0.01;       // stop when unstable / stable dt <= 1 + this [-]
};

struct StabilityProbe {
  bool stable = false;
  std::string why;                // what made it unstable
  double max_energy_ratio = 0.0;  // max_t E(t) / |E(0)| [-]
};

StabilityProbe probe_stability(const StudyScene& scene, Integrator method, double dt, const StabilityConfig& config);

struct StabilityRow {
  std::string scene;
  Integrator method = Integrator::symplectic_euler;
  double measured = 0.0;          // the largest dt found stable [s]; 0 when none
  double unstable = 0.0;          // the smallest dt found unstable above it [s]; 0 when none
  bool stable_everywhere = false; // stable up to dt_max
  bool unstable_everywhere = false;  // unstable down to dt_min
  std::string why;                // what made `unstable` unstable
  int runs = 0;
};

StabilityRow largest_stable_dt(const StudyScene& scene, Integrator method, const StabilityConfig& config);

}  // namespace springbok::study
