// Robots stepped side by side in the lanes of a register end bit for bit where
// run() takes each alone: on every SIMD target the CPU runs, at every width,
// with every feature, robots of one shape and robots of different shapes cut
// from one grid, in one merged spring order or each in its own; a diverging robot is reported as run() reports it; a batch's
// results do not depend on who shares lanes, the order, the threads or the target.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "core/batch.hpp"
#include "core/lane_group.hpp"
#include "core/lane_kernel.hpp"
#include "core/model.hpp"
#include "core/simd_target.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "tests/core/feature_sets.hpp"
#include "tests/core/integrators.hpp"
#include "tests/core/same_state.hpp"

namespace springbok {
namespace {

using testing::expect_same_state;
using testing::FeatureSet;

struct Alone {
  State state;
  RunResult result;
};

Alone run_alone(const ModelSpec& spec) {
  const Model m = build_model(spec);
  Alone a{initial_state(spec), {}};
  RunOptions o;
  o.track_energy = false;
  o.simd = SimdTarget::scalar;  // the reference
  a.result = run(m, a.state, o);
  return a;
}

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

// Runs the specs side by side in one group of `width` lanes on `target` and
// compares each robot with its run alone on the scalar target.
void expect_group_matches_alone(const std::vector<ModelSpec>& specs, std::size_t width,
                                SimdTarget target) {
  std::vector<Model> models;
  std::vector<State> states;
  for (const ModelSpec& s : specs) {
    models.push_back(build_model(s));
    states.push_back(initial_state(s));
  }
  std::vector<const Model*> robots;
  std::vector<State*> together;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    robots.push_back(&models[i]);
    together.push_back(&states[i]);
  }
  std::optional<LaneGroup> group = LaneGroup::make(robots, width);
  ASSERT_TRUE(group.has_value());
  RunOptions o;
  o.track_energy = false;
  const std::vector<RunResult> got = group->run(together, o, lane_kernels(target));
  for (std::size_t i = 0; i < specs.size(); ++i) {
    SCOPED_TRACE("robot " + std::to_string(i));
    const Alone alone = run_alone(specs[i]);
    expect_same_state(states[i], alone.state);
    expect_same(got[i], alone.result);
    EXPECT_EQ(got[i].simd, target);
  }
}

// (feature set, target, width): every target compiled in at every width its
// registers hold, skipped where the CPU cannot run it.
using Case = std::tuple<FeatureSet, SimdTarget, std::size_t>;

std::vector<std::tuple<SimdTarget, std::size_t>> targets_and_widths() {
  std::vector<std::tuple<SimdTarget, std::size_t>> out;
  for (const SimdTarget t : compiled_simd_targets())
    for (std::size_t w = 2; w <= simd_target_lanes(t); w *= 2) out.emplace_back(t, w);
  return out;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const FeatureSet& f : testing::feature_sets())
    for (const auto& [t, w] : targets_and_widths()) out.emplace_back(f, t, w);
  return out;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return std::get<0>(info.param).name + "_" + std::string(simd_target_name(std::get<1>(info.param))) + "_" +
         std::to_string(std::get<2>(info.param));
}

// GTEST_SKIP returns from the function it is in: the test's own body.
#define SKIP_UNLESS_AVAILABLE(target)                                                  \
  if (!simd_target_available(target))                                                 \
  GTEST_SKIP() << simd_target_name(target) << ": this CPU does not run it (it runs " \
               << available_simd_target_names() << ")"

class SameShape : public ::testing::TestWithParam<Case> {};

TEST_P(SameShape, EachRobotAsAlone) {
  const auto& [features, target, width] = GetParam();
  SKIP_UNLESS_AVAILABLE(target);
  // width robots, one lane each, and a group with an empty lane (a copy runs there)
  for (const std::size_t robots : {width, width - 1}) {
    std::vector<ModelSpec> specs;
    for (std::size_t r = 0; r < robots; ++r) {
      specs.push_back(testing::robot(r + 1, 0.2));
      features.change(specs.back(), static_cast<int>(r));
    }
    SCOPED_TRACE(std::to_string(robots) + " robots");
    expect_group_matches_alone(specs, width, target);
  }
}

