// A step far above the stability limit is caught and reported as diverged, with
// a cause and a time, never as a result.
#include <cmath>

#include <gtest/gtest.h>

#include "core/step.hpp"
#include "tests/core/integrators.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

class Diverges : public ::testing::TestWithParam<Integrator> {};

TEST_P(Diverges, AtTenTimesTheStabilityLimit) {
  // the notes' cube: omega_max = sqrt(8 k / m) = 894 rad/s, so dt_crit ~ 2/omega_max
  // = 2.2 ms for the symplectic schemes; 20 ms is far beyond every method's limit
  ModelSpec spec = testing::notes_cube(0.1, 2.0, 0.02);
  spec.sim.integrator = GetParam();
  for (bool track : {true, false}) {
    RunOptions options;
    options.track_energy = track;
    const auto run = testing::simulate(spec, options);
    EXPECT_EQ(run.result.status, RunStatus::diverged);
    EXPECT_FALSE(run.result.cause.empty());
    EXPECT_NE(run.result.cause.find("t = "), std::string::npos) << run.result.cause;
    EXPECT_LT(run.result.t_end, spec.sim.duration);
  }
}

TEST_P(Diverges, NotAtAStableStep) {
  ModelSpec spec = testing::notes_cube(0.1, 1.0, 1e-4);
  spec.sim.integrator = GetParam();
  if (GetParam() == Integrator::explicit_euler) spec.sim.dt = 1e-6;  // unstable otherwise
  if (GetParam() == Integrator::explicit_euler) spec.sim.duration = 0.1;
  const auto run = testing::simulate(spec);
  EXPECT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
}

INSTANTIATE_TEST_SUITE_P(Integrators, Diverges,
                         ::testing::ValuesIn(testing::kConditionallyStable), testing::integrator_case_name);

}  // namespace
}  // namespace springbok
