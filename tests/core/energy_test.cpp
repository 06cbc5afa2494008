// Energy: conserved without dissipation (each integrator as its order allows),
// and the ledger balances when damping, drag, friction and breathing act.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/energy.hpp"
#include "core/step.hpp"
#include "tests/core/measured.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

// A frictionless cube dropped 5 cm onto the ground: springs, gravity and the
// ground penalty exchange energy; nothing dissipates it. dt = 1e-5 keeps
// explicit Euler's growth (about 4e-5 per step for this cube) finite for a second.
ModelSpec bouncing_cube(Integrator integrator, double duration) {
  ModelSpec spec = testing::notes_cube(0.05, duration, 1e-5);
  spec.ground.mu_s = 0.0;
  spec.ground.mu_k = 0.0;
  spec.sim.integrator = integrator;
  return spec;
}

// These tests measure how much energy an integrator makes: the check that
// calls too much of it a divergence stays out of their way.
RunOptions measuring_energy_made() {
  RunOptions o;
  o.max_energy_created = std::numeric_limits<double>::infinity();
  return o;
}

double drift(Integrator integrator, double duration = 1.0) {
  const auto run = testing::simulate(bouncing_cube(integrator, duration), measuring_energy_made());
  EXPECT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  return run.result.energy.max_rel_drift;
}

TEST(Energy, ConservedWithoutDissipationAndOrderedByIntegrator) {
  const double symplectic = drift(Integrator::symplectic_euler);
  const double verlet = drift(Integrator::verlet);
  const double rk4 = drift(Integrator::rk4);
  const double explicit_euler = drift(Integrator::explicit_euler);
  testing::report("bouncing cube, dt = 1e-5, 1 s: symplectic_euler max_rel_drift", symplectic);
  testing::report("bouncing cube, dt = 1e-5, 1 s: verlet max_rel_drift", verlet);
  testing::report("bouncing cube, dt = 1e-5, 1 s: rk4 max_rel_drift", rk4);
  testing::report("bouncing cube, dt = 1e-5, 1 s: explicit_euler max_rel_drift", explicit_euler);
  EXPECT_LT(symplectic, 0.05);  // bounded: the symplectic scheme's error oscillates
  EXPECT_LT(verlet, symplectic);
  EXPECT_LT(rk4, symplectic);
  EXPECT_GT(explicit_euler, 10.0 * symplectic);
}

// A free, spinning and vibrating lattice (no gravity, no ground): smooth, so the
// symplectic scheme's energy error oscillates around a bounded value for ever,
// while explicit Euler's grows exponentially.
double free_lattice_drift(Integrator integrator, double duration) {
  ModelSpec spec;
  spec.sim.gravity = {0.0, 0.0, 0.0};
  spec.sim.dt = 1e-5;
  spec.sim.duration = duration;
  spec.sim.integrator = integrator;
  LatticeParams lattice;
  lattice.cells = {2, 2, 1};
  add_lattice(spec, lattice);
  for (auto& m : spec.masses)
    m.velocity = {-2.0 * m.position[1], 2.0 * m.position[0], 0.3 * m.position[0]};
  const auto run = testing::simulate(spec, measuring_energy_made());
  EXPECT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  return run.result.energy.max_rel_drift;
}

TEST(Energy, SymplecticDriftStaysBoundedWhileExplicitEulerGrows) {
  const double symplectic_short = free_lattice_drift(Integrator::symplectic_euler, 0.5);
  const double symplectic_long = free_lattice_drift(Integrator::symplectic_euler, 2.0);
  testing::report("free lattice symplectic_euler drift 0.5 s", symplectic_short);
  testing::report("free lattice symplectic_euler drift 2 s", symplectic_long);
  EXPECT_LT(symplectic_long, 1.1 * symplectic_short);
  const double euler_short = free_lattice_drift(Integrator::explicit_euler, 0.5);
  const double euler_long = free_lattice_drift(Integrator::explicit_euler, 2.0);
  testing::report("free lattice explicit_euler drift 0.5 s", euler_short);
  testing::report("free lattice explicit_euler drift 2 s", euler_long);
  EXPECT_GT(euler_long, 4.0 * euler_short);
}

TEST(Energy, LedgerBalancesWithDampingDragFrictionAndBreathing) {
  ModelSpec spec = testing::notes_cube(0.05, 2.0, 1e-5);
  spec.sim.damping = 0.99999;
  spec.sim.drag = 0.5;
  for (auto& s : spec.springs) {
    // muscle and counter-phase muscle (c = 0, pi): L0(0) = L0_init, and the cube
    // shuffles and slides
    s.amplitude = 0.1;
    s.phase = ((s.a + s.b) % 2) * 3.141592653589793;
  }
  const auto run = testing::simulate(spec);
  ASSERT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  const auto& e = run.result.energy;
  EXPECT_GT(e.dissipated, 0.5 * std::abs(e.initial));  // dissipation is a large term
  EXPECT_GT(std::abs(e.actuation), 0.05 * std::abs(e.initial));  // and so is actuation
  testing::report("dissipative ledger: dissipated / E0", e.dissipated / std::abs(e.initial));
  testing::report("dissipative ledger: actuation / E0", e.actuation / std::abs(e.initial));
  testing::report("dissipative ledger: max_rel_drift", e.max_rel_drift);
  EXPECT_LT(e.max_rel_drift, 0.01);
}

TEST(Energy, LedgerBalancesWhileBreathingRampsIn) {
  // phases c != 0 would make rest lengths jump at t = 0; the ramp starts them at
  // L0_init and the ledger must count the ramp's own work
  ModelSpec spec = testing::notes_cube(0.0, 1.0, 1e-5);
  spec.sim.breathing_ramp = 0.5;
  for (std::size_t i = 0; i < spec.springs.size(); ++i) {
    spec.springs[i].amplitude = 0.1;
    spec.springs[i].phase = 0.4 * static_cast<double>(i);
  }
  const Model model = build_model(spec);
  for (std::size_t s = 0; s < model.n_springs; ++s) {
    EXPECT_EQ(model.rest_length(s, 0.0), spec.springs[s].rest);
    const double full = spec.springs[s].rest *
                        (1.0 + 0.1 * std::sin(spec.sim.omega * 0.75 + spec.springs[s].phase));
    EXPECT_NEAR(model.rest_length(s, 0.75), full, 1e-15);
  }
  const auto run = testing::simulate(spec);
  ASSERT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  EXPECT_EQ(run.result.energy.initial, energy_terms(model, initial_state(spec)).total());
  EXPECT_GT(std::abs(run.result.energy.actuation), 0.05 * std::abs(run.result.energy.initial));
  testing::report("ramped ledger: max_rel_drift", run.result.energy.max_rel_drift);
  EXPECT_LT(run.result.energy.max_rel_drift, 0.01);
}

TEST(Energy, GravityIsZeroAtTheGroundPlane) {
  ModelSpec spec = testing::notes_cube(0.0, 0.0);
  const Model model = build_model(spec);
  const EnergyTerms e = energy_terms(model, initial_state(spec));
  // four corners at z = 0 and four at z = 0.1 m, 0.1 kg each
  EXPECT_NEAR(e.gravity, 4 * 0.1 * 9.81 * 0.1, 1e-12);
  EXPECT_EQ(e.spring, 0.0);
  EXPECT_EQ(e.ground, 0.0);
}

}  // namespace
}  // namespace springbok
