// The stability bisection against the linear theory on the smooth scene, and
// the time-step rescaling every sweep relies on.
#include "study/stability_study.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/model.hpp"
#include "core/stability.hpp"
#include "core/state.hpp"
#include "study/study_scenes.hpp"
#include "study/time_step.hpp"

namespace springbok::study {
namespace {

double theory(const StudyScene& scene, Integrator method) {
  const Model model = build_model(scene.spec);
  return stability_limit(method, max_natural_frequency(model, initial_state(scene.spec)));
}

class SmoothLimit : public ::testing::TestWithParam<Integrator> {};

// Just below and just above the limit 2/omega (2.785/omega for RK4), and the
// bisection lands within its resolution plus the criterion's 1% of it.
TEST_P(SmoothLimit, MeasuredAgreesWithTheory) {
  const StudyScene scene = two_masses_scene(0.5);
  const double limit = theory(scene, GetParam());
  StabilityConfig config;
  EXPECT_TRUE(probe_stability(scene, GetParam(), 0.97 * limit, config).stable);
  EXPECT_FALSE(probe_stability(scene, GetParam(), 1.03 * limit, config).stable);
  const StabilityRow row = largest_stable_dt(scene, GetParam(), config);
  EXPECT_GT(row.measured, 0.97 * limit);
  EXPECT_LT(row.measured, 1.03 * limit);
  EXPECT_GT(row.unstable, row.measured);
  EXPECT_LE(row.unstable / row.measured, 1.0 + config.resolution);
}

INSTANTIATE_TEST_SUITE_P(Study, SmoothLimit,
                         ::testing::Values(Integrator::symplectic_euler, Integrator::verlet, Integrator::rk4));

TEST(StabilityStudy, BackwardEulerIsStableEverywhereTried) {
  StabilityConfig config;
  config.dt_max = 0.02;
  const StabilityRow row = largest_stable_dt(two_masses_scene(0.5), Integrator::implicit_euler, config);
  EXPECT_TRUE(row.stable_everywhere);
}

TEST(StabilityStudy, ExplicitEulerGrowsEnergyAtTheSymplecticLimit) {
  const StudyScene scene = two_masses_scene(0.5);
  const StabilityProbe p = probe_stability(scene, Integrator::explicit_euler, 0.5 * theory(scene, Integrator::verlet), {});
  EXPECT_FALSE(p.stable);
}

TEST(TimeStep, HoldsTheDampingPerSecond) {
  ModelSpec spec = two_masses_scene(1.0).spec;
  spec.sim.damping = 0.999;  // per 1e-4 s
  for (double dt : {2.5e-5, 4e-4, 1.6e-3}) {
    const ModelSpec at = at_time_step(spec, dt);
    EXPECT_EQ(at.sim.dt, dt);
    EXPECT_NEAR(std::log(at.sim.damping) / dt, std::log(0.999) / 1e-4, 1e-9);
  }
  EXPECT_THROW(at_time_step(spec, 0.0), std::invalid_argument);
}

TEST(TwoMasses, ExactSolutionStartsAtTheSceneAndOscillatesAtSqrtKOverMu) {
  const ModelSpec spec = two_masses_scene(1.0).spec;
  const auto x0 = two_masses_exact(spec, 0.0);
  EXPECT_NEAR(x0[0], spec.masses[0].position[0], 1e-15);
  EXPECT_NEAR(x0[1], spec.masses[1].position[0], 1e-15);
  const double mu = 0.1 * 0.3 / 0.4, period = 2.0 * std::acos(-1.0) * std::sqrt(mu / 1e4);
  const auto x1 = two_masses_exact(spec, period);
  EXPECT_NEAR(x1[1] - x1[0], x0[1] - x0[0], 1e-12);
  const auto half = two_masses_exact(spec, 0.5 * period);
  EXPECT_NEAR(half[1] - half[0], 0.1 - 0.01, 1e-12);  // compressed by the stretch
}

}  // namespace
}  // namespace springbok::study
