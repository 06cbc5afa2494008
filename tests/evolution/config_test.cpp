// Run configs: the examples parse; every problem names its key and line;
// keys that do not apply to the genome kind are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "evolution/config_file.hpp"

namespace springbok {
namespace {

namespace fs = std::filesystem;

fs::path configs() { return fs::path(SPRINGBOK_SOURCE_DIR) / "launch" / "configs"; }

EvolutionConfig parse(const std::string& text) { return parse_config(text, "run.toml", configs()); }

// the message of the ConfigError text raises, or "" when it parses
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigFile, ExampleConfigsParse) {
  for (const auto* name : {"gait.toml", "materials.toml", "morphology.toml", "morphology_small.toml",
                            "morphology_small_elitism4.toml", "morphology_small_fast.toml", "default.toml", "large.toml"}) {
    SCOPED_TRACE(name);
    EvolutionConfig c;
    ASSERT_NO_THROW(c = load_config(configs() / name));
    EXPECT_FALSE(validate(c).has_value());
  }
  const EvolutionConfig gait = load_config(configs() / "gait.toml");
  EXPECT_EQ(gait.genome.kind, GenomeKind::gait);
  EXPECT_EQ(gait.body.scene_body.masses.size(), 8u);
  EXPECT_EQ(gait.body.scene_body.springs.size(), 28u);
  EXPECT_TRUE(gait.genome.omega.fixed());
  const EvolutionConfig def = load_config(configs() / "default.toml");
  EXPECT_EQ(def.genome.kind, GenomeKind::morphology);
  EXPECT_EQ(def.genome.encoding, MorphologyEncoding::spheres);
  EXPECT_EQ(def.algorithm.survival, Survival::afpo);
}

TEST(ConfigFile, DampingPerSecondHoldsThePhysicsAtAnyDt) {
  const std::string head = "[genome]\nkind = \"gait\"\n[simulation]\n";
  const EvolutionConfig fine = parse(head + "dt = 1e-4\ndamping_per_second = 0.25\n");
  const EvolutionConfig coarse = parse(head + "dt = 4e-4\ndamping_per_second = 0.25\n");
  EXPECT_NEAR(std::pow(fine.physics.sim.damping, 1e4), 0.25, 1e-12);
  EXPECT_NEAR(std::pow(coarse.physics.sim.damping, 2.5e3), 0.25, 1e-12);
  EXPECT_NE(error_of(head + "damping = 0.999\ndamping_per_second = 0.5\n").find("not both"), std::string::npos);
  EXPECT_NE(error_of(head + "damping_per_second = 1.5\n").find("damping_per_second: must be in (0, 1]"),
            std::string::npos);
}

TEST(ConfigFile, MinimalConfigKeepsTheDefaults) {
  const EvolutionConfig c = parse("[genome]\nkind = \"morphology\"\n");
  const EvolutionConfig d = default_config();
  EXPECT_EQ(c.run.population, d.run.population);
  EXPECT_EQ(c.physics.sim.damping, 0.999);
  EXPECT_TRUE(c.physics.ground.enabled);
  EXPECT_EQ(c.genome.grid, (std::array<int, 3>{6, 6, 6}));
}

TEST(ConfigFile, UnknownKeysAndTablesNameKeyAndLine) {
  EXPECT_EQ(error_of("[genome]\nkind = \"gait\"\n[run]\nseed = 3\npopulaton = 4\n"),
            "run.toml:5:1: run.populaton: unknown key (valid keys: seed, generations, max_evaluations, islands, "
            "population, threads)");
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[islands]\n").find("run.toml:3:2: islands: unknown table"),
            std::string::npos);
}

TEST(ConfigFile, WrongTypesAndValues) {
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[run]\nislands = 2.0\n").find("run.toml:4:11: run.islands: expected an integer"),
            std::string::npos)
      << error_of("[genome]\nkind = \"gait\"\n[run]\nislands = 2.0\n");
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\nk = [1, 2, 3]\n").find("run.toml:3:5: genome.k: expected an array of 2 numbers"),
            std::string::npos);
  EXPECT_NE(error_of("[genome]\nkind = \"walker\"\n").find("genome.kind: unknown value \"walker\""), std::string::npos);
  EXPECT_NE(error_of("[run]\nseed = 1\n").find("genome: missing required table"), std::string::npos);
  EXPECT_NE(error_of("[genome]\nk = [1.0, 2.0]\n").find("genome.kind: missing required key"), std::string::npos);
}