INSTANTIATE_TEST_SUITE_P(FeaturesTargetsWidths, SameShape, ::testing::ValuesIn(cases()), case_name);

// A grid's lattice and bodies cut from it: cell c of a 4 x 3 x 2 grid is kept
// when bit c of `cells` is set; masses keep the grid's corner numbers as sites
// and the springs the grid's order, as a body cut by a decoder would.
ModelSpec cut(std::uint32_t cells, std::uint64_t seed) {
  ModelSpec grid = testing::robot(seed, 0.2);  // 3 x 2 x 2 cells
  ModelSpec body;
  body.sim = grid.sim;
  body.ground = grid.ground;
  body.site_space = 7;
  // a mass stays when some kept spring needs it; a spring stays when both its
  // ends lie in kept cells (here: when the cell of its lower end is kept)
  const auto cell_of = [&](std::int32_t node) {
    const int i = node % 4, j = (node / 4) % 3, k = node / 12;
    return std::min(i, 2) + 3 * (std::min(j, 1) + 2 * std::min(k, 1));
  };
  std::vector<std::int32_t> index(grid.masses.size(), -1);
  std::vector<bool> used(grid.masses.size(), false);
  for (const SpringSpec& s : grid.springs)
    if ((cells >> cell_of(std::min(s.a, s.b))) & 1u) used[s.a] = used[s.b] = true;
  for (std::size_t i = 0; i < grid.masses.size(); ++i)
    if (used[i]) {
      index[i] = static_cast<std::int32_t>(body.masses.size());
      body.masses.push_back(grid.masses[i]);
      body.masses.back().site = static_cast<std::int64_t>(i);
    }
  for (SpringSpec s : grid.springs)
    if ((cells >> cell_of(std::min(s.a, s.b))) & 1u) {
      s.a = index[s.a];
      s.b = index[s.b];
      body.springs.push_back(s);
    }
  return body;
}

class DifferentShapes : public ::testing::TestWithParam<SimdTarget> {};

TEST_P(DifferentShapes, EachRobotAsAlone) {
  const SimdTarget target = GetParam();
  SKIP_UNLESS_AVAILABLE(target);
  const std::size_t width = std::min<std::size_t>(4, simd_target_lanes(target));
  std::vector<ModelSpec> specs = {cut(0xFFF, 1), cut(0x0F3, 2), cut(0xA5F, 3), cut(0x3C3, 4)};
  specs.resize(width);
  expect_group_matches_alone(specs, width, target);
}

std::vector<SimdTarget> wide_targets() {
  std::vector<SimdTarget> out;
  for (const SimdTarget t : compiled_simd_targets())
    if (simd_target_lanes(t) > 1) out.push_back(t);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Targets, DifferentShapes, ::testing::ValuesIn(wide_targets()),
                         [](const ::testing::TestParamInfo<SimdTarget>& info) {
                           return std::string(simd_target_name(info.param));
                         });

// A body whose springs are listed in an order of its own (shuffled by
// `seed`): at most masses no list keeps both its sums and another body's, so
// each lane of their group sums in its own robot's order.
ModelSpec reordered(ModelSpec body, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::shuffle(body.springs.begin(), body.springs.end(), rng);
  return body;
}

// `robots` bodies cut from one grid, each in its own spring order.
std::vector<ModelSpec> own_order_bodies(std::size_t robots, double duration) {
  const std::uint32_t cells[] = {0xFFF, 0x0F3, 0xA5F, 0x3C3, 0xFF0, 0x7E7, 0xCCF, 0x99F};
  std::vector<ModelSpec> out;
  for (std::size_t r = 0; r < robots; ++r) {
    out.push_back(reordered(cut(cells[r], r + 1), 100 + r));
    out.back().sim.duration = duration;
  }
  return out;
}

