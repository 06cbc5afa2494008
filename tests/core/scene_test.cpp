#include "core/scene.hpp"
#include "core/primitives.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace springbok {
namespace {

// ---------------------------------------------------------------- helpers

constexpr std::string_view kSource = "test.toml";

// The message of the SceneError that parsing `text` throws; empty when it parses.
std::string error_of(std::string_view text) {
  try {
    parse_scene(text, kSource);
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

// The error names `key`, points at `line` and, when given, mentions `detail`.
::testing::AssertionResult reports(std::string_view text, std::string_view key, int line,
                                   std::string_view detail = {}) {
  const std::string message = error_of(text);
  if (message.empty()) return ::testing::AssertionFailure() << "the scene parsed";
  const std::string where = std::string(kSource) + ":" + std::to_string(line) + ":";
  if (message.rfind(where, 0) != 0)
    return ::testing::AssertionFailure() << "expected line " << line << " in: " << message;
  if (message.find(key) == std::string::npos)
    return ::testing::AssertionFailure() << "expected key " << key << " in: " << message;
  if (message.find(detail) == std::string::npos)
    return ::testing::AssertionFailure() << "expected \"" << detail << "\" in: " << message;
  return ::testing::AssertionSuccess() << message;
}

// ---------------------------------------------------------------- syntax and structure

TEST(SceneErrors, TomlSyntaxError) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = = 1
)", "syntax error", 3));
}

TEST(SceneErrors, UnknownTopLevelTable) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[physics]
g = 9.81
)", "physics", 5, "unknown table"));
}

TEST(SceneErrors, UnknownTopLevelKey) {
  EXPECT_TRUE(reports(R"(title = "x"
[simulation]
dt = 1e-4
duration = 1
)", "title", 1, "unknown top-level key"));
}

TEST(SceneErrors, UnknownKeyInSimulation) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1
timestep = 1e-3
)", "simulation.timestep", 4, "unknown key"));
}

TEST(SceneErrors, UnknownKeyInMass) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[mass]]
position = [0, 0, 1]
mass = 1
colour = "red"
)", "mass[1].colour", 12, "unknown key"));
}

TEST(SceneErrors, UnknownKeyInCube) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[cube]]
center = [0, 0, 0]
edge = 0.1
)", "cube[0].edge", 7, "unknown key"));
}

TEST(SceneErrors, SimulationTableMissing) {
  EXPECT_TRUE(reports(R"([[cube]]
center = [0, 0, 0]
)", "simulation", 1, "missing"));
}

TEST(SceneErrors, MassMustBeAnArrayOfTables) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[mass]
position = [0, 0, 0]
mass = 1
)", "mass", 5, "[[mass]]"));
}

// ---------------------------------------------------------------- types and shapes

TEST(SceneErrors, StringWhereNumberExpected) {
  EXPECT_TRUE(reports(R"([simulation]
dt = "0.001"
duration = 1
)", "simulation.dt", 2, "expected a number"));
}

TEST(SceneErrors, FloatRejectedForEnds) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[mass]]
position = [0, 0, 1]
mass = 1

[[spring]]
ends = [0, 1.0]
k = 100
)", "spring[0].ends", 14, "expected an integer"));
}

TEST(SceneErrors, FloatRejectedForCells) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[lattice]]
center = [0, 0, 0]
cells = [2, 2.0, 2]
)", "lattice[0].cells", 7, "expected an integer"));
}

TEST(SceneErrors, VectorOfWrongLength) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1
gravity = [0, -9.81]
)", "simulation.gravity", 4, "3 numbers"));
}

TEST(SceneErrors, CubeCenterOfWrongLength) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[cube]]
center = [0, 0, 0, 0]
)", "cube[0].center", 6, "got 4"));
}

TEST(SceneErrors, EndsOfWrongLength) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[mass]]
position = [0, 0, 1]
mass = 1

[[spring]]
ends = [0, 1, 0]
k = 100
)", "spring[0].ends", 14, "2 integer mass indices"));
}

