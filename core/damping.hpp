// Velocity damping as the notes define it multiplies v by d once per step, so
// the same d removes more per second at a smaller dt. These conversions hold
// the damping per second fixed instead; the last gives a dashpot its damping
// ratio.
#pragma once

#include <cmath>

namespace springbok {

// The per-step factor at dt that damps as much per second as d_per_step does
// at dt_ref: d^(dt / dt_ref) [-].
inline double damping_for_dt(double d_per_step, double dt_ref, double dt) {
  return std::pow(d_per_step, dt / dt_ref);
}

// The per-step factor at dt for a factor `per_second` over one second [-].
inline double damping_per_step(double per_second, double dt) { return damping_for_dt(per_second, 1.0, dt); }

// The dashpot c [N s/m] that damps a spring of stiffness k [N/m] between
// masses of reduced mass mu [kg] at damping ratio zeta: c = 2 zeta sqrt(k mu)
// (a material's internal damping ratio, as in Voxelyze; zeta = 1 is critical).
inline double dashpot_for_damping_ratio(double zeta, double k, double mu) { return 2.0 * zeta * std::sqrt(k * mu); }

}  // namespace springbok