bool sums_in_own_orders(const std::vector<ModelSpec>& specs, std::size_t width) {
  std::vector<Model> models;
  for (const ModelSpec& s : specs) models.push_back(build_model(s));
  std::vector<const Model*> robots;
  for (const Model& m : models) robots.push_back(&m);
  const std::optional<LaneGroup> group = LaneGroup::make(robots, width);
  return group.has_value() && group->own_orders();
}

class OwnOrders : public ::testing::TestWithParam<Case> {};

TEST_P(OwnOrders, EachRobotAsAlone) {
  const auto& [features, target, width] = GetParam();
  SKIP_UNLESS_AVAILABLE(target);
  for (const std::size_t robots : {width, width - 1}) {
    std::vector<ModelSpec> specs = own_order_bodies(robots, 0.2);
    for (std::size_t r = 0; r < robots; ++r) features.change(specs[r], static_cast<int>(r));
    SCOPED_TRACE(std::to_string(robots) + " robots");
    if (robots > 1) EXPECT_TRUE(sums_in_own_orders(specs, width));
    expect_group_matches_alone(specs, width, target);
  }
}

INSTANTIATE_TEST_SUITE_P(FeaturesTargetsWidths, OwnOrders, ::testing::ValuesIn(cases()), case_name);

// Every integrator that steps side by side, every feature on, at every width.
using IntegratorCase = std::tuple<Integrator, SimdTarget, std::size_t>;

std::vector<IntegratorCase> integrator_cases() {
  std::vector<IntegratorCase> out;
  for (const Integrator i : testing::kAllIntegrators)
    if (steps_side_by_side(i))
      for (const auto& [t, w] : targets_and_widths()) out.emplace_back(i, t, w);
  return out;
}

class EveryIntegrator : public ::testing::TestWithParam<IntegratorCase> {};

TEST_P(EveryIntegrator, EachRobotAsAlone) {
  const auto& [integrator, target, width] = GetParam();
  SKIP_UNLESS_AVAILABLE(target);
  std::vector<ModelSpec> specs;
  for (std::size_t r = 0; r < width; ++r) {
    specs.push_back(testing::robot(r + 1, 0.1));
    specs.back().sim.integrator = integrator;
    specs.back().sim.drag = 0.2;
    for (std::size_t s = r; s < specs.back().springs.size(); s += 4) specs.back().springs[s].cable = true;
  }
  expect_group_matches_alone(specs, width, target);
  SCOPED_TRACE("bodies each in its own spring order");
  std::vector<ModelSpec> own = own_order_bodies(width, 0.1);
  for (ModelSpec& spec : own) {
    spec.sim.integrator = integrator;
    spec.sim.drag = 0.2;
  }
  expect_group_matches_alone(own, width, target);
}

INSTANTIATE_TEST_SUITE_P(IntegratorsTargetsWidths, EveryIntegrator, ::testing::ValuesIn(integrator_cases()),
                         [](const ::testing::TestParamInfo<IntegratorCase>& info) {
                           return std::string(integrator_name(std::get<0>(info.param))) + "_" +
                                  std::string(simd_target_name(std::get<1>(info.param))) + "_" +
                                  std::to_string(std::get<2>(info.param));
                         });

TEST(LaneGroup, RobotsWhoseSpringOrdersConflictSumEachInItsOwnOrder) {
  const ModelSpec a = cut(0xFFF, 1);
  ModelSpec b = a;
  // two springs of mass 0 (both with end a = 0) in the other order: no order of
  // the union's list keeps both robots' sums
  std::vector<std::size_t> of_mass_0;
  for (std::size_t s = 0; s < b.springs.size(); ++s)
    if (b.springs[s].a == 0) of_mass_0.push_back(s);
  ASSERT_GE(of_mass_0.size(), 2u);
  std::swap(b.springs[of_mass_0[0]], b.springs[of_mass_0[1]]);
  EXPECT_TRUE(sums_in_own_orders({a, b}, 2));
  EXPECT_FALSE(sums_in_own_orders({a, a}, 2));
  EXPECT_FALSE(sums_in_own_orders({a, cut(0x0F3, 2)}, 2));  // cut in the grid's order: one merged list
  for (const SimdTarget target : wide_targets()) {
    if (!simd_target_available(target)) continue;
    SCOPED_TRACE(simd_target_name(target));
    expect_group_matches_alone({a, b}, 2, target);
  }
}

