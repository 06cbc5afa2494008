// The energy ledger is the same bits whatever computes its terms: the step's
// passes as they go, or each state measured on its own (as frames and the end
// of a run are); on every SIMD target; on any number of threads.
#include <cstdint>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/energy.hpp"
#include "core/model.hpp"
#include "core/primitives.hpp"
#include "core/simd_target.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "tests/core/integrators.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

// A breathing, dragged lattice of 2,176 springs pressed into the ground, with a
// cable in every five springs: every spring region and several ledger blocks.
ModelSpec lattice(Integrator integrator) {
  ModelSpec spec = testing::pressed_lattice({6, 5, 4}, 0.1999, {0.2, 0.1, 0.0},
                                            integrator == Integrator::implicit_euler ? 0.002 : 0.01);
  spec.sim.integrator = integrator;
  spec.sim.drag = 0.1;
  for (std::size_t s = 0; s < spec.springs.size(); s += 5) spec.springs[s].cable = true;
  return spec;
}

struct Frames : FrameObserver {
  void on_frame(const Model&, const State&, const LedgerSample&) override { ++count; }
  int count = 0;
};

std::string bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return std::to_string(u);
}

std::string ledger_bits(const RunResult& r) {
  const EnergyReport& e = r.energy;
  return bits(e.initial) + " " + bits(e.final) + " " + bits(e.max_rel_drift) + " " + bits(e.dissipated) +
         " " + bits(e.actuation) + " " + bits(e.max_created);
}

void expect_same_ledger_everywhere(const ModelSpec& spec) {
  const Model model = build_model(spec);
  std::string reference;
  for (const SimdTarget target : available_simd_targets())
    for (const int threads : {1, 2, 3})
      for (const std::uint64_t every : {0, 1, 7}) {
        SCOPED_TRACE(std::string(simd_target_name(target)) + ", " + std::to_string(threads) +
                     " threads, frames every " + std::to_string(every));
        State state = initial_state(spec);
        Frames frames;
        RunOptions o;
        o.simd = target;
        o.threads = threads;
        o.parallel_min_springs = 0;
        // the ledger's bits, not its verdict: explicit Euler makes energy here
        o.max_energy_created = std::numeric_limits<double>::infinity();
        o.observer = every > 0 ? &frames : nullptr;
        o.frame_every = every;
        const RunResult r = run(model, state, o);
        ASSERT_EQ(r.status, RunStatus::ok) << r.cause;
        EXPECT_NE(r.energy.actuation, 0.0);
        const std::string got = ledger_bits(r);
        if (reference.empty()) reference = got;
        EXPECT_EQ(got, reference);
        // the end of the run measured on its own
        EXPECT_EQ(bits(r.energy.final), bits(energy_terms(model, state).total()));
      }
}

class Ledger : public ::testing::TestWithParam<Integrator> {};

TEST_P(Ledger, SameBitsOnEveryTargetThreadCountAndWithFrames) {
  expect_same_ledger_everywhere(lattice(GetParam()));
}

// A run the ledger ends (energy made by too large a dt) ends at the same step
// for the same reason whether a frame sampled the state that gave it away or not.
TEST(Ledger, ItsVerdictDoesNotDependOnTheFrames) {
  ModelSpec spec = testing::notes_cube(0.05, 2.0, 5e-3);
  spec.sim.damping = 1.0;
  const Model model = build_model(spec);
  RunResult reference;
  for (const std::uint64_t every : {0, 1, 2, 7}) {
    SCOPED_TRACE("frames every " + std::to_string(every));
    State state = initial_state(spec);
    Frames frames;
    RunOptions o;
    o.observer = every > 0 ? &frames : nullptr;
    o.frame_every = every;
    const RunResult r = run(model, state, o);
    ASSERT_EQ(r.status, RunStatus::diverged);
    ASSERT_NE(r.cause.find("the integrator made"), std::string::npos) << r.cause;
    if (every == 0) reference = r;
    EXPECT_EQ(r.cause, reference.cause);
    EXPECT_EQ(r.steps, reference.steps);
    EXPECT_EQ(bits(r.energy.max_created), bits(reference.energy.max_created));
  }
}

