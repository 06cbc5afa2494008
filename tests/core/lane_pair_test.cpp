// Two models of one shape stepped side by side in SSE2 lanes end bit for bit
// where run() takes each alone, with every feature the lanes support; pairs in
// which a model diverges fall back to run(); evaluate_batch's results do not
// depend on the pairing or the order of the batch.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/batch.hpp"
#include "core/lane_pair.hpp"
#include "core/model.hpp"
#include "core/primitives.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "tests/core/same_state.hpp"

namespace springbok {
namespace {

// A small lattice pressed into the ground, breathing, damped, with friction;
// `seed` varies every spring's k, b and c and the initial velocities (a moving
// robot slides, one at rest meets the static cone).
ModelSpec robot(std::uint64_t seed) {
  ModelSpec spec;
  spec.sim.dt = 1e-4;
  spec.sim.duration = 0.3;
  spec.sim.omega = 6.0;
  spec.sim.damping = 0.999;
  spec.ground.enabled = true;
  LatticeParams lattice;
  lattice.cells = {3, 2, 2};
  lattice.center = {0.0, 0.0, 0.0999};
  add_lattice(spec, lattice);
  std::uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  const auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (SpringSpec& s : spec.springs) {
    s.k = uniform(5000.0, 15000.0);
    s.amplitude = uniform(0.0, 0.15);
    s.phase = uniform(0.0, 6.28);
  }
  if (seed % 2 == 1)
    for (MassSpec& m : spec.masses) m.velocity = {uniform(-0.3, 0.3), uniform(-0.3, 0.3), 0.0};
  return spec;
}

struct Alone {
  State state;
  RunResult result;
};

Alone run_alone(const ModelSpec& spec) {
  const Model m = build_model(spec);
  Alone a{initial_state(spec), {}};
  RunOptions o;
  o.track_energy = false;
  a.result = run(m, a.state, o);
  return a;
}

using testing::expect_same_state;

// Without SSE2 no two models share lanes and every model runs alone.
#if defined(__SSE2__)
#define REQUIRE_LANES()
#else
#define REQUIRE_LANES() GTEST_SKIP() << "no SSE2: models never share lanes"
#endif

void expect_same(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.cause, b.cause);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.force_evaluations, b.force_evaluations);
  EXPECT_EQ(a.t_end, b.t_end);
  EXPECT_EQ(a.com_start, b.com_start);
  EXPECT_EQ(a.com_end, b.com_end);
  EXPECT_EQ(a.displacement, b.displacement);
  EXPECT_EQ(a.threads, b.threads);
}

// Steps specs a and b side by side and compares each with its run alone.
void expect_pair_matches_alone(const ModelSpec& a, const ModelSpec& b) {
  const Model ma = build_model(a), mb = build_model(b);
  ASSERT_TRUE(can_share_lanes(ma, mb));
  State sa = initial_state(a), sb = initial_state(b);
  RunOptions o;
  o.track_energy = false;
  const auto both = run_lane_pair(ma, mb, sa, sb, o);
  ASSERT_TRUE(both.has_value());
  const Alone alone_a = run_alone(a), alone_b = run_alone(b);
  ASSERT_EQ(alone_a.result.status, RunStatus::ok);
  ASSERT_EQ(alone_b.result.status, RunStatus::ok);
  expect_same_state(sa, alone_a.state);
  expect_same_state(sb, alone_b.state);
  expect_same((*both)[0], alone_a.result);
  expect_same((*both)[1], alone_b.result);
  EXPECT_NE(alone_a.result.displacement, alone_b.result.displacement);  // two different robots
}

using Variant = std::function<void(ModelSpec&, int lane)>;

