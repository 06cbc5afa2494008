#include "core/impulses.hpp"

#include <cmath>
#include <cstddef>

#include "core/coulomb.hpp"
#include "core/model.hpp"
#include "core/parallel_for.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"

namespace springbok {

bool apply_impulses(const Model& m, State& st, StepScratch& s, bool shift_positions,
                    bool track_energy) {
  const Features& f = m.features;
  if (!f.friction && !f.damping) return false;
  const std::size_t n = m.n_masses;
  const double dt = m.sim.dt, d = m.sim.damping;
  const double mu_s = m.ground.mu_s, mu_k = m.ground.mu_k;
  const bool friction = f.friction, damping = f.damping;

  parallel_for(n, s.threads, [&](std::size_t i) {
    const double vx0 = st.vx[i], vy0 = st.vy[i], vz0 = st.vz[i];
    double vx = vx0, vy = vy0, vz = vz0;
    bool held = false;
    if (friction && s.normal[i] > 0.0 && m.inv_mass[i] != 0.0)
      held = coulomb(vx, vy, s.normal[i], s.fx[i], s.fy[i], s.at_rest[i] != 0, m.mass[i], dt,
                     mu_s, mu_k);
    if (damping) {
      vx *= d;
      vy *= d;
      vz *= d;
    }
    // locked axes keep their zero velocity (friction and damping only shrink it)
    const double dvx = (vx - vx0) * m.free_x[i];
    const double dvy = (vy - vy0) * m.free_y[i];
    const double dvz = (vz - vz0) * m.free_z[i];
    st.vx[i] = vx0 + dvx;
    st.vy[i] = vy0 + dvy;
    st.vz[i] = vz0 + dvz;
    if (shift_positions) {
      // a node friction holds (or stops) has not moved horizontally this step, as
      // in symplectic Euler; the drift the smooth step gave it is undone exactly
      st.x[i] = held ? s.start_x[i] : st.x[i] + dt * dvx;
      st.y[i] = held ? s.start_y[i] : st.y[i] + dt * dvy;
      st.z[i] += dt * dvz;
    }
    if (track_energy) {
      const double before = vx0 * vx0 + vy0 * vy0 + vz0 * vz0;
      const double after = st.vx[i] * st.vx[i] + st.vy[i] * st.vy[i] + st.vz[i] * st.vz[i];
      s.dissipated[i] = 0.5 * m.mass[i] * (before - after);
    }
  });
  return true;
}

}  // namespace springbok
