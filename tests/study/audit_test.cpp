// The champion audit on a small robot: every check is made, each changes
// what it says it changes, and the verdicts follow the tolerance.
#include "study/audit.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "body/fitness.hpp"
#include "core/scene.hpp"

namespace springbok::study {
namespace {

ModelSpec walking_cube() {
  std::ifstream in(std::string(SPRINGBOK_SOURCE_DIR) + "/scenes/walking_cube.toml");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), "walking_cube.toml").spec;
}

AuditConfig small_config() {
  AuditConfig c;
  c.settle = 0.2;
  c.duration = 0.6;
  c.noise_draws = 3;
  return c;
}

TEST(Audit, MakesEveryCheckAndMeasuresTheBaselineAsEvolutionDoes) {
  const ModelSpec robot = walking_cube();
  const AuditConfig config = small_config();
  const AuditReport r = run_audit(robot, config);

  FitnessConfig fitness;
  fitness.settle = config.settle;
  fitness.duration = config.duration;
  const std::vector<ModelSpec> one{robot};
  const Fitness expected = measure_fitness(one, fitness, {}).front();
  ASSERT_TRUE(r.baseline_valid);
  EXPECT_EQ(r.baseline, expected.distance);
  EXPECT_GT(r.baseline, 0.0);

  ASSERT_EQ(r.checks.size(), 4u);
  EXPECT_EQ(r.checks[0].name, "dt/4");
  EXPECT_EQ(r.checks[1].name, "verlet");
  EXPECT_EQ(r.checks[2].name, "spring noise");
  EXPECT_EQ(r.checks[3].name, "normal=reaction");
  EXPECT_EQ(r.checks[2].draws.size(), 3u);
  for (const AuditCheck& c : r.checks) {
    SCOPED_TRACE(c.name);
    ASSERT_TRUE(c.valid) << c.cause;
    EXPECT_NE(c.fitness, r.baseline);  // every check changes the physics it names
    EXPECT_DOUBLE_EQ(c.change, c.fitness - r.baseline);
    EXPECT_DOUBLE_EQ(c.relative, c.change / r.baseline);
    EXPECT_LE(c.spread_lo, c.fitness);
    EXPECT_GE(c.spread_hi, c.fitness);
    EXPECT_EQ(c.holds, std::abs(c.relative) <= config.tolerance);
    EXPECT_EQ(c.verdict.rfind(c.holds ? "holds" : "FAILS", 0), 0u) << c.verdict;
  }
  EXPECT_LT(r.checks[2].spread_lo, r.checks[2].spread_hi);  // the draws differ
}

TEST(Audit, ATinyToleranceFailsEveryCheck) {
  AuditConfig config = small_config();
  config.tolerance = 1e-12;
  const AuditReport r = run_audit(walking_cube(), config);
  EXPECT_EQ(r.failed, 4);
  for (const AuditCheck& c : r.checks) EXPECT_FALSE(c.holds) << c.name;
}

TEST(Audit, AVerletRobotIsCheckedAgainstRk4) {
  ModelSpec robot = walking_cube();
  robot.sim.integrator = Integrator::verlet;
  robot.ground.normal = FrictionNormal::reaction;
  const AuditReport r = run_audit(robot, small_config());
  EXPECT_EQ(r.checks[1].name, "rk4");
  EXPECT_EQ(r.checks[3].name, "normal=applied");
}

TEST(Audit, RefusesBadSettings) {
  AuditConfig config = small_config();
  config.duration = 0.0;
  EXPECT_THROW(run_audit(walking_cube(), config), std::invalid_argument);
  config = small_config();
  config.noise_draws = 0;
  EXPECT_THROW(run_audit(walking_cube(), config), std::invalid_argument);
}

TEST(SpringNoise, IsSeededAndAboutOnePercent) {
  const ModelSpec robot = walking_cube();
  const ModelSpec a = with_spring_noise(robot, 0.01, 7, 0), again = with_spring_noise(robot, 0.01, 7, 0);
  const ModelSpec other = with_spring_noise(robot, 0.01, 7, 1);
  double sum2 = 0.0;
  for (std::size_t s = 0; s < robot.springs.size(); ++s) {
    EXPECT_EQ(a.springs[s].k, again.springs[s].k);
    EXPECT_NE(a.springs[s].k, other.springs[s].k);
    const double z = a.springs[s].k / robot.springs[s].k - 1.0;
    EXPECT_LT(std::abs(z), 0.05);  // 5 sigma
    sum2 += z * z;
    EXPECT_EQ(a.springs[s].rest, robot.springs[s].rest);  // rest lengths are the body, not the gait
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(robot.springs.size()));
  EXPECT_GT(rms, 0.005);
  EXPECT_LT(rms, 0.015);
}

}  // namespace
}  // namespace springbok::study
