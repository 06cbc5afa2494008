#include "core/step.hpp"

#include <cstddef>
#include <utility>

#include "core/forces.hpp"
#include "core/implicit_euler.hpp"
#include "core/impulses.hpp"
#include "core/model.hpp"
#include "core/parallel_for.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"
#include "core/symplectic_kernel.hpp"

namespace springbok {

StepScratch make_scratch(const Model& m) {
  StepScratch s;
  const std::size_t n = m.n_masses, ns = m.n_springs;
  for (auto* v : {&s.spring_fx, &s.spring_fy, &s.spring_fz}) v->assign(ns, 0.0);
  for (auto* v : {&s.fx, &s.fy, &s.fz, &s.normal, &s.start_x, &s.start_y, &s.dissipated, &s.px, &s.py, &s.pz, &s.qx, &s.qy,
                  &s.qz, &s.gx, &s.gy, &s.gz, &s.sx, &s.sy, &s.sz, &s.svx, &s.svy, &s.svz})
    v->assign(n, 0.0);
  s.at_rest.assign(n, 0);
  if (m.sim.integrator == Integrator::implicit_euler) s.implicit = make_implicit_euler_workspace(m);
  return s;
}

namespace {

PositionsVelocities of(const State& st) {
  return {st.x.data(), st.y.data(), st.z.data(), st.vx.data(), st.vy.data(), st.vz.data()};
}

// The first force evaluation of a step also records the friction inputs.
ForceOut start_forces(StepScratch& s) {
  return {s.fx.data(), s.fy.data(), s.fz.data(), s.normal.data(), s.at_rest.data()};
}

ForceOut stage_forces(StepScratch& s) { return {s.gx.data(), s.gy.data(), s.gz.data()}; }

// Integrators that move nodes before friction acts remember where they started.
void remember_start(const Model& m, const State& st, StepScratch& s) {
  if (!m.features.friction) return;
  const std::size_t n = m.n_masses;
  parallel_for(n, s.threads, [&](std::size_t i) {
    s.start_x[i] = st.x[i];
    s.start_y[i] = st.y[i];
  });
}

// ---------------------------------------------------------------------------
// explicit (forward) Euler: x += dt v(t); v += dt a(t)

int explicit_euler(const Model& m, State& st, StepScratch& s, bool track) {
  remember_start(m, st, s);
  evaluate_forces(m, st.t, of(st), start_forces(s), s);
  const double dt = m.sim.dt;
  const std::size_t n = m.n_masses;
  parallel_for(n, s.threads, [&](std::size_t i) {
    const double im = m.inv_mass[i];
    st.x[i] += dt * st.vx[i];
    st.y[i] += dt * st.vy[i];
    st.z[i] += dt * st.vz[i];
    st.vx[i] += dt * s.fx[i] * im * m.free_x[i];
    st.vy[i] += dt * s.fy[i] * im * m.free_y[i];
    st.vz[i] += dt * s.fz[i] * im * m.free_z[i];
  });
  apply_impulses(m, st, s, /*shift_positions=*/true, track);
  return 1;
}

// ---------------------------------------------------------------------------
// symplectic (semi-implicit) Euler, the notes' scheme: v += dt a(t); friction
// and damping on v; x += dt v (core/symplectic_kernel.cpp)

int symplectic_euler(const Model& m, State& st, StepScratch& s, bool track) {
  symplectic_euler_fused(m, st, s, track);
  return 1;
}

// ---------------------------------------------------------------------------
// velocity Verlet (kick-drift-kick); velocity-dependent forces see the half-step
// velocity. Without impulses or drag the end-of-step forces are a pure function
// of (t, x) and are kept for the next step: one force evaluation per step.

int verlet(const Model& m, State& st, StepScratch& s, bool track) {
  remember_start(m, st, s);
  const Features& f = m.features;
  const bool reusable = !f.friction && !f.damping && !f.drag;
  int evaluations = 0;
  if (!(reusable && s.forces_valid && s.forces_time == st.t)) {
    evaluate_forces(m, st.t, of(st), start_forces(s), s);
    ++evaluations;
  }
  const double dt = m.sim.dt, half = 0.5 * dt;
  const std::size_t n = m.n_masses;
  parallel_for(n, s.threads, [&](std::size_t i) {
    const double im = m.inv_mass[i];
    st.vx[i] += half * s.fx[i] * im * m.free_x[i];
    st.vy[i] += half * s.fy[i] * im * m.free_y[i];
    st.vz[i] += half * s.fz[i] * im * m.free_z[i];
    st.x[i] += dt * st.vx[i];
    st.y[i] += dt * st.vy[i];
    st.z[i] += dt * st.vz[i];
  });
  const double t_end = st.t + dt;
  evaluate_forces(m, t_end, of(st), stage_forces(s), s);
  ++evaluations;
  parallel_for(n, s.threads, [&](std::size_t i) {
    const double im = m.inv_mass[i];
    st.vx[i] += half * s.gx[i] * im * m.free_x[i];
    st.vy[i] += half * s.gy[i] * im * m.free_y[i];
    st.vz[i] += half * s.gz[i] * im * m.free_z[i];
  });
  apply_impulses(m, st, s, /*shift_positions=*/true, track);
  if (reusable) {
    // the end-of-step forces become the next step's start forces
    std::swap(s.fx, s.gx);
    std::swap(s.fy, s.gy);
    std::swap(s.fz, s.gz);
    s.forces_valid = true;
    s.forces_time = t_end;
  }
  return evaluations;
}

// ---------------------------------------------------------------------------
// classic fourth-order Runge-Kutta on (x, v)

int rk4(const Model& m, State& st, StepScratch& s, bool track) {
  remember_start(m, st, s);
  const double dt = m.sim.dt, t = st.t;
  const std::size_t n = m.n_masses;

  // k1 at (t, x, v); the stage state (p, q) starts as (x, v)
  evaluate_forces(m, t, of(st), start_forces(s), s);
  parallel_for(n, s.threads, [&](std::size_t i) {
    const double im = m.inv_mass[i];
    s.gx[i] = s.fx[i];
    s.gy[i] = s.fy[i];
    s.gz[i] = s.fz[i];
    s.qx[i] = st.vx[i];
    s.qy[i] = st.vy[i];
    s.qz[i] = st.vz[i];
    s.sx[i] = st.vx[i];
    s.sy[i] = st.vy[i];
    s.sz[i] = st.vz[i];
    s.svx[i] = s.fx[i] * im * m.free_x[i];
    s.svy[i] = s.fy[i] * im * m.free_y[i];
    s.svz[i] = s.fz[i] * im * m.free_z[i];
  });

  // k2, k3 at t + dt/2 and k4 at t + dt, each from the previous stage's slopes
  const double h[3] = {0.5 * dt, 0.5 * dt, dt};
  const double w[3] = {2.0, 2.0, 1.0};
  for (int stage = 0; stage < 3; ++stage) {
    const double hs = h[stage], ws = w[stage];
    parallel_for(n, s.threads, [&](std::size_t i) {
      const double im = m.inv_mass[i];
      s.px[i] = st.x[i] + hs * s.qx[i];
      s.py[i] = st.y[i] + hs * s.qy[i];
      s.pz[i] = st.z[i] + hs * s.qz[i];
      s.qx[i] = st.vx[i] + hs * s.gx[i] * im * m.free_x[i];
      s.qy[i] = st.vy[i] + hs * s.gy[i] * im * m.free_y[i];
      s.qz[i] = st.vz[i] + hs * s.gz[i] * im * m.free_z[i];
    });
    const PositionsVelocities stage_in{s.px.data(), s.py.data(), s.pz.data(),
                                       s.qx.data(), s.qy.data(), s.qz.data()};
    evaluate_forces(m, t + hs, stage_in, stage_forces(s), s);
    parallel_for(n, s.threads, [&](std::size_t i) {
      const double im = m.inv_mass[i];
      s.sx[i] += ws * s.qx[i];
      s.sy[i] += ws * s.qy[i];
      s.sz[i] += ws * s.qz[i];
      s.svx[i] += ws * s.gx[i] * im * m.free_x[i];
      s.svy[i] += ws * s.gy[i] * im * m.free_y[i];
      s.svz[i] += ws * s.gz[i] * im * m.free_z[i];
    });
  }

  const double sixth = dt / 6.0;
  parallel_for(n, s.threads, [&](std::size_t i) {
    st.x[i] += sixth * s.sx[i];
    st.y[i] += sixth * s.sy[i];
    st.z[i] += sixth * s.sz[i];
    st.vx[i] += sixth * s.svx[i];
    st.vy[i] += sixth * s.svy[i];
    st.vz[i] += sixth * s.svz[i];
  });
  apply_impulses(m, st, s, /*shift_positions=*/true, track);
  return 4;
}

}  // namespace

int step(const Model& m, State& st, StepScratch& s, bool track_energy) {
  int evaluations = 0;
  s.checked = false;
  switch (m.sim.integrator) {
    case Integrator::explicit_euler: evaluations = explicit_euler(m, st, s, track_energy); break;
    case Integrator::symplectic_euler: evaluations = symplectic_euler(m, st, s, track_energy); break;
    case Integrator::verlet: evaluations = verlet(m, st, s, track_energy); break;
    case Integrator::rk4: evaluations = rk4(m, st, s, track_energy); break;
    case Integrator::implicit_euler: evaluations = implicit_euler_step(m, st, s, track_energy); break;
  }
  st.t += m.sim.dt;
  return evaluations;
}

std::string_view integrator_name(Integrator integrator) {
  switch (integrator) {
    case Integrator::explicit_euler: return "explicit_euler";
    case Integrator::symplectic_euler: return "symplectic_euler";
    case Integrator::verlet: return "verlet";
    case Integrator::rk4: return "rk4";
    case Integrator::implicit_euler: return "implicit_euler";
  }
  return "unknown";
}

std::optional<Integrator> integrator_from_name(std::string_view name) {
  for (auto i : {Integrator::explicit_euler, Integrator::symplectic_euler, Integrator::verlet,
                 Integrator::rk4, Integrator::implicit_euler})
    if (integrator_name(i) == name) return i;
  return std::nullopt;
}

}  // namespace springbok