TEST(ConfigFile, ValidationPointsAtTheBadField) {
  // elitism must leave room for offspring: the message points at line 5
  EXPECT_EQ(error_of("[genome]\nkind = \"gait\"\n[run]\npopulation = 4\n[algorithm]\nelitism = 4\n"),
            "run.toml:6:11: algorithm.elitism: must be in [0, 3], got 4");
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\nb = [0.0, 1.5]\n").find("run.toml:3:5: genome.b: hi must be in"),
            std::string::npos);
  EXPECT_NE(error_of("[genome]\nkind = \"morphology\"\ngrid = [11, 2, 2]\n").find("genome.grid: must be in [1, 10], got 11"),
            std::string::npos);
  EXPECT_NE(error_of("[genome]\nkind = \"morphology\"\nencoding = \"spheres\"\nradius = [0.5, 2.0]\n").find("genome.radius"),
            std::string::npos);
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[simulation]\ndt = 0\n").find("run.toml:4:6: simulation.dt"),
            std::string::npos);
  // an evaluation of more than 10^11 steps would never end
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[simulation]\ndt = 1e-12\n")
                .find("run.toml:4:6: simulation.dt: fitness.settle + fitness.duration = "),
            std::string::npos)
      << error_of("[genome]\nkind = \"gait\"\n[simulation]\ndt = 1e-12\n");
  // a budget below generation 0 would be overrun by it
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[run]\nislands = 2\npopulation = 16\nmax_evaluations = 10\n")
                .find("run.max_evaluations: must be 0 (no cap) or at least generation 0's 32 evaluations (islands x "
                      "population), got 10"),
            std::string::npos);
}

// The material table's damping ratio: read for the kinds with a table,
// refused for gait (which has none) and below 0.
TEST(ConfigFile, DampingRatioIsAMaterialTableProperty) {
  EXPECT_EQ(parse("[genome]\nkind = \"morphology\"\ndamping_ratio = 0.05\n").genome.damping_ratio, 0.05);
  EXPECT_EQ(parse("[genome]\nkind = \"morphology\"\n").genome.damping_ratio, 0.0);
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\ndamping_ratio = 0.05\n").find("genome.damping_ratio"),
            std::string::npos);
  EXPECT_NE(error_of("[genome]\nkind = \"materials\"\ndamping_ratio = -0.1\n")
                .find("run.toml:3:17: genome.damping_ratio: must be >= 0"),
            std::string::npos)
      << error_of("[genome]\nkind = \"materials\"\ndamping_ratio = -0.1\n");
}

TEST(ConfigFile, WorkersTableSetsTheHangRule) {
  const EvolutionConfig c = parse("[genome]\nkind = \"gait\"\n[workers]\nhang_after = 5\nhang_floor = 2.5\n");
  EXPECT_EQ(c.workers.hang_after, 5.0);
  EXPECT_EQ(c.workers.hang_floor, 2.5);
  EXPECT_EQ(error_of("[genome]\nkind = \"gait\"\n[workers]\nhang_after = 0.5\n"),
            "run.toml:4:14: workers.hang_after: must be in [1, 1e+06], got 0.5");
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[workers]\nhang_floor = 0\n").find("workers.hang_floor: must be in (0"),
            std::string::npos);
  EXPECT_EQ(error_of("[genome]\nkind = \"gait\"\n[workers]\nhang = 3\n"),
            "run.toml:4:1: workers.hang: unknown key (valid keys: hang_after, hang_floor)");
}

TEST(ConfigFile, CppnEncodingReadsItsKeys) {
  const EvolutionConfig c = parse("[genome]\nkind = \"morphology\"\nencoding = \"cppn\"\ngrid = [10, 10, 10]\n"
                                  "weight = [-2.0, 2.5]\nhidden_nodes = 8\n");
  EXPECT_EQ(c.genome.encoding, MorphologyEncoding::cppn);
  EXPECT_EQ(c.genome.grid, (std::array<int, 3>{10, 10, 10}));
  EXPECT_EQ(c.genome.weight.lo, -2.0);
  EXPECT_EQ(c.genome.weight.hi, 2.5);
  EXPECT_EQ(c.genome.hidden_nodes, 8);
}