struct Case {
  std::string name;
  Variant change;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class LanePairMatchesRun : public ::testing::TestWithParam<Case> {};

TEST_P(LanePairMatchesRun, BitForBit) {
  REQUIRE_LANES();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ModelSpec a = robot(seed), b = robot(seed + 10);
    GetParam().change(a, 0);
    GetParam().change(b, 1);
    SCOPED_TRACE("seeds " + std::to_string(seed) + ", " + std::to_string(seed + 10));
    expect_pair_matches_alone(a, b);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Features, LanePairMatchesRun,
    ::testing::Values(
        Case{"all_on", [](ModelSpec&, int) {}},
        Case{"cables_differ",
             [](ModelSpec& s, int lane) {
               for (std::size_t i = static_cast<std::size_t>(lane); i < s.springs.size(); i += 3)
                 s.springs[i].cable = true;
             }},
        Case{"anchors_and_locked_axes_differ",
             [](ModelSpec& s, int lane) {
               s.masses[static_cast<std::size_t>(lane)].fixed = true;
               s.masses[5].locked_axes = {lane == 0, lane == 1, false};
               s.masses[7].mass = 0.1 + 0.05 * lane;
             }},
        Case{"reaction_normal", [](ModelSpec& s, int) { s.ground.normal = FrictionNormal::reaction; }},
        Case{"ground_without_friction",
             [](ModelSpec& s, int) { s.ground.mu_s = s.ground.mu_k = 0.0; }},
        Case{"free_flight",
             [](ModelSpec& s, int) {
               s.ground.enabled = false;
               s.sim.gravity = {0.0, 0.0, 0.0};
             }},
        Case{"no_damping_no_breathing",
             [](ModelSpec& s, int) {
               s.sim.damping = 1.0;
               for (SpringSpec& sp : s.springs) sp.amplitude = 0.0;
             }},
        Case{"breathing_ramp", [](ModelSpec& s, int) { s.sim.breathing_ramp = 0.1; }}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(LanePair, DifferentShapesOrSettingsDoNotShare) {
  REQUIRE_LANES();
  const ModelSpec base = robot(1);
  const Model m = build_model(base);
  const auto differs = [&](const std::function<void(ModelSpec&)>& change) {
    ModelSpec other = base;
    change(other);
    return !can_share_lanes(m, build_model(other));
  };
  EXPECT_FALSE(differs([](ModelSpec&) {}));
  EXPECT_FALSE(differs([](ModelSpec& s) { s.springs[3].k *= 2.0; }));  // per-model values share
  EXPECT_TRUE(differs([](ModelSpec& s) { s.springs.pop_back(); }));
  EXPECT_TRUE(differs([](ModelSpec& s) { std::swap(s.springs[0].a, s.springs[0].b); }));
  EXPECT_TRUE(differs([](ModelSpec& s) { s.sim.dt = 2e-4; }));
  EXPECT_TRUE(differs([](ModelSpec& s) { s.sim.duration = 0.2; }));
  EXPECT_TRUE(differs([](ModelSpec& s) { s.sim.omega = 5.0; }));
  EXPECT_TRUE(differs([](ModelSpec& s) { s.sim.damping = 0.99; }));
  EXPECT_TRUE(differs([](ModelSpec& s) { s.sim.drag = 0.1; }));
  EXPECT_TRUE(differs([](ModelSpec& s) { s.sim.integrator = Integrator::verlet; }));
  EXPECT_TRUE(differs([](ModelSpec& s) { s.ground.mu_k = 0.5; }));
  EXPECT_TRUE(differs([](ModelSpec& s) { s.springs[0].cable = true; }));  // cables on in one only
}

TEST(LanePair, RefusesWhatItCannotDo) {
  const ModelSpec a = robot(1), b = robot(2);
  const Model ma = build_model(a), mb = build_model(b);
  ModelSpec other = b;
  other.sim.dt = 2e-4;
  const Model mo = build_model(other);
  State sa = initial_state(a), sb = initial_state(b);
  RunOptions o;
  o.track_energy = false;
  EXPECT_THROW(run_lane_pair(ma, mo, sa, sb, o), std::invalid_argument);
  sb.t = 0.5;
  EXPECT_THROW(run_lane_pair(ma, mb, sa, sb, o), std::invalid_argument);
  sb.t = sa.t;
  o.track_energy = true;
  EXPECT_THROW(run_lane_pair(ma, mb, sa, sb, o), std::invalid_argument);
}

// A genome that blows up: stiff springs far beyond the step's stability limit.
ModelSpec diverging(std::uint64_t seed) {
  ModelSpec spec = robot(seed);
  for (SpringSpec& s : spec.springs) s.k *= 1e4;
  return spec;
}

TEST(LanePair, ADivergingModelLeavesBothStatesAsTheyCame) {
  REQUIRE_LANES();
  const ModelSpec a = robot(1), b = diverging(2);
  const Model ma = build_model(a), mb = build_model(b);
  ASSERT_TRUE(can_share_lanes(ma, mb));
  State sa = initial_state(a), sb = initial_state(b);
  RunOptions o;
  o.track_energy = false;
  EXPECT_FALSE(run_lane_pair(ma, mb, sa, sb, o).has_value());
  expect_same_state(sa, initial_state(a));
  expect_same_state(sb, initial_state(b));
}

std::vector<Evaluation> evaluate(const std::vector<ModelSpec>& specs, bool share_lanes,
                                 int threads) {
  std::vector<Model> models;
  std::vector<State> states;
  for (const ModelSpec& s : specs) {
    models.push_back(build_model(s));
    states.push_back(initial_state(s));
  }
  BatchOptions o;
  o.threads = threads;
  o.share_lanes = share_lanes;
  return evaluate_batch(models, states, o);
}

void expect_same(const Evaluation& a, const Evaluation& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.cause, b.cause);
  EXPECT_EQ(a.displacement, b.displacement);
  EXPECT_EQ(a.com_start, b.com_start);
  EXPECT_EQ(a.com_end, b.com_end);
  EXPECT_EQ(a.steps, b.steps);
}

TEST(LanePair, BatchResultsDoNotDependOnPairingOrderOrThreads) {
  // two shapes interleaved, an odd count, and a diverging model among them
  std::vector<ModelSpec> specs;
  for (std::uint64_t seed = 1; seed <= 7; ++seed) {
    specs.push_back(seed == 4 ? diverging(seed) : robot(seed));
    ModelSpec cube;
    cube.sim = specs.back().sim;
    cube.ground = specs.back().ground;
    CubeParams c;
    c.center = {0.0, 0.0, 0.0499};
    c.material.amplitude = 0.02 * static_cast<double>(seed);
    add_cube(cube, c);
    if (seed <= 4) specs.push_back(cube);
  }
  const std::vector<Evaluation> alone = evaluate(specs, false, 1);
  ASSERT_EQ(alone[6].status, RunStatus::diverged);  // seed 4
  EXPECT_FALSE(alone[6].cause.empty());
  for (bool share : {true, false})
    for (int threads : {1, 2}) {
      const std::vector<Evaluation> got = evaluate(specs, share, threads);
      for (std::size_t i = 0; i < specs.size(); ++i) {
        SCOPED_TRACE("model " + std::to_string(i) + (share ? ", lanes" : ", alone") + ", " +
                     std::to_string(threads) + " threads");
        expect_same(got[i], alone[i]);
      }
    }
  std::vector<ModelSpec> reversed(specs.rbegin(), specs.rend());
  const std::vector<Evaluation> back = evaluate(reversed, true, 2);
  for (std::size_t i = 0; i < specs.size(); ++i) expect_same(back[specs.size() - 1 - i], alone[i]);
}

}  // namespace
}  // namespace springbok
