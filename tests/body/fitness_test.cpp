// Fitness over the physics: the measured phase starts after the settle time,
// a diverging genome is invalid without disturbing the rest of its batch, and
// results do not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "../evolution/fixtures.hpp"
#include "body/evaluator.hpp"
#include "body/fitness.hpp"
#include "body/gait_space.hpp"
#include "core/scene.hpp"
#include "evolution/config.hpp"

namespace springbok {
namespace {

ModelSpec walking_cube() {
  const std::filesystem::path path = std::filesystem::path(SPRINGBOK_SOURCE_DIR) / "scenes" / "walking_cube.toml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path.string()).spec;
}

PhysicsConfig notes_physics() { return default_config().physics; }

// the walking cube's own gait, as a genome on its own body
struct Walker {
  GenomeConfig genome;
  std::unique_ptr<GaitSpace> space;
  GaitGenome gait;
};

Walker walker() {
  Walker w;
  w.genome = default_config().genome;
  w.genome.kind = GenomeKind::gait;
  const ModelSpec scene = walking_cube();
  w.space = std::make_unique<GaitSpace>(scene, w.genome, notes_physics());
  for (const auto& s : scene.springs) {
    w.gait.k.push_back(s.k);
    w.gait.b.push_back(s.amplitude);
    w.gait.c.push_back(s.phase);
  }
  w.gait.omega = scene.sim.omega;
  return w;
}

TEST(Fitness, TheWalkingCubeWalksAndAStillCubeDoesNot) {
  const Walker w = walker();
  ASSERT_EQ(w.space->check(w.gait), "");
  GaitGenome still = w.gait;
  std::fill(still.b.begin(), still.b.end(), 0.0);
  const FitnessConfig fitness{0.5, 3.0, false, {}};
  const std::vector<ModelSpec> specs{w.space->decode(w.gait), w.space->decode(still)};
  const auto f = measure_fitness(specs, fitness, {});
  ASSERT_TRUE(f[0].valid && f[1].valid);
  std::cout << "[ measured ] walking cube " << f[0].distance << " m in 3 s after 0.5 s settle; still cube "
            << f[1].distance << " m\n";
  EXPECT_GT(f[0].distance, 0.03);
  EXPECT_LT(f[1].distance, 1e-6);   // it only settles onto the ground, straight down
  EXPECT_DOUBLE_EQ(f[0].body_length, 0.1);
}

TEST(Fitness, MeasuresFromTheSettledStateNotFromTheStart) {
  // a cube given a horizontal push slides during the settle time and stops;
  // the measured phase starts after it has stopped
  ModelSpec pushed = test::cube_body();
  for (auto& m : pushed.masses) m.velocity = {0.5, 0.0, 0.0};
  pushed.sim = notes_physics().sim;
  pushed.ground = notes_physics().ground;
  const std::vector<ModelSpec> specs{pushed};
  const auto short_settle = measure_fitness(specs, {0.0, 1.0, false, {}}, {});
  const auto long_settle = measure_fitness(specs, {1.0, 1.0, false, {}}, {});
  ASSERT_TRUE(short_settle[0].valid && long_settle[0].valid);
  std::cout << "[ measured ] pushed cube: " << short_settle[0].distance << " m measured from t = 0, "
            << long_settle[0].distance << " m from t = 1 s\n";
  EXPECT_GT(short_settle[0].distance, 0.005);
  EXPECT_LT(long_settle[0].distance, 1e-3 * short_settle[0].distance);
}

TEST(Fitness, PerBodyLengthDividesByTheHorizontalExtent) {
  const Walker w = walker();
  const std::vector<ModelSpec> specs{w.space->decode(w.gait)};
  const auto metres = measure_fitness(specs, {0.5, 1.0, false, {}}, {});
  const auto lengths = measure_fitness(specs, {0.5, 1.0, true, {}}, {});
  EXPECT_EQ(metres[0].distance, lengths[0].distance);
  EXPECT_DOUBLE_EQ(lengths[0].value, metres[0].value / 0.1);
}

TEST(Fitness, ADivergingGenomeIsInvalidAndLeavesTheOthersAlone) {
  Walker w = walker();
  // huge springs with a large step: far past the stability limit
  GenomeConfig wide = w.genome;
  wide.k = {1000.0, 1e9};
  PhysicsConfig coarse = notes_physics();
  coarse.sim.dt = 1e-3;
  GaitSpace space(walking_cube(), wide, coarse);
  GaitGenome planted = w.gait;
  std::fill(planted.k.begin(), planted.k.end(), 1e9);
  GaitGenome soft = w.gait;
  std::fill(soft.k.begin(), soft.k.end(), 2000.0);

  LocalEvaluator evaluator(space, {0.2, 1.0, false, {}}, {});
  const std::vector<Candidate> batch{{7, soft}, {8, planted}, {9, soft}};
  const auto results = evaluator.evaluate(batch);
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[1].id, 8u);
  EXPECT_FALSE(results[1].fitness.valid);
  EXPECT_TRUE(std::isinf(results[1].fitness.value) && results[1].fitness.value < 0);
  EXPECT_NE(results[1].fitness.cause.find("diverged"), std::string::npos) << results[1].fitness.cause;
  std::cout << "[ measured ] planted genome: " << results[1].fitness.cause << "\n";
  ASSERT_TRUE(results[0].fitness.valid);
  const std::vector<Candidate> alone{{7, soft}};
  EXPECT_EQ(evaluator.evaluate(alone)[0].fitness.value, results[0].fitness.value);
  EXPECT_EQ(results[2].fitness.value, results[0].fitness.value);
}

TEST(Fitness, BitIdenticalOnOneAndTwoThreads) {
  const Walker w = walker();
  std::vector<Candidate> batch;
  for (std::uint32_t i = 0; i < 6; ++i) {
    Rng rng({31, 0, 0, i, Stream::initial});
    batch.push_back({i, w.space->random(rng)});
  }
  const FitnessConfig fitness{0.2, 0.5, false, {}};
  LocalEvaluator one(*w.space, fitness, {.threads = 1});
  LocalEvaluator two(*w.space, fitness, {.threads = 2});
  const auto a = one.evaluate(batch), b = two.evaluate(batch);
  for (std::size_t i = 0; i < batch.size(); ++i) {
    EXPECT_EQ(a[i].fitness.valid, b[i].fitness.valid);
    EXPECT_EQ(test::hex(a[i].fitness.value), test::hex(b[i].fitness.value));
  }
  // every model spread over two threads (the path of large models); short, as
  // threads synchronise every step
  const FitnessConfig brief{0.05, 0.05, false, {}};
  const std::span<const Candidate> two_candidates(batch.data(), 2);
  const auto serial = LocalEvaluator(*w.space, brief, {.threads = 1}).evaluate(two_candidates);
  const auto spread = LocalEvaluator(*w.space, brief, {.threads = 2, .parallel_min_springs = 1}).evaluate(two_candidates);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(test::hex(serial[i].fitness.value), test::hex(spread[i].fitness.value));
}

}  // namespace
}  // namespace springbok

