#include "core/impulses.hpp"

#include <cstddef>

#include "core/lane_view.hpp"
#include "core/mass_law.hpp"
#include "core/model.hpp"
#include "core/parallel_for.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"

namespace springbok {

bool apply_impulses(const LaneView& v, State& st, StepScratch& s, bool shift_positions,
                    bool track_energy) {
  const Model& m = *v.shape;
  const Features& f = m.features;
  if (!f.friction && !f.damping) return false;
  const MassLaw<double> law = mass_law_of(m);
  const double dt = m.sim.dt;
  const bool friction = f.friction, damping = f.damping;

  parallel_for(mass_elements(v), s.threads, [&](std::size_t e) {
    const double vx0 = st.vx[e], vy0 = st.vy[e], vz0 = st.vz[e];
    Vec3Of<double> u{vx0, vy0, vz0};
    bool held = false;
    if (friction && s.normal[e] > 0.0 && v.inv_mass[e] != 0.0)
      held = coulomb(u.x, u.y, s.normal[e], s.fx[e], s.fy[e], s.at_rest[e] != 0.0, v.mass[e], true, law);
    if (damping) damp(u, law);
    // locked axes keep their zero velocity (friction and damping only shrink it)
    const double dvx = (u.x - vx0) * v.free_x[e];
    const double dvy = (u.y - vy0) * v.free_y[e];
    const double dvz = (u.z - vz0) * v.free_z[e];
    st.vx[e] = vx0 + dvx;
    st.vy[e] = vy0 + dvy;
    st.vz[e] = vz0 + dvz;
    if (shift_positions) {
      // a node friction holds (or stops) has not moved horizontally this step, as
      // in symplectic Euler; the drift the smooth step gave it is undone exactly
      st.x[e] = held ? s.start_x[e] : st.x[e] + dt * dvx;
      st.y[e] = held ? s.start_y[e] : st.y[e] + dt * dvy;
      st.z[e] += dt * dvz;
    }
    if (track_energy) {
      const double before = squared_norm(vx0, vy0, vz0);
      const double after = squared_norm(st.vx[e], st.vy[e], st.vz[e]);
      s.dissipated[e] = dissipated_energy(v.mass[e], before, after, law);
    }
  });
  return true;
}

}  // namespace springbok