TEST(SceneErrors, BooleanWithWrongType) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1
fixed = 1
)", "mass[0].fixed", 8, "expected a boolean"));
}

TEST(SceneErrors, MetaNameMustBeAString) {
  EXPECT_TRUE(reports(R"([meta]
name = 3

[simulation]
dt = 1e-4
duration = 1
)", "meta.name", 2, "expected a string"));
}

TEST(SceneErrors, NonFiniteNumber) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1
omega = inf
)", "simulation.omega", 4, "finite"));
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, nan, 0]
mass = 1
)", "mass[0].position[1]", 6, "finite"));
}

// ---------------------------------------------------------------- missing keys

TEST(SceneErrors, MissingDtPointsAtTheTable) {
  EXPECT_TRUE(reports(R"(
[simulation]
duration = 1
)", "simulation.dt", 2, "missing required key"));
}

TEST(SceneErrors, MissingMassPosition) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[mass]]
mass = 1
)", "mass[1].position", 9, "missing required key"));
}

TEST(SceneErrors, MissingSpringStiffness) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[mass]]
position = [0, 0, 1]
mass = 1

[[spring]]
ends = [0, 1]
)", "spring[0].k", 13, "missing required key"));
}

TEST(SceneErrors, MissingLatticeCells) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[lattice]]
center = [0, 0, 0]
)", "lattice[0].cells", 5, "missing required key"));
}

// ---------------------------------------------------------------- springs

TEST(SceneErrors, SpringNamesMissingMass) {
  const char* scene = R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[mass]]
position = [0, 0, 1]
mass = 1

[[spring]]
ends = [0, 1]
k = 100

[[spring]]
ends = [1, 5]
k = 100
)";
  EXPECT_TRUE(reports(scene, "spring[1].ends", 18, "mass 5 does not exist"));
  EXPECT_TRUE(reports(scene, "spring[1].ends", 18, "2 explicit [[mass]] entries"));
}

TEST(SceneErrors, SpringNamesNegativeMass) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[spring]]
ends = [-1, 0]
k = 100
)", "spring[0].ends", 10, "does not exist"));
}

TEST(SceneErrors, SpringNamesPrimitiveNode) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[cube]]
center = [0, 0, 1]

[[spring]]
ends = [0, 3]
k = 100
)", "spring[0].ends", 13, "not stable"));
}

TEST(SceneErrors, SpringWithBothEndsOnOneMass) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[spring]]
ends = [0, 0]
k = 100
)", "spring[0].ends", 10, "both ends are mass 0"));
}

TEST(SceneErrors, ZeroLengthSpring) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 1]
mass = 1

[[mass]]
position = [0, 0, 1]
mass = 1

[[spring]]
ends = [0, 1]
k = 100
rest = 0.1
)", "spring[0].ends", 14, "zero-length"));
}

TEST(SceneErrors, NonPositiveRest) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[mass]]
position = [0, 0, 1]
mass = 1

[[spring]]
ends = [0, 1]
k = 100
rest = 0
)", "spring[0].rest", 16, "> 0"));
}

TEST(SceneErrors, NonPositiveSpringStiffness) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[mass]]
position = [0, 0, 1]
mass = 1

[[spring]]
ends = [0, 1]
k = -5
)", "spring[0].k", 15, "> 0"));
}

// ---------------------------------------------------------------- value ranges

TEST(SceneErrors, NonPositiveMass) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 0
)", "mass[0].mass", 7, "> 0"));
}

TEST(SceneErrors, NonPositiveMassPerNode) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[lattice]]
center = [0, 0, 0]
cells = [1, 1, 1]
mass_per_node = -0.1
)", "lattice[0].mass_per_node", 8, "> 0"));
}

TEST(SceneErrors, NonPositiveDt) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 0
duration = 1
)", "simulation.dt", 2, "> 0"));
}

TEST(SceneErrors, NegativeDuration) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = -1
)", "simulation.duration", 3, ">= 0"));
}

TEST(SceneErrors, DampingOutsideUnitInterval) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1
damping = 0
)", "simulation.damping", 4, "(0, 1]"));
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1
damping = 1.01
)", "simulation.damping", 4, "(0, 1]"));
}

