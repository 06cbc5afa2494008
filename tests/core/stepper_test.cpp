// The stepper (core/stepper.hpp) is run()'s loop a step at a time: any chunks
// give run()'s bits, and springs changed between steps are what build_model
// makes of them, in both orders, breathing turned on after the build included.
#include <array>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/model.hpp"
#include "core/stepper.hpp"
#include "tests/core/same_state.hpp"
#include "tests/core/integrators.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

ModelSpec lattice() { return testing::pressed_lattice({2, 2, 3}, 0.0999, {0.1, 0.0, 0.0}, 0.05); }

Stepper stepper_of(const ModelSpec& spec, const RunOptions& options = {}) {
  return Stepper(build_model(spec), initial_state(spec), spec.springs, options);
}

std::vector<std::size_t> every_spring(const ModelSpec& spec) {
  std::vector<std::size_t> all(spec.springs.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return all;
}

class InChunks : public ::testing::TestWithParam<Integrator> {};

TEST_P(InChunks, StepsAreTheRunsBits) {
  ModelSpec spec = lattice();
  spec.sim.integrator = GetParam();
  const RunOptions options = testing::run_options_for(GetParam());
  const testing::Simulated run = testing::simulate(spec, options);
  ASSERT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  Stepper stepper = stepper_of(spec, options);
  for (const std::uint64_t n : {1, 2, 97, 400}) EXPECT_FALSE(stepper.step(n)) << stepper.cause();
  EXPECT_EQ(stepper.steps(), run.result.steps);
  testing::expect_same_state(stepper.state(), run.state);
}

TEST_P(InChunks, BreathingTurnedOnAfterTheBuildIsBreathingFromTheStart) {
  ModelSpec spec = lattice();
  spec.sim.integrator = GetParam();
  ModelSpec still = spec;
  for (SpringSpec& s : still.springs) s.amplitude = 0.0;
  const RunOptions options = testing::run_options_for(GetParam());
  Stepper stepper = stepper_of(still, options);
  ASSERT_FALSE(stepper.model().features.breathing);
  stepper.set_springs(spec.springs, every_spring(spec));
  const Model built = build_model(spec);
  EXPECT_TRUE(stepper.model().features.breathing);
  EXPECT_EQ(stepper.model().spring.rest_sin, built.spring.rest_sin);
  EXPECT_EQ(stepper.model().slot.rest_sin, built.slot.rest_sin);
  EXPECT_EQ(stepper.model().slot.rest_cos, built.slot.rest_cos);
  stepper.step(500);
  testing::expect_same_state(stepper.state(), testing::simulate(spec, options).state);
}

INSTANTIATE_TEST_SUITE_P(Integrators, InChunks, ::testing::ValuesIn(testing::kAllIntegrators),
                         testing::integrator_case_name);

TEST(SetSprings, RefusesWithoutChangingAnything) {
  const ModelSpec spec = lattice();
  Stepper stepper = stepper_of(spec);
  const Model before = stepper.model();
  const std::array<std::size_t, 2> first_two{0, 1};
  std::vector<SpringSpec> bad = spec.springs;
  bad[0].rest = 0.2;  // fine, but the next is refused: neither changes
  bad[1].rest = -0.1;
  EXPECT_THROW(stepper.set_springs(bad, first_two), std::invalid_argument);
  bad[1] = spec.springs[1];
  bad[1].b = bad[1].a;
  EXPECT_THROW(stepper.set_springs(bad, first_two), std::invalid_argument);
  const std::array<std::size_t, 1> missing{spec.springs.size()};
  EXPECT_THROW(stepper.set_springs(spec.springs, missing), std::invalid_argument);
  EXPECT_EQ(stepper.model().spring.rest, before.spring.rest);
  EXPECT_EQ(stepper.model().slot.rest, before.slot.rest);
  EXPECT_EQ(stepper.springs()[0].rest, spec.springs[0].rest);
}

TEST(Stepper, StopsAtTheStepThatDivergesAndTakesNoMore) {
  Stepper stepper = stepper_of(testing::notes_cube(0.1, 1.0, 0.02));
  EXPECT_TRUE(stepper.step(1000));
  const std::uint64_t steps = stepper.steps();
  EXPECT_LT(steps, 1000u);
  EXPECT_NE(stepper.cause().find("t = "), std::string::npos) << stepper.cause();
  EXPECT_TRUE(stepper.step(10));
  EXPECT_EQ(stepper.steps(), steps);
}

}  // namespace
}  // namespace springbok
