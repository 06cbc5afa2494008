#include "core/step.hpp"

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "core/forces.hpp"
#include "core/implicit_euler.hpp"
#include "core/impulses.hpp"
#include "core/lane_kernel.hpp"
#include "core/lane_view.hpp"
#include "core/ledger_blocks.hpp"
#include "core/mass_law.hpp"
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

// Three per-mass arrays, one per axis.
struct Axes {
  double *x, *y, *z;
};
struct ConstAxes {
  const double *x, *y, *z;
};
Axes positions(State& st) { return {st.x.data(), st.y.data(), st.z.data()}; }
Axes velocities(State& st) { return {st.vx.data(), st.vy.data(), st.vz.data()}; }
Axes axes(std::vector<double>& x, std::vector<double>& y, std::vector<double>& z) {
  return {x.data(), y.data(), z.data()};
}
ConstAxes in(Axes a) { return {a.x, a.y, a.z}; }

// to = from + h slope at element e, on each axis: a position moved by a
// velocity, or a sum of slopes.
void advance(std::size_t e, Axes to, ConstAxes from, double h, ConstAxes slope) {
  to.x[e] = from.x[e] + h * slope.x[e];
  to.y[e] = from.y[e] + h * slope.y[e];
  to.z[e] = from.z[e] + h * slope.z[e];
}

// to = from + h F / m at element e, on each axis that may move: the mass
// law's one velocity update (core/mass_law.hpp).
void accelerate_mass(const LaneView& v, std::size_t e, Axes to, ConstAxes from, double h, ConstAxes force) {
  const double im = v.inv_mass[e];
  to.x[e] = accelerate(from.x[e], force.x[e], im, v.free_x[e], h);
  to.y[e] = accelerate(from.y[e], force.y[e], im, v.free_y[e], h);
  to.z[e] = accelerate(from.z[e], force.z[e], im, v.free_z[e], h);
}

// ---------------------------------------------------------------------------
// explicit (forward) Euler: x += dt v(t); v += dt a(t)

int explicit_euler(const LaneView& v, State& st, StepScratch& s, bool track) {
  remember_start(v, st, s);
  evaluate_forces(v, st.t, of(st), start_forces(s, track), s);
  const double dt = v.shape->sim.dt;
  const Axes x = positions(st), u = velocities(st), f = axes(s.fx, s.fy, s.fz);
  parallel_for(mass_elements(v), s.threads, [&](std::size_t e) {
    advance(e, x, in(x), dt, in(u));
    accelerate_mass(v, e, u, in(u), dt, in(f));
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
  const bool reusable = !f.friction && !f.damping && !f.drag && !f.dashpots;
  int evaluations = 0;
  if (!(reusable && s.forces_valid && s.forces_time == st.t)) {
    evaluate_forces(v, st.t, of(st), start_forces(s, track), s);
    ++evaluations;
  }
  const double dt = v.shape->sim.dt, half = 0.5 * dt;
  const std::size_t n = mass_elements(v);
  const Axes x = positions(st), u = velocities(st);
  const Axes start = axes(s.fx, s.fy, s.fz), end_forces = axes(s.gx, s.gy, s.gz);
  parallel_for(n, s.threads, [&](std::size_t e) {
    accelerate_mass(v, e, u, in(u), half, in(start));
    advance(e, x, in(x), dt, in(u));
  });
  const double t_end = st.t + dt;
  // forces kept for the next step are its start forces: their springs' ledger
  // terms too
  ForceOut end = stage_forces(s);
  end.ledger_springs = reusable && track;
  evaluate_forces(v, t_end, of(st), end, s);
  ++evaluations;
  parallel_for(n, s.threads, [&](std::size_t e) { accelerate_mass(v, e, u, in(u), half, in(end_forces)); });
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

  // k1 at (t, x, v); the stage state (p, q) starts as (x, v), the sums of
  // slopes (s, sv) as k1's
  const Axes x = positions(st), u = velocities(st), f = axes(s.fx, s.fy, s.fz), g = axes(s.gx, s.gy, s.gz);
  const Axes p = axes(s.px, s.py, s.pz), q = axes(s.qx, s.qy, s.qz);
  const Axes sum_u = axes(s.sx, s.sy, s.sz), sum_a = axes(s.svx, s.svy, s.svz);
  evaluate_forces(v, t, of(st), start_forces(s, track), s);
  parallel_for(n, s.threads, [&](std::size_t e) {
    g.x[e] = f.x[e];
    g.y[e] = f.y[e];
    g.z[e] = f.z[e];
    for (const Axes& to : {q, sum_u}) {
      to.x[e] = u.x[e];
      to.y[e] = u.y[e];
      to.z[e] = u.z[e];
    }
    const double im = v.inv_mass[e];  // the acceleration: h = 1
    sum_a.x[e] = velocity_change(1.0, f.x[e], im, v.free_x[e]);
    sum_a.y[e] = velocity_change(1.0, f.y[e], im, v.free_y[e]);
    sum_a.z[e] = velocity_change(1.0, f.z[e], im, v.free_z[e]);
  });

  // k2, k3 at t + dt/2 and k4 at t + dt, each from the previous stage's slopes
  const double h[3] = {0.5 * dt, 0.5 * dt, dt};
  const double w[3] = {2.0, 2.0, 1.0};
  for (int stage = 0; stage < 3; ++stage) {
    const double hs = h[stage], ws = w[stage];
    parallel_for(n, s.threads, [&](std::size_t e) {
      advance(e, p, in(x), hs, in(q));
      accelerate_mass(v, e, q, in(u), hs, in(g));
    });
    const PositionsVelocities stage_in{s.px.data(), s.py.data(), s.pz.data(),
                                       s.qx.data(), s.qy.data(), s.qz.data()};
    evaluate_forces(v, t + hs, stage_in, stage_forces(s), s);
    parallel_for(n, s.threads, [&](std::size_t e) {
      advance(e, sum_u, in(sum_u), ws, in(q));
      accelerate_mass(v, e, sum_a, in(sum_a), ws, in(g));
    });
  }

  const double sixth = dt / 6.0;
  parallel_for(n, s.threads, [&](std::size_t e) {
    advance(e, x, in(x), sixth, in(sum_u));
    advance(e, u, in(u), sixth, in(sum_a));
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