TEST(ConfigFile, RobustFitnessNamesItsPerturbations) {
  const EvolutionConfig c = parse("[genome]\nkind = \"gait\"\n[fitness]\nrobust = [\"friction_normal\", \"dt/2\"]\n");
  EXPECT_EQ(c.fitness.robust, (std::vector<Perturbation>{Perturbation::friction_normal, Perturbation::half_dt}));
  EXPECT_TRUE(parse("[genome]\nkind = \"gait\"\n").fitness.robust.empty());
  EXPECT_EQ(parse("[genome]\nkind = \"gait\"\n[fitness]\nrobust = [\"spring_noise\"]\nnoise_draws = 3\n")
                .fitness.noise_draws,
            3);
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[fitness]\nrobust = [\"spring_noise\"]\nnoise_draws = 0\n")
                .find("fitness.noise_draws: must be in [1, 16], got 0"),
            std::string::npos);
  // draws of a perturbation not listed would be ignored without a word
  EXPECT_EQ(parse("[genome]\nkind = \"gait\"\n[fitness]\nrobust = [\"dt/4\"]\nrobust_rule = \"symmetric\"\n")
                .fitness.robust_rule,
            RobustRule::symmetric);
  EXPECT_EQ(parse("[genome]\nkind = \"gait\"\n[fitness]\nrobust = [\"dt/4\"]\n").fitness.robust_rule, RobustRule::least);
  EXPECT_EQ(error_of("[genome]\nkind = \"gait\"\n[fitness]\nrobust = [\"dt/4\"]\nrobust_rule = \"median\"\n"),
            "run.toml:5:15: fitness.robust_rule: unknown value \"median\" (valid: least, symmetric)");
  EXPECT_EQ(error_of("[genome]\nkind = \"gait\"\n[fitness]\nrobust_rule = \"symmetric\"\n"),
            "run.toml:4:15: fitness.robust_rule: used when fitness.robust lists perturbations only");
  EXPECT_EQ(error_of("[genome]\nkind = \"gait\"\n[fitness]\nnoise_draws = 3\n"),
            "run.toml:4:15: fitness.noise_draws: used when fitness.robust lists \"spring_noise\" only");
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[fitness]\nrobust = [\"dt/2\"]\nnoise_draws = 3\n")
                .find("fitness.noise_draws: used when fitness.robust lists"),
            std::string::npos);
  EXPECT_EQ(error_of("[genome]\nkind = \"gait\"\n[fitness]\nrobust = [\"dt/3\"]\n"),
            "run.toml:4:11: fitness.robust[0]: expected one of dt/2, dt/4, integrator, spring_noise, friction_normal, got \"dt/3\"");
  EXPECT_EQ(error_of("[genome]\nkind = \"gait\"\n[fitness]\nrobust = [\"dt/2\", \"dt/2\"]\n"),
            "run.toml:4:19: fitness.robust[1]: \"dt/2\" is listed twice");
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[fitness]\nrobust = \"dt/2\"\n").find("fitness.robust: expected an array"),
            std::string::npos);
}

TEST(ConfigFile, KeysMustApplyToTheKind) {
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\ngrid = [2, 2, 2]\n").find("run.toml:3:8: genome.grid: used by kind \"morphology\" only"),
            std::string::npos);
  EXPECT_NE(error_of("[genome]\nkind = \"morphology\"\nspheres = [1, 3]\n").find("genome.spheres: used by encoding \"spheres\" only"),
            std::string::npos);
  EXPECT_EQ(error_of("[genome]\nkind = \"morphology\"\nencoding = \"cppn\"\nfill = 0.5\n"),
            "run.toml:4:8: genome.fill: used by encoding \"direct\" only");
  EXPECT_EQ(error_of("[genome]\nkind = \"morphology\"\nweight = [-1.0, 1.0]\n"),
            "run.toml:3:10: genome.weight: used by encoding \"cppn\" only");
  EXPECT_EQ(error_of("[genome]\nkind = \"morphology\"\nencoding = \"spheres\"\nhidden_nodes = 4\n"),
            "run.toml:4:16: genome.hidden_nodes: used by encoding \"cppn\" only");
  EXPECT_NE(error_of("[genome]\nkind = \"morphology\"\nencoding = \"cppn\"\nhidden_nodes = 65\n")
                .find("genome.hidden_nodes: must be in [0, 64], got 65"),
            std::string::npos);
  EXPECT_NE(error_of("[genome]\nkind = \"materials\"\n").find("body.cells: missing required key"), std::string::npos);
  EXPECT_NE(error_of("[genome]\nkind = \"morphology\"\n[body]\ncells = [2, 2, 2]\n").find("body.cells"), std::string::npos);
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[simulation]\nomega = 3.0\n").find("simulation.omega: a gene"),
            std::string::npos);
  EXPECT_NE(error_of("[genome]\nkind = \"gait\"\n[body]\nscene = \"../../scenes/walking_cube.toml\"\ncells = [1, 1, 1]\n")
                .find("body.cells: not used with body.scene"),
            std::string::npos);
}

TEST(ConfigFile, OmegaIsFixedOrEvolved) {
  EXPECT_TRUE(parse("[genome]\nkind = \"gait\"\nomega = 3.0\n").genome.omega.fixed());
  const Range evolved = parse("[genome]\nkind = \"gait\"\nomega = [2.0, 8.0]\n").genome.omega;
  EXPECT_EQ(evolved.lo, 2.0);
  EXPECT_EQ(evolved.hi, 8.0);
}

TEST(ConfigFile, SceneProblemsAreReportedAtTheSceneKey) {
  const std::string missing = error_of("[genome]\nkind = \"gait\"\n[body]\nscene = \"no_such_scene.toml\"\n");
  EXPECT_NE(missing.find("run.toml:4:9: body.scene: cannot open"), std::string::npos) << missing;
}

}  // namespace
}  // namespace springbok