TEST(SceneErrors, NegativeDrag) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1
drag = -0.1
)", "simulation.drag", 4, ">= 0"));
}

TEST(SceneErrors, NonPositiveGroundStiffness) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[ground]
stiffness = 0
)", "ground.stiffness", 6, "> 0"));
}

TEST(SceneErrors, NegativeFrictionCoefficients) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[ground]
mu_s = -1
)", "ground.mu_s", 6, ">= 0"));
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[ground]
mu_s = 1
mu_k = -0.5
)", "ground.mu_k", 7, ">= 0"));
}

TEST(SceneErrors, UnknownFrictionNormal) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[ground]
normal = "gravity"
)", "ground.normal", 6, "applied, reaction"));
}

TEST(SceneErrors, NonPositiveSizes) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[cube]]
center = [0, 0, 0]
size = 0
)", "cube[0].size", 7, "> 0"));
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[tetrahedron]]
center = [0, 0, 0]
size = -0.1
)", "tetrahedron[0].size", 7, "> 0"));
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[lattice]]
center = [0, 0, 0]
cells = [1, 1, 1]
cell_size = 0.0
)", "lattice[0].cell_size", 8, "> 0"));
}

TEST(SceneErrors, CellsBelowOne) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[lattice]]
center = [0, 0, 0]
cells = [2, 2, 0]
)", "lattice[0].cells[2]", 7, ">= 1"));
}

TEST(SceneErrors, BreathingAmplitudeAtLeastOne) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[cube]]
center = [0, 0, 0]
b = 1.0
)", "cube[0].b", 7, "< 1"));
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1

[[mass]]
position = [0, 0, 1]
mass = 1

[[spring]]
ends = [0, 1]
k = 100
b = -1.5
)", "spring[0].b", 16, "< 1"));
}

TEST(SceneErrors, UnknownIntegratorListsValidOnes) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1
integrator = "leapfrog"
)", "simulation.integrator", 4, "explicit_euler, symplectic_euler, verlet, rk4"));
}

TEST(SceneErrors, UnknownLockedAxis) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1
locked = ["x", "w"]
)", "mass[0].locked[1]", 8, "unknown axis \"w\""));
}

TEST(SceneErrors, NoMasses) {
  EXPECT_TRUE(reports(R"([simulation]
dt = 1e-4
duration = 1
)", "mass", 1, "no masses"));
}

// ---------------------------------------------------------------- good scenes

constexpr std::string_view kSimulation = R"([simulation]
dt = 1e-4
duration = 1
)";

Scene parse_with_simulation(std::string_view body) {
  return parse_scene(std::string(kSimulation) + std::string(body), kSource);
}

TEST(SceneParse, KeepsTextAndSource) {
  const std::string text = std::string(kSimulation) + "[[cube]]\ncenter = [0, 0, 0.05]\n";
  const Scene scene = parse_scene(text, "cube.toml");
  EXPECT_EQ(scene.text, text);
  EXPECT_EQ(scene.source, "cube.toml");
}

TEST(SceneParse, CubeGivesEightMassesAndTwentyEightSprings) {
  const Scene scene = parse_with_simulation("[[cube]]\ncenter = [0, 0, 0.05]\n");
  EXPECT_EQ(scene.spec.masses.size(), 8u);
  EXPECT_EQ(scene.spec.springs.size(), 28u);
  for (const auto& m : scene.spec.masses) EXPECT_DOUBLE_EQ(m.mass, 0.1);
}

TEST(SceneParse, Lattice3x3x3) {
  const Scene scene = parse_with_simulation("[[lattice]]\ncenter = [0, 0, 0.5]\ncells = [3, 3, 3]\n");
  EXPECT_EQ(scene.spec.masses.size(), 64u);
  EXPECT_EQ(scene.spec.springs.size(), 468u);
}