// The lattice in free flight: nothing dissipates and momentum is conserved.
ModelSpec free_lattice(Integrator integrator) {
  ModelSpec spec = lattice(integrator);
  spec.ground.enabled = false;
  spec.sim.gravity = {0.0, 0.0, 0.0};
  spec.sim.damping = 1.0;
  spec.sim.drag = 0.0;
  return spec;
}

// Verlet keeps its end-of-step forces when nothing changes them afterwards:
// the state a step starts from was then measured by the step before.
TEST(Ledger, VerletReusingItsForcesKeepsTheSameBits) { expect_same_ledger_everywhere(free_lattice(Integrator::verlet)); }

// Symplectic Euler's mass pass sums the momentum too where it is conserved.
TEST(Ledger, SymplecticEulerInFreeFlightKeepsTheSameBits) {
  const ModelSpec spec = free_lattice(Integrator::symplectic_euler);
  expect_same_ledger_everywhere(spec);
  State state = initial_state(spec);
  RunOptions o;
  const RunResult r = run(build_model(spec), state, o);
  EXPECT_TRUE(std::isfinite(r.momentum_drift));
  EXPECT_LT(r.momentum_drift, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Integrators, Ledger, ::testing::ValuesIn(testing::kAllIntegrators),
                         testing::integrator_case_name);

TEST(Ledger, MomentumIsMeasuredOnlyWhereItIsConserved) {
  ModelSpec free;
  free.sim.gravity = {0.0, 0.0, 0.0};
  free.sim.duration = 0.05;
  LatticeParams l;
  l.cells = {2, 2, 1};
  l.velocity = {0.3, 0.0, 0.1};
  add_lattice(free, l);
  for (auto& m : free.masses) m.velocity[1] = 2.0 * m.position[0];
  State st = initial_state(free);
  const RunResult conserved = run(build_model(free), st, {});
  EXPECT_TRUE(build_model(free).features.conserves_momentum);
  EXPECT_LT(conserved.momentum_drift, 1e-12);
  ModelSpec grounded = free;
  grounded.ground.enabled = true;
  State sg = initial_state(grounded);
  EXPECT_FALSE(build_model(grounded).features.conserves_momentum);
  EXPECT_TRUE(std::isnan(run(build_model(grounded), sg, {}).momentum_drift));
}

// Masses without a spring between them have no spring terms, and their own
// are measured all the same: the ledger starts from the state's energy, ends
// at it, and balances in damped free fall (drift of order g dt t / z) with
// the damping's work counted once.
TEST(Ledger, AModelWithoutSpringsIsMeasuredToo) {
  for (const Integrator integrator : testing::kAllIntegrators) {
    SCOPED_TRACE(integrator_name(integrator));
    ModelSpec spec;
    spec.sim.integrator = integrator;
    spec.sim.duration = 0.05;
    spec.ground.enabled = false;
    spec.sim.damping = 0.999;
    for (const double z : {1.0, 2.0, 3.0}) spec.masses.push_back({0.1, {0.0, 0.0, z}, {0.5, 0.0, 0.0}});
    const Model model = build_model(spec);
    State state = initial_state(spec);
    const double start = energy_terms(model, state).total();
    RunOptions o;
    const RunResult r = run(model, state, o);
    ASSERT_EQ(r.status, RunStatus::ok) << r.cause;
    EXPECT_EQ(bits(r.energy.initial), bits(start));
    EXPECT_EQ(bits(r.energy.final), bits(energy_terms(model, state).total()));
    EXPECT_GT(r.energy.dissipated, 0.0);
    EXPECT_LT(r.energy.max_rel_drift, 1e-4);
  }
}

}  // namespace
}  // namespace springbok