namespace springbok {
namespace {

TEST(RobustFitness, IsTheLeastOfTheRobotsDistancesAsGivenAndPerturbed) {
  const Walker w = walker();
  const ModelSpec robot = w.space->decode(w.gait);
  const FitnessConfig plain{0.5, 3.0, false, {}};
  FitnessConfig robust = plain;
  robust.robust = {Perturbation::friction_normal, Perturbation::spring_noise, Perturbation::half_dt};
  const std::vector<ModelSpec> alone{robot, perturbed(robot, Perturbation::friction_normal),
                                     perturbed(robot, Perturbation::spring_noise),
                                     perturbed(robot, Perturbation::half_dt)};
  const auto each = measure_fitness(alone, plain, {});
  std::vector<EvaluationCost> costs;
  const std::vector<ModelSpec> specs{robot};
  const auto f = measure_fitness(specs, robust, {}, &costs);
  double least = each[0].value;
  for (const Fitness& e : each) {
    ASSERT_TRUE(e.valid);
    least = std::min(least, e.value);
  }
  ASSERT_TRUE(f[0].valid);
  EXPECT_EQ(f[0].value, least);
  // the perturbations change the walk, so the rule has something to choose
  EXPECT_NE(each[1].value, each[0].value);
  EXPECT_NE(each[2].value, each[0].value);
  std::cout << "[ measured ] walking cube: " << each[0].distance << " m as given, " << each[1].distance
            << " with the other friction normal, " << each[2].distance << " with 1% spring noise, "
            << each[3].distance << " at dt/2\n";
  // one evaluation and three more, dt/2 twice the steps of the others
  std::vector<EvaluationCost> one;
  measure_fitness(specs, plain, {}, &one);
  EXPECT_EQ(costs[0].steps, 5 * one[0].steps);
}

TEST(RobustFitness, AtAQuarterOfTheStepIsTheAuditsFinerStepAtFourTimesTheCost) {
  const Walker w = walker();
  const ModelSpec robot = w.space->decode(w.gait);
  const FitnessConfig plain{0.5, 3.0, false, {}};
  const FitnessConfig robust{0.5, 3.0, false, {Perturbation::quarter_dt}};
  const std::vector<ModelSpec> alone{robot, at_time_step(robot, robot.sim.dt / 4.0)};
  const auto each = measure_fitness(alone, plain, {});
  const std::vector<ModelSpec> specs{robot};
  std::vector<EvaluationCost> costs, one;
  const auto f = measure_fitness(specs, robust, {}, &costs);
  ASSERT_TRUE(f[0].valid);
  EXPECT_EQ(f[0].value, std::min(each[0].value, each[1].value));
  EXPECT_NE(each[1].value, each[0].value);
  measure_fitness(specs, plain, {}, &one);
  EXPECT_EQ(costs[0].steps, 5 * one[0].steps);
}

TEST(RobustFitness, TheSymmetricRuleCountsAGainAsALoss) {
  const Walker w = walker();
  const ModelSpec robot = w.space->decode(w.gait);
  const FitnessConfig plain{0.5, 3.0, true, {}};
  // for this walker dt / 2 gains more than Verlet loses, so the two rules differ
  const std::vector<Perturbation> perturbations{Perturbation::integrator, Perturbation::half_dt};
  std::vector<ModelSpec> alone{robot};
  for (const Perturbation p : perturbations) alone.push_back(perturbed(robot, p));
  const auto each = measure_fitness(alone, plain, {});
  double largest_change = 0.0, least = each[0].distance;
  for (const Fitness& e : each) {
    ASSERT_TRUE(e.valid);
    largest_change = std::max(largest_change, std::abs(e.distance - each[0].distance));
    least = std::min(least, e.distance);
  }
  ASSERT_GT(largest_change, each[0].distance - least) << "no perturbation gains more than another loses";
  const std::vector<ModelSpec> specs{robot};
  const Fitness symmetric =
      measure_fitness(specs, {0.5, 3.0, true, perturbations, 1, RobustRule::symmetric}, {})[0];
  ASSERT_TRUE(symmetric.valid);
  EXPECT_EQ(symmetric.distance, each[0].distance - largest_change);
  EXPECT_EQ(symmetric.value, symmetric.distance / each[0].body_length);
  const Fitness lowest = measure_fitness(specs, {0.5, 3.0, true, perturbations, 1, RobustRule::least}, {})[0];
  EXPECT_EQ(lowest.distance, least);
  EXPECT_LT(symmetric.distance, lowest.distance);   // the gain costs what a loss as large would
}

TEST(RobustFitness, EachNoiseDrawIsARobotOfItsOwn) {
  const Walker w = walker();
  const ModelSpec robot = w.space->decode(w.gait);
  FitnessConfig robust{0.5, 3.0, false, {Perturbation::spring_noise}};
  robust.noise_draws = 3;
  const std::vector<ModelSpec> draws{robot, perturbed(robot, Perturbation::spring_noise, 0),
                                     perturbed(robot, Perturbation::spring_noise, 1),
                                     perturbed(robot, Perturbation::spring_noise, 2)};
  EXPECT_NE(draws[2].springs[0].k, draws[1].springs[0].k);
  const auto each = measure_fitness(draws, {0.5, 3.0, false, {}}, {});
  double least = each[0].value;
  for (const Fitness& e : each) least = std::min(least, e.value);
  const std::vector<ModelSpec> specs{robot};
  std::vector<EvaluationCost> costs, one;
  EXPECT_EQ(measure_fitness(specs, robust, {}, &costs)[0].value, least);
  measure_fitness(specs, {0.5, 3.0, false, {}}, {}, &one);
  EXPECT_EQ(costs[0].steps, 4 * one[0].steps);
}

TEST(RobustFitness, PerturbationsAreWhatTheySayAndPure) {
  const Walker w = walker();
  const ModelSpec robot = w.space->decode(w.gait);
  const ModelSpec half = perturbed(robot, Perturbation::half_dt);
  EXPECT_EQ(half.sim.dt, robot.sim.dt / 2);
  EXPECT_DOUBLE_EQ(std::pow(half.sim.damping, 2.0), robot.sim.damping);   // the damping per second held
  const ModelSpec quarter = perturbed(robot, Perturbation::quarter_dt);
  EXPECT_EQ(quarter.sim.dt, robot.sim.dt / 4);
  EXPECT_DOUBLE_EQ(std::pow(quarter.sim.damping, 4.0), robot.sim.damping);
  EXPECT_NE(perturbed(robot, Perturbation::integrator).sim.integrator, robot.sim.integrator);
  EXPECT_NE(perturbed(robot, Perturbation::friction_normal).ground.normal, robot.ground.normal);
  const ModelSpec noisy = perturbed(robot, Perturbation::spring_noise), again = perturbed(robot, Perturbation::spring_noise);
  ASSERT_EQ(noisy.springs.size(), robot.springs.size());
  for (std::size_t s = 0; s < robot.springs.size(); ++s) {
    EXPECT_EQ(noisy.springs[s].k, again.springs[s].k);
    EXPECT_NE(noisy.springs[s].k, robot.springs[s].k);
    EXPECT_NEAR(noisy.springs[s].k / robot.springs[s].k, 1.0, 5 * kSpringNoise);
  }
  // another robot, another draw
  ModelSpec other = robot;
  other.springs[0].k += 1.0;
  EXPECT_NE(perturbed(other, Perturbation::spring_noise).springs[1].k, noisy.springs[1].k);
  for (const auto& [name, p] : kPerturbationNames) EXPECT_EQ(name_of(p), name);
}

}  // namespace
}  // namespace springbok