TEST(LaneGroup, DifferentSettingsDoNotShare) {
  const ModelSpec base = testing::robot(1);
  const Model m = build_model(base);
  const auto shares = [&](void (*change)(ModelSpec&)) {
    ModelSpec other = base;
    change(other);
    const Model o = build_model(other);
    const std::vector<const Model*> robots{&m, &o};
    return LaneGroup::make(robots, 2).has_value();
  };
  EXPECT_TRUE(shares([](ModelSpec&) {}));
  EXPECT_TRUE(shares([](ModelSpec& s) { s.springs[3].k *= 2.0; }));  // per-robot values share
  EXPECT_TRUE(shares([](ModelSpec& s) { s.springs[0].cable = true; }));
  EXPECT_FALSE(shares([](ModelSpec& s) { s.sim.integrator = Integrator::explicit_euler; }));
  EXPECT_FALSE(shares([](ModelSpec& s) { s.sim.dt = 2e-4; }));
  EXPECT_FALSE(shares([](ModelSpec& s) { s.sim.duration = 0.2; }));
  EXPECT_FALSE(shares([](ModelSpec& s) { s.sim.omega = 5.0; }));
  EXPECT_FALSE(shares([](ModelSpec& s) { s.sim.damping = 0.99; }));
  EXPECT_FALSE(shares([](ModelSpec& s) { s.sim.drag = 0.1; }));
  EXPECT_FALSE(shares([](ModelSpec& s) { s.ground.mu_k = 0.5; }));
  ModelSpec implicit = base;
  implicit.sim.integrator = Integrator::implicit_euler;
  const Model mi = build_model(implicit);
  const std::vector<const Model*> both_implicit{&mi, &mi};
  EXPECT_FALSE(LaneGroup::make(both_implicit, 2).has_value());  // implicit Euler steps one model
}

// A genome that blows up: stiff springs far beyond the step's stability limit.
ModelSpec diverging(std::uint64_t seed) {
  ModelSpec spec = testing::robot(seed, 0.2);
  for (SpringSpec& s : spec.springs) s.k *= 1e4;
  return spec;
}

TEST(LaneGroup, MoreLanesThanTheTargetsRegistersHoldAreRefused) {
  const Model a = build_model(testing::robot(1, 0.2)), b = build_model(testing::robot(2, 0.2));
  const Model* robots[] = {&a, &b};
  std::optional<LaneGroup> group = LaneGroup::make(robots, 2);
  ASSERT_TRUE(group.has_value());
  State sa = initial_state(testing::robot(1, 0.2)), sb = initial_state(testing::robot(2, 0.2));
  State* states[] = {&sa, &sb};
  EXPECT_THROW(group->run(states, RunOptions{}, lane_kernels(SimdTarget::scalar)), std::invalid_argument);
}

TEST(LaneGroup, ADivergingRobotIsReportedAsAloneAndTheOthersGoOn) {
  for (const Integrator integrator : {Integrator::symplectic_euler, Integrator::rk4}) {
    SCOPED_TRACE(std::string(integrator_name(integrator)));
    // as many robots as the widest target's registers hold, up to three
    const SimdTarget target = available_simd_targets().front();
    const std::size_t width = std::min<std::size_t>(4, lane_kernels(target).max_width);
    if (width < 2) GTEST_SKIP() << "no SIMD target wider than one double on this CPU";
    std::vector<ModelSpec> specs = {testing::robot(1, 0.2), diverging(2), testing::robot(3, 0.2)};
    specs.resize(std::min<std::size_t>(3, width));
    for (ModelSpec& s : specs) s.sim.integrator = integrator;
    expect_group_matches_alone(specs, width, target);
    EXPECT_EQ(run_alone(specs[1]).result.status, RunStatus::diverged);
  }
}