TEST(SceneParse, Lattice10x10x10) {
  const Scene scene = parse_with_simulation("[[lattice]]\ncenter = [0, 0, 1]\ncells = [10, 10, 10]\n");
  EXPECT_EQ(scene.spec.masses.size(), 1331u);
  EXPECT_EQ(scene.spec.springs.size(), 14230u);
}

TEST(SceneParse, TetrahedronSpringsRestAtEdgeLength) {
  const Scene scene = parse_with_simulation("[[tetrahedron]]\ncenter = [0, 0, 0.1]\nsize = 0.2\n");
  ASSERT_EQ(scene.spec.masses.size(), 4u);
  ASSERT_EQ(scene.spec.springs.size(), 6u);
  for (const auto& s : scene.spec.springs) EXPECT_NEAR(s.rest, 0.2, 1e-12);
}

TEST(SceneParse, ExplicitMassesFirstAndDefaultRestIsInitialDistance) {
  const Scene scene = parse_with_simulation(R"(
[[cube]]
center = [0, 0, 1]

[[mass]]
position = [0, 0, 0]
mass = 2

[[mass]]
position = [0.3, 0.4, 0]
mass = 3
velocity = [1, 0, 0]

[[spring]]
ends = [1, 0]
k = 500
)");
  const auto& spec = scene.spec;
  ASSERT_EQ(spec.masses.size(), 10u);
  EXPECT_DOUBLE_EQ(spec.masses[0].mass, 2.0);
  EXPECT_DOUBLE_EQ(spec.masses[1].mass, 3.0);
  EXPECT_EQ(spec.masses[1].velocity, (Vec3{1, 0, 0}));
  EXPECT_DOUBLE_EQ(spec.masses[2].mass, 0.1);  // the cube's first corner
  ASSERT_EQ(spec.springs.size(), 29u);
  EXPECT_EQ(spec.springs[0].a, 1);
  EXPECT_EQ(spec.springs[0].b, 0);
  EXPECT_DOUBLE_EQ(spec.springs[0].k, 500.0);
  EXPECT_NEAR(spec.springs[0].rest, 0.5, 1e-12);
  for (std::size_t s = 1; s < spec.springs.size(); ++s) EXPECT_GE(spec.springs[s].a, 2);
}

TEST(SceneParse, ExplicitSpringKeysAreRead) {
  const Scene scene = parse_with_simulation(R"(
[[mass]]
position = [0, 0, 0]
mass = 1

[[mass]]
position = [0, 0, 1]
mass = 1

[[spring]]
ends = [0, 1]
k = 100
rest = 0.8
b = 0.2
c = 1.5
cable = true
)");
  const SpringSpec& s = scene.spec.springs.at(0);
  EXPECT_DOUBLE_EQ(s.rest, 0.8);
  EXPECT_DOUBLE_EQ(s.amplitude, 0.2);
  EXPECT_DOUBLE_EQ(s.phase, 1.5);
  EXPECT_TRUE(s.cable);
}

