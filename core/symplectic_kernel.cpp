#include "core/symplectic_kernel.hpp"

#include <omp.h>

#include <cmath>
#include <cstddef>

#include "core/coulomb.hpp"
#include "core/forces.hpp"
#include "core/gather.hpp"
#include "core/model.hpp"
#include "core/parallel_for.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"

namespace springbok {

namespace {

// Masses [first, last); returns 1 if one of them left the bounds (or is NaN,
// which fails every comparison). A plain loop over restrict pointers, not a
// lambda, so that the compiler sees the arrays do not alias.
template <bool Ground, bool Friction, bool Drag, bool Damping, bool Track>
int mass_range(const Model& m, State& st, StepScratch& s, std::size_t first, std::size_t last) {
  const double *__restrict sfx = s.spring_fx.data(), *__restrict sfy = s.spring_fy.data(),
               *__restrict sfz = s.spring_fz.data();
  double *__restrict x = st.x.data(), *__restrict y = st.y.data(), *__restrict z = st.z.data();
  double *__restrict vx = st.vx.data(), *__restrict vy = st.vy.data(), *__restrict vz = st.vz.data();
  const double* __restrict mass = m.mass.data();
  const double* __restrict inv_mass = m.inv_mass.data();
  const double *__restrict free_x = m.free_x.data(), *__restrict free_y = m.free_y.data(),
               *__restrict free_z = m.free_z.data();
  const double dt = m.sim.dt, d = m.sim.damping, drag = m.sim.drag;
  const double gx = m.sim.gravity[0], gy = m.sim.gravity[1], gz = m.sim.gravity[2];
  const double kg = m.ground.stiffness, mu_s = m.ground.mu_s, mu_k = m.ground.mu_k;
  const bool reaction_normal = m.ground.normal == FrictionNormal::reaction;
  const double cx = s.bound_x, cy = s.bound_y, cz = s.bound_z;
  const double radius2 = s.bound_radius2, speed2 = s.bound_speed2;
  double* __restrict dissipated = s.dissipated.data();

  int insane = 0;
  for (std::size_t i = first; i < last; ++i) {
    const Force3 f = gather_spring_forces(m, i, sfx, sfy, sfz);
    double fx = f.x + mass[i] * gx, fy = f.y + mass[i] * gy, fz = f.z + mass[i] * gz;
    double ux = vx[i], uy = vy[i], uz = vz[i];
    if constexpr (Drag) {
      const double c = drag * std::sqrt(ux * ux + uy * uy + uz * uz);
      fx -= c * ux;
      fy -= c * uy;
      fz -= c * uz;
    }
    double normal = 0.0;
    if constexpr (Ground) {
      const double zi = z[i];
      if constexpr (Friction)
        if (zi <= 0.0) normal = reaction_normal ? -zi * kg : (fz < 0.0 ? -fz : 0.0);
      if (zi < 0.0) fz += -zi * kg;
    }
    const bool at_rest = ux == 0.0 && uy == 0.0;
    const double im = inv_mass[i];
    ux += dt * fx * im * free_x[i];
    uy += dt * fy * im * free_y[i];
    uz += dt * fz * im * free_z[i];
    double before = 0.0;
    if constexpr (Track) before = ux * ux + uy * uy + uz * uz;
    if constexpr (Friction)
      if (normal > 0.0 && im != 0.0) coulomb(ux, uy, normal, fx, fy, at_rest, mass[i], dt, mu_s, mu_k);
    if constexpr (Damping) {
      ux *= d;
      uy *= d;
      uz *= d;
    }
    if constexpr (Track)
      dissipated[i] = 0.5 * mass[i] * (before - (ux * ux + uy * uy + uz * uz));
    vx[i] = ux;
    vy[i] = uy;
    vz[i] = uz;
    const double px = x[i] + dt * ux, py = y[i] + dt * uy, pz = z[i] + dt * uz;
    x[i] = px;
    y[i] = py;
    z[i] = pz;
    const double rx = px - cx, ry = py - cy, rz = pz - cz;
    const bool ok = (rx * rx + ry * ry + rz * rz <= radius2) &&
                    (ux * ux + uy * uy + uz * uz <= speed2);
    insane |= ok ? 0 : 1;
  }
  return insane;
}

template <bool Ground, bool Friction, bool Drag, bool Damping, bool Track>
void mass_pass(const Model& m, State& st, StepScratch& s) {
  const std::size_t n = m.n_masses;
  int insane = 0;
  if (s.threads > 1) {
    // each thread takes one contiguous block of masses
#pragma omp parallel num_threads(s.threads) reduction(| : insane)
    {
      const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t me = static_cast<std::size_t>(omp_get_thread_num());
      insane |= mass_range<Ground, Friction, Drag, Damping, Track>(m, st, s, n * me / threads,
                                                                 n * (me + 1) / threads);
    }
  } else {
    insane = mass_range<Ground, Friction, Drag, Damping, Track>(m, st, s, 0, n);
  }
  s.checked = true;
  s.sane = insane == 0;
}

// Picks the mass pass compiled for exactly the features the model uses.
template <bool Ground, bool Friction, bool Drag>
void dispatch_damping(const Model& m, State& st, StepScratch& s, bool track) {
  const bool damping = m.features.damping;
  if (track) {
    if (damping) mass_pass<Ground, Friction, Drag, true, true>(m, st, s);
    else mass_pass<Ground, Friction, Drag, false, true>(m, st, s);
  } else {
    if (damping) mass_pass<Ground, Friction, Drag, true, false>(m, st, s);
    else mass_pass<Ground, Friction, Drag, false, false>(m, st, s);
  }
}

template <bool Ground, bool Friction>
void dispatch_drag(const Model& m, State& st, StepScratch& s, bool track) {
  if (m.features.drag) dispatch_damping<Ground, Friction, true>(m, st, s, track);
  else dispatch_damping<Ground, Friction, false>(m, st, s, track);
}

}  // namespace

void symplectic_euler_fused(const Model& m, State& st, StepScratch& s, bool track) {
  evaluate_spring_forces(m, st.t, st.x.data(), st.y.data(), st.z.data(), s);
  const Features& f = m.features;
  if (!f.ground) dispatch_drag<false, false>(m, st, s, track);
  else if (!f.friction) dispatch_drag<true, false>(m, st, s, track);
  else dispatch_drag<true, true>(m, st, s, track);
}

}  // namespace springbok