std::vector<Evaluation> evaluate(const std::vector<ModelSpec>& specs, const BatchOptions& o) {
  std::vector<Model> models;
  std::vector<State> states;
  for (const ModelSpec& s : specs) {
    models.push_back(build_model(s));
    states.push_back(initial_state(s));
  }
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

TEST(LaneGroup, ABatchSharesLanesBetweenFullBodiesWhoseOrdersConflictOnly) {
  // one body in two spring orders: a union as full as can be, shared; a body
  // and a small piece of it in conflicting orders: too empty a union, alone
  const ModelSpec body = cut(0xFFF, 1);
  const std::vector<ModelSpec> full = {body, reordered(body, 7)};
  const std::vector<ModelSpec> sparse = {body, reordered(cut(0x001, 2), 7)};
  BatchOptions o;
  o.max_lanes = 2;
  o.threads = 1;
  if (lane_kernels(default_simd_target()).max_width < 2) GTEST_SKIP() << "no SIMD target wider than one double";
  for (const Evaluation& e : evaluate(full, o)) EXPECT_EQ(e.lanes, 2u);
  for (const Evaluation& e : evaluate(sparse, o)) EXPECT_EQ(e.lanes, 1u);
}

TEST(LaneGroup, BatchResultsDoNotDependOnLanesOrderThreadsOrTarget) {
  // one shape several times, bodies cut from a grid (two in spring orders of
  // their own), a cube, odd counts and a diverging robot among them
  std::vector<ModelSpec> specs;
  for (std::uint64_t seed = 1; seed <= 7; ++seed) specs.push_back(seed == 4 ? diverging(seed) : testing::robot(seed, 0.2));
  for (const std::uint32_t cells : {0xFFFu, 0x0F3u, 0xA5Fu}) specs.push_back(cut(cells, cells));
  for (const std::uint32_t cells : {0xFF0u, 0x7E7u}) specs.push_back(reordered(cut(cells, cells), cells));
  ModelSpec cube;
  cube.sim = specs[0].sim;
  cube.ground = specs[0].ground;
  CubeParams c;
  c.center = {0.0, 0.0, 0.0499};
  c.material.amplitude = 0.05;
  add_cube(cube, c);
  specs.push_back(cube);

  BatchOptions alone;
  alone.share_lanes = false;
  alone.threads = 1;
  alone.simd = SimdTarget::scalar;
  const std::vector<Evaluation> reference = evaluate(specs, alone);
  ASSERT_EQ(reference[3].status, RunStatus::diverged);
  for (const SimdTarget target : available_simd_targets())
    for (const std::size_t lanes : {2u, 8u})
      for (const int threads : {1, 2}) {
        BatchOptions o;
        o.simd = target;
        o.max_lanes = lanes;
        o.threads = threads;
        o.min_fill = o.min_own_fill = 0.0;  // every robot that can share does
        const std::vector<Evaluation> got = evaluate(specs, o);
        for (std::size_t i = 0; i < specs.size(); ++i) {
          SCOPED_TRACE(std::string(simd_target_name(target)) + ", " + std::to_string(lanes) +
                       " lanes, " + std::to_string(threads) + " threads, robot " + std::to_string(i));
          expect_same(got[i], reference[i]);
        }
      }
  std::vector<ModelSpec> reversed(specs.rbegin(), specs.rend());
  const std::vector<Evaluation> back = evaluate(reversed, BatchOptions{});
  for (std::size_t i = 0; i < specs.size(); ++i) expect_same(back[specs.size() - 1 - i], reference[i]);
}

}  // namespace
}  // namespace springbok