TEST(SceneParse, DefaultsAreApplied) {
  const Scene scene = parse_with_simulation(R"(
[ground]

[[mass]]
position = [0, 0, 0]
mass = 1

[[cube]]
center = [0, 0, 1]
)");
  const auto& spec = scene.spec;
  EXPECT_EQ(spec.sim.integrator, Integrator::symplectic_euler);
  EXPECT_EQ(spec.sim.gravity, (Vec3{0, 0, -9.81}));
  EXPECT_DOUBLE_EQ(spec.sim.damping, 1.0);
  EXPECT_DOUBLE_EQ(spec.sim.drag, 0.0);
  EXPECT_DOUBLE_EQ(spec.sim.omega, 2.0 * std::numbers::pi);
  EXPECT_TRUE(spec.ground.enabled);
  EXPECT_DOUBLE_EQ(spec.ground.stiffness, 100000.0);
  EXPECT_DOUBLE_EQ(spec.ground.mu_s, 1.0);
  EXPECT_DOUBLE_EQ(spec.ground.mu_k, 0.8);
  EXPECT_EQ(spec.ground.normal, FrictionNormal::applied);
  const MassSpec& m = spec.masses[0];
  EXPECT_EQ(m.velocity, (Vec3{0, 0, 0}));
  EXPECT_FALSE(m.fixed);
  EXPECT_EQ(m.locked_axes, (std::array<bool, 3>{false, false, false}));
  // the cube: 0.1 m edge, 0.8 kg, k = 10000, no breathing
  EXPECT_DOUBLE_EQ(spec.masses[1].mass, 0.1);
  EXPECT_NEAR(spec.springs[0].rest, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(spec.springs[0].k, 10000.0);
  EXPECT_DOUBLE_EQ(spec.springs[0].amplitude, 0.0);
  EXPECT_DOUBLE_EQ(spec.springs[0].phase, 0.0);
  EXPECT_FALSE(spec.springs[0].cable);
}

TEST(SceneParse, SimulationAndGroundKeysAreRead) {
  const Scene scene = parse_scene(R"([simulation]
dt = 2e-4
duration = 3
integrator = "rk4"
gravity = [0, 0, -1.62]
damping = 0.99
drag = 0.5
omega = 3

[ground]
stiffness = 5e4
mu_s = 0.5
mu_k = 0.4
normal = "reaction"

[[mass]]
position = [0, 0, 0]
mass = 1
)", kSource);
  const auto& spec = scene.spec;
  EXPECT_DOUBLE_EQ(spec.sim.dt, 2e-4);
  EXPECT_DOUBLE_EQ(spec.sim.duration, 3.0);
  EXPECT_EQ(spec.sim.integrator, Integrator::rk4);
  EXPECT_EQ(spec.sim.gravity, (Vec3{0, 0, -1.62}));
  EXPECT_DOUBLE_EQ(spec.sim.damping, 0.99);
  EXPECT_DOUBLE_EQ(spec.sim.drag, 0.5);
  EXPECT_DOUBLE_EQ(spec.sim.omega, 3.0);
  EXPECT_DOUBLE_EQ(spec.ground.stiffness, 5e4);
  EXPECT_DOUBLE_EQ(spec.ground.mu_s, 0.5);
  EXPECT_DOUBLE_EQ(spec.ground.mu_k, 0.4);
  EXPECT_EQ(spec.ground.normal, FrictionNormal::reaction);
}

TEST(SceneParse, IntegerAcceptedForFloatKeys) {
  const Scene scene = parse_scene(R"([simulation]
dt = 1
duration = 2
damping = 1

[[mass]]
position = [1, 2, 3]
mass = 4
)", kSource);
  EXPECT_DOUBLE_EQ(scene.spec.sim.dt, 1.0);
  EXPECT_DOUBLE_EQ(scene.spec.sim.duration, 2.0);
  EXPECT_EQ(scene.spec.masses[0].position, (Vec3{1, 2, 3}));
  EXPECT_DOUBLE_EQ(scene.spec.masses[0].mass, 4.0);
}

TEST(SceneParse, PrimitivesFollowFileOrder) {
  const Scene scene = parse_with_simulation(R"(
[[tetrahedron]]
center = [0, 0, 1]
mass = 4

[[cube]]
center = [0, 0, 2]
mass = 8

[[tetrahedron]]
center = [0, 0, 3]
mass = 40
)");
  const auto& masses = scene.spec.masses;
  ASSERT_EQ(masses.size(), 16u);
  EXPECT_DOUBLE_EQ(masses[0].mass, 1.0);    // first tetrahedron
  EXPECT_DOUBLE_EQ(masses[4].mass, 1.0);    // the cube
  EXPECT_DOUBLE_EQ(masses[11].mass, 1.0);
  EXPECT_DOUBLE_EQ(masses[12].mass, 10.0);  // second tetrahedron
  EXPECT_LT(masses[3].position[2], 1.5);
  EXPECT_GT(masses[12].position[2], 2.5);
  // springs follow the same order: 6, then 28, then 6
  EXPECT_EQ(scene.spec.springs[6].a, 4);
  EXPECT_EQ(scene.spec.springs[34].a, 12);
}

TEST(SceneParse, GroundAbsentMeansDisabled) {
  const Scene scene = parse_with_simulation("[[cube]]\ncenter = [0, 0, 0.05]\n");
  EXPECT_FALSE(scene.spec.ground.enabled);
}

TEST(SceneParse, LockedSetsLockedAxes) {
  const Scene scene = parse_with_simulation(R"(
[[mass]]
position = [0, 0, 0]
mass = 1
locked = ["x"]

[[mass]]
position = [0, 0, 1]
mass = 1
fixed = true
locked = ["z", "y"]
)");
  EXPECT_EQ(scene.spec.masses[0].locked_axes, (std::array<bool, 3>{true, false, false}));
  EXPECT_EQ(scene.spec.masses[1].locked_axes, (std::array<bool, 3>{false, true, true}));
  EXPECT_TRUE(scene.spec.masses[1].fixed);
}

TEST(SceneParse, MetaIsInformationalOnly) {
  const Scene scene = parse_scene(R"([meta]
name = "one"
description = "a single mass"

[simulation]
dt = 1e-4
duration = 1

[[mass]]
position = [0, 0, 0]
mass = 1
)", kSource);
  EXPECT_EQ(scene.spec.masses.size(), 1u);
}

TEST(SceneParse, EveryExampleSceneParses) {
  const std::filesystem::path dir = std::filesystem::path(SPRINGBOK_SOURCE_DIR) / "scenes";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  ASSERT_FALSE(files.empty()) << "no scenes in " << dir;
  for (const auto& file : files) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    try {
      const Scene scene = parse_scene(text.str(), file.string());
      EXPECT_FALSE(scene.spec.masses.empty()) << file;
    } catch (const SceneError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

// A lattice too large for the memory given is refused before it is built,
// naming the lattice, what it would take and what there is.
TEST(SceneErrors, ALatticeTooLargeForMemoryIsRefusedBeforeItIsBuilt) {
  const std::string text = R"(
[simulation]
dt = 1e-4
duration = 1

[[lattice]]
center = [0, 0, 1]
cells = [300, 300, 300]
)";
  SceneOptions four_gigabytes;
  four_gigabytes.memory_available = 4e9;
  try {
    parse_scene(text, kSource, four_gigabytes);
    ADD_FAILURE() << "a 300^3-cell lattice was built in 4 GB";
  } catch (const SceneError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("test.toml:6:1: lattice[0]: the scene would take about"), std::string::npos) << message;
    EXPECT_NE(message.find("27.3 M masses, 352 M springs), more than the 4 GB available"), std::string::npos)
        << message;
  }
  // the same size of scene, where there is the memory, is not refused by the check
  SceneOptions small;
  small.memory_available = 4e9;
  EXPECT_NO_THROW(parse_scene(R"(
[simulation]
dt = 1e-4
duration = 1

[[lattice]]
center = [0, 0, 1]
cells = [10, 10, 10]
)", kSource, small));
}

// lattice_springs, which the memory check counts with, is what add_lattice makes.
TEST(ScenePrimitives, LatticeCountsAreWhatTheLatticeMakes) {
  for (const std::array<int, 3> cells : {std::array<int, 3>{1, 1, 1}, {2, 1, 1}, {3, 2, 5}, {4, 4, 4}, {1, 7, 2}}) {
    ModelSpec spec;
    LatticeParams lattice;
    lattice.cells = cells;
    const Appended made = add_lattice(spec, lattice);
    EXPECT_EQ(static_cast<double>(made.mass_count), lattice_masses(cells));
    EXPECT_EQ(static_cast<double>(made.spring_count), lattice_springs(cells))
        << cells[0] << " x " << cells[1] << " x " << cells[2];
  }
}

// A run of more than 10^11 steps is a mistake, refused with the count.
TEST(SceneErrors, AnAbsurdStepCountIsRefused) {
  const std::string message = error_of(R"(
[simulation]
dt = 1e-300
duration = 10

[[cube]]
center = [0, 0, 0.1]
)");
  EXPECT_NE(message.find("10 s in steps of 1e-300 s is 1e+301 steps, more than 1e+11: the run would not end"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace springbok
