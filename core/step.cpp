#include "core/step.hpp"

#include <array>
#include <cstddef>
#include <utility>

#include "core/forces.hpp"
#include "core/implicit_euler.hpp"
#include "core/impulses.hpp"
#include "core/lane_kernel.hpp"
#include "core/lane_view.hpp"
#include "core/ledger_blocks.hpp"
#include "core/model.hpp"
#include "core/parallel_for.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"

namespace springbok {

StepScratch make_scratch(const LaneView& v, const LaneKernels& kernels, const ScratchOptions& o) {
  StepScratch s;
  s.kernels = &kernels;
  const std::size_t n = mass_elements(v), ns = v.shape->n_springs * v.width;
  for (auto* a : {&s.spring_fx, &s.spring_fy, &s.spring_fz}) a->assign(ns, 0.0);
  for (auto* a : {&s.fx, &s.fy, &s.fz, &s.normal, &s.at_rest, &s.start_x, &s.start_y, &s.dissipated,
                  &s.px, &s.py, &s.pz, &s.qx, &s.qy, &s.qz, &s.gx, &s.gy, &s.gz, &s.sx, &s.sy, &s.sz,
                  &s.svx, &s.svy, &s.svz})
    a->assign(n, 0.0);
  if (o.ledger) {
    s.ledger_blocks = ledger_blocks(*v.shape);
    s.ledger_springs.assign(kSpringTerms * s.ledger_blocks.springs(), 0.0);
    s.ledger_masses.assign(kMassTerms * s.ledger_blocks.masses, 0.0);
  }
  if (v.shape->sim.integrator == Integrator::implicit_euler)
    s.implicit = make_implicit_euler_workspace(*v.shape);
  return s;
}

StepScratch make_scratch(const Model& m, const ScratchOptions& o) {
  return make_scratch(lanes_of(m), lane_kernels(default_simd_target()), o);
}

namespace {

PositionsVelocities of(const State& st) {
  return {st.x.data(), st.y.data(), st.z.data(), st.vx.data(), st.vy.data(), st.vz.data()};
}

// The first force evaluation of a step also records the friction inputs and,
// with the ledger on, the springs' ledger terms of the state the step starts from.
ForceOut start_forces(StepScratch& s, bool ledger) {
  return {s.fx.data(), s.fy.data(), s.fz.data(), s.normal.data(), s.at_rest.data(), ledger};
}

ForceOut stage_forces(StepScratch& s) { return {s.gx.data(), s.gy.data(), s.gz.data()}; }

// Integrators that move nodes before friction acts remember where they started.
void remember_start(const LaneView& v, const State& st, StepScratch& s) {
  if (!v.shape->features.friction) return;
  parallel_for(mass_elements(v), s.threads, [&](std::size_t e) {
    s.start_x[e] = st.x[e];
    s.start_y[e] = st.y[e];
  });
}

// ---------------------------------------------------------------------------
// explicit (forward) Euler: x += dt v(t); v += dt a(t)

int explicit_euler(const LaneView& v, State& st, StepScratch& s, bool track) {
  remember_start(v, st, s);
  evaluate_forces(v, st.t, of(st), start_forces(s, track), s);
  const double dt = v.shape->sim.dt;
  parallel_for(mass_elements(v), s.threads, [&](std::size_t e) {
    const double im = v.inv_mass[e];
    st.x[e] += dt * st.vx[e];
    st.y[e] += dt * st.vy[e];
    st.z[e] += dt * st.vz[e];
    st.vx[e] += dt * s.fx[e] * im * v.free_x[e];
    st.vy[e] += dt * s.fy[e] * im * v.free_y[e];
    st.vz[e] += dt * s.fz[e] * im * v.free_z[e];
  });
  apply_impulses(v, st, s, /*shift_positions=*/true, track);
  return 1;
}

// ---------------------------------------------------------------------------
// symplectic (semi-implicit) Euler, the notes' scheme: v += dt a(t); friction
// and damping on v; x += dt v, fused with its force pass (core/lane_kernel.hpp)

int symplectic_euler(const LaneView& v, State& st, StepScratch& s, bool track) {
  s.kernels->symplectic_euler[width_index(v.width)](v, st, s, track);
  return 1;
}

// ---------------------------------------------------------------------------
// velocity Verlet (kick-drift-kick); velocity-dependent forces see the half-step
// velocity. Without impulses or drag the end-of-step forces are a pure function
// of (t, x) and are kept for the next step: one force evaluation per step.

int verlet(const LaneView& v, State& st, StepScratch& s, bool track) {
  remember_start(v, st, s);
  const Features& f = v.shape->features;
  const bool reusable = !f.friction && !f.damping && !f.drag;
  int evaluations = 0;
  if (!(reusable && s.forces_valid && s.forces_time == st.t)) {
    evaluate_forces(v, st.t, of(st), start_forces(s, track), s);
    ++evaluations;
  }
  const double dt = v.shape->sim.dt, half = 0.5 * dt;
  const std::size_t n = mass_elements(v);
  parallel_for(n, s.threads, [&](std::size_t e) {
    const double im = v.inv_mass[e];
    st.vx[e] += half * s.fx[e] * im * v.free_x[e];
    st.vy[e] += half * s.fy[e] * im * v.free_y[e];
    st.vz[e] += half * s.fz[e] * im * v.free_z[e];
    st.x[e] += dt * st.vx[e];
    st.y[e] += dt * st.vy[e];
    st.z[e] += dt * st.vz[e];
  });
  const double t_end = st.t + dt;
  // forces kept for the next step are its start forces: their springs' ledger
  // terms too
  ForceOut end = stage_forces(s);
  end.ledger_springs = reusable && track;
  evaluate_forces(v, t_end, of(st), end, s);
  ++evaluations;
  parallel_for(n, s.threads, [&](std::size_t e) {
    const double im = v.inv_mass[e];
    st.vx[e] += half * s.gx[e] * im * v.free_x[e];
    st.vy[e] += half * s.gy[e] * im * v.free_y[e];
    st.vz[e] += half * s.gz[e] * im * v.free_z[e];
  });
  apply_impulses(v, st, s, /*shift_positions=*/true, track);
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

int rk4(const LaneView& v, State& st, StepScratch& s, bool track) {
  remember_start(v, st, s);
  const double dt = v.shape->sim.dt, t = st.t;
  const std::size_t n = mass_elements(v);

  // k1 at (t, x, v); the stage state (p, q) starts as (x, v)
  evaluate_forces(v, t, of(st), start_forces(s, track), s);
  parallel_for(n, s.threads, [&](std::size_t e) {
    const double im = v.inv_mass[e];
    s.gx[e] = s.fx[e];
    s.gy[e] = s.fy[e];
    s.gz[e] = s.fz[e];
    s.qx[e] = st.vx[e];
    s.qy[e] = st.vy[e];
    s.qz[e] = st.vz[e];
    s.sx[e] = st.vx[e];
    s.sy[e] = st.vy[e];
    s.sz[e] = st.vz[e];
    s.svx[e] = s.fx[e] * im * v.free_x[e];
    s.svy[e] = s.fy[e] * im * v.free_y[e];
    s.svz[e] = s.fz[e] * im * v.free_z[e];
  });

  // k2, k3 at t + dt/2 and k4 at t + dt, each from the previous stage's slopes
  const double h[3] = {0.5 * dt, 0.5 * dt, dt};
  const double w[3] = {2.0, 2.0, 1.0};
  for (int stage = 0; stage < 3; ++stage) {
    const double hs = h[stage], ws = w[stage];
    parallel_for(n, s.threads, [&](std::size_t e) {
      const double im = v.inv_mass[e];
      s.px[e] = st.x[e] + hs * s.qx[e];
      s.py[e] = st.y[e] + hs * s.qy[e];
      s.pz[e] = st.z[e] + hs * s.qz[e];
      s.qx[e] = st.vx[e] + hs * s.gx[e] * im * v.free_x[e];
      s.qy[e] = st.vy[e] + hs * s.gy[e] * im * v.free_y[e];
      s.qz[e] = st.vz[e] + hs * s.gz[e] * im * v.free_z[e];
    });
    const PositionsVelocities stage_in{s.px.data(), s.py.data(), s.pz.data(),
                                       s.qx.data(), s.qy.data(), s.qz.data()};
    evaluate_forces(v, t + hs, stage_in, stage_forces(s), s);
    parallel_for(n, s.threads, [&](std::size_t e) {
      const double im = v.inv_mass[e];
      s.sx[e] += ws * s.qx[e];
      s.sy[e] += ws * s.qy[e];
      s.sz[e] += ws * s.qz[e];
      s.svx[e] += ws * s.gx[e] * im * v.free_x[e];
      s.svy[e] += ws * s.gy[e] * im * v.free_y[e];
      s.svz[e] += ws * s.gz[e] * im * v.free_z[e];
    });
  }

  const double sixth = dt / 6.0;
  parallel_for(n, s.threads, [&](std::size_t e) {
    st.x[e] += sixth * s.sx[e];
    st.y[e] += sixth * s.sy[e];
    st.z[e] += sixth * s.sz[e];
    st.vx[e] += sixth * s.svx[e];
    st.vy[e] += sixth * s.svy[e];
    st.vz[e] += sixth * s.svz[e];
  });
  apply_impulses(v, st, s, /*shift_positions=*/true, track);
  return 4;
}


}  // namespace

int step(const LaneView& v, State& st, StepScratch& s, bool track_energy) {
  int evaluations = 0;
  s.checked = false;
  switch (v.shape->sim.integrator) {
    case Integrator::explicit_euler: evaluations = explicit_euler(v, st, s, track_energy); break;
    case Integrator::symplectic_euler: evaluations = symplectic_euler(v, st, s, track_energy); break;
    case Integrator::verlet: evaluations = verlet(v, st, s, track_energy); break;
    case Integrator::rk4: evaluations = rk4(v, st, s, track_energy); break;
    case Integrator::implicit_euler: evaluations = implicit_euler_step(*v.shape, st, s, track_energy); break;
  }
  st.t += v.shape->sim.dt;
  return evaluations;
}

bool step_measures_masses(Integrator integrator) { return integrator == Integrator::symplectic_euler; }

int step(const Model& m, State& st, StepScratch& s, bool track_energy) {
  return step(lanes_of(m), st, s, track_energy);
}

bool steps_side_by_side(Integrator integrator) { return integrator != Integrator::implicit_euler; }

std::string_view integrator_name(Integrator integrator) { return name_in(kIntegratorNames, integrator); }

std::optional<Integrator> integrator_from_name(std::string_view name) { return value_in(kIntegratorNames, name); }

}  // namespace springbok
