// Scene time steps: dt = "auto", the refusal of a dt above the stability limit,
// and damping given per step or per second.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "core/damping.hpp"
#include "core/scene.hpp"
#include "core/stability.hpp"
#include "tests/core/measured.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

namespace fs = std::filesystem;

std::string error_of(std::string_view text) {
  try {
    parse_scene(text, "test.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

// the notes' cube standing on the ground, with [simulation] lines of the caller's choosing
std::string cube_scene(std::string_view simulation) {
  return "[simulation]\n" + std::string(simulation) +
         "duration = 0.5\n\n[ground]\n\n[[cube]]\ncenter = [0.0, 0.0, 0.05]\n";
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// omega_max of the standing cube with K_G on every node, from core/stability directly
double standing_cube_omega() {
  const ModelSpec spec = testing::notes_cube(0.0, 0.5);
  return max_natural_frequency(build_model(spec), initial_state(spec), ContactStiffness::all_nodes);
}

TEST(TimeStep, AutoIsTheFractionOfTheIntegratorsLimit) {
  const double omega = standing_cube_omega();
  const Scene half = parse_scene(cube_scene("dt = \"auto\"\n"), "test.toml");
  EXPECT_NEAR(half.omega_max, omega, 1e-12 * omega);
  EXPECT_DOUBLE_EQ(half.spec.sim.dt, 0.5 * 2.0 / omega);
  const Scene rk4 = parse_scene(cube_scene("dt = \"auto\"\ndt_fraction = 0.25\nintegrator = \"rk4\"\n"), "test.toml");
  EXPECT_DOUBLE_EQ(rk4.spec.sim.dt, 0.25 * 2.785 / omega);
  // implicit Euler has no limit: auto takes the fraction of the symplectic schemes' 2/omega
  const Scene implicit = parse_scene(cube_scene("dt = \"auto\"\nintegrator = \"implicit_euler\"\n"), "test.toml");
  EXPECT_DOUBLE_EQ(implicit.spec.sim.dt, 0.5 * 2.0 / omega);
  testing::report("standing cube dt = \"auto\" (symplectic Euler, fraction 0.5)", half.spec.sim.dt, "s");
}

TEST(TimeStep, AutoIsRefusedForExplicitEuler) {
  const std::string message = error_of(cube_scene("dt = \"auto\"\nintegrator = \"explicit_euler\"\n"));
  EXPECT_EQ(message.rfind("test.toml:2:6: simulation.dt: dt = \"auto\" needs a stability limit", 0), 0u) << message;
}

TEST(TimeStep, BadAutoValuesNameTheKeyAndLine) {
  EXPECT_NE(error_of(cube_scene("dt = \"fast\"\n")).find("test.toml:2:6: simulation.dt: expected a number [s] or \"auto\""),
            std::string::npos);
  for (const char* fraction : {"0.0", "1.5", "-0.5"})
    EXPECT_EQ(error_of(cube_scene("dt = \"auto\"\ndt_fraction = " + std::string(fraction) + "\n"))
                  .rfind("test.toml:3:15: simulation.dt_fraction: must be in (0, 1]", 0),
              0u)
        << fraction;
  EXPECT_EQ(error_of(cube_scene("dt = 1e-4\ndt_fraction = 0.5\n"))
                .rfind("test.toml:3:15: simulation.dt_fraction: only applies with dt = \"auto\"", 0),
            0u);
}

TEST(TimeStep, DtAboveTheLimitIsRefusedNamingDtLimitAndOmega) {
  const double omega = standing_cube_omega();
  const std::string message = error_of(cube_scene("dt = 0.002\n"));
  std::cout << "[ measured ] refusal: " << message << "\n";
  EXPECT_EQ(message.rfind("test.toml:2:6: simulation.dt: dt = 0.002 s is above the stability limit ", 0), 0u)
      << message;
  std::ostringstream limit, omega_text;
  limit << 2.0 / omega;
  omega_text << "omega_max = " << omega << " rad/s";
  EXPECT_NE(message.find(limit.str() + " s of symplectic_euler"), std::string::npos) << message;
  EXPECT_NE(message.find(omega_text.str()), std::string::npos) << message;
  EXPECT_NE(message.find("allow_unstable_dt = true"), std::string::npos) << message;
  // just below the limit loads; the key lets it through above
  std::ostringstream below;
  below.precision(17);
  below << "dt = " << 0.999 * 2.0 / omega << "\n";
  EXPECT_EQ(error_of(cube_scene(below.str())), "");
  EXPECT_EQ(error_of(cube_scene("dt = 0.002\nallow_unstable_dt = true\n")), "");
  // implicit Euler has no limit; explicit Euler is not checked, with a warning
  EXPECT_EQ(error_of(cube_scene("dt = 0.02\nintegrator = \"implicit_euler\"\n")), "");
  const Scene euler = parse_scene(cube_scene("dt = 0.002\nintegrator = \"explicit_euler\"\n"), "test.toml");
  ASSERT_EQ(euler.warnings.size(), 1u);
  EXPECT_NE(euler.warnings[0].find("not checked: explicit_euler gains energy"), std::string::npos);
}

TEST(TimeStep, DeferredResolutionLeavesTheCheckToTheCaller) {
  Scene scene = parse_scene(cube_scene("dt = 0.002\n"), "test.toml", SceneOptions{.resolve_time_step = false});
  scene.spec.sim.dt = 1e-4;  // an override
  EXPECT_NO_THROW(resolve_time_step(scene));
  scene.spec.sim.dt = 0.01;
  EXPECT_THROW(resolve_time_step(scene), SceneError);
}

TEST(Damping, PerStepAndPerSecondKeys) {
  const Scene per_step = parse_scene(cube_scene("dt = 1e-4\ndamping = 0.999\n"), "test.toml");
  EXPECT_EQ(per_step.spec.sim.damping, 0.999);
  const Scene per_second = parse_scene(cube_scene("dt = 1e-4\ndamping_per_second = 0.5\n"), "test.toml");
  EXPECT_DOUBLE_EQ(per_second.spec.sim.damping, std::pow(0.5, 1e-4));
  // with dt = "auto" the per-step factor follows the chosen dt
  const Scene automatic = parse_scene(cube_scene("dt = \"auto\"\ndamping_per_second = 0.5\n"), "test.toml");
  EXPECT_DOUBLE_EQ(automatic.spec.sim.damping, std::pow(0.5, automatic.spec.sim.dt));
  EXPECT_DOUBLE_EQ(automatic.spec.sim.damping, damping_for_dt(per_second.spec.sim.damping, 1e-4, automatic.spec.sim.dt));

  EXPECT_EQ(error_of(cube_scene("dt = 1e-4\ndamping = 0.999\ndamping_per_second = 0.5\n"))
                .rfind("test.toml:4:22: simulation.damping_per_second: give either damping", 0),
            0u);
  EXPECT_EQ(error_of(cube_scene("dt = 1e-4\ndamping_per_second = 1.5\n"))
                .rfind("test.toml:3:22: simulation.damping_per_second: must be in (0, 1]", 0),
            0u);
}

// Damping per second is what the physics sees: a sliding-free, vibrating cube in
// the air loses the same fraction of its velocity per second at either dt.
TEST(Damping, PerSecondGivesTheSameDecayAtEveryDt) {
  double speed_at[2] = {0.0, 0.0};
  const double dts[2] = {1e-4, 4e-4};
  for (int i = 0; i < 2; ++i) {
    std::ostringstream sim;
    sim << "dt = " << dts[i] << "\ndamping_per_second = 0.5\ngravity = [0.0, 0.0, 0.0]\n";
    const std::string text = "[simulation]\n" + sim.str() +
                             "duration = 1.0\n\n[[cube]]\ncenter = [0.0, 0.0, 1.0]\nvelocity = [1.0, 0.0, 0.0]\n";
    const auto run = testing::simulate(parse_scene(text, "test.toml").spec);
    speed_at[i] = run.state.vx[0];
  }
  // a rigid translation: v(1 s) = 0.5 v(0) exactly, up to rounding of the product
  EXPECT_NEAR(speed_at[0], 0.5, 1e-9);
  EXPECT_NEAR(speed_at[1], 0.5, 1e-9);
}

// Every example scene, with its dt replaced by "auto", loads and never diverges.
TEST(TimeStep, AutoNeverDivergesOnTheExampleScenes) {
  const std::regex dt_line(R"((^|\n)dt *= *[^\n#]*)");
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(SPRINGBOK_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".toml") continue;
    const std::string original = read_text(entry.path());
    // the scene as shipped loads: its dt is below the limit
    const Scene shipped = parse_scene(original, entry.path().string());
    testing::report(entry.path().filename().string() + " dt / limit", shipped.spec.sim.dt / shipped.stability_limit);
    const std::string text = std::regex_replace(original, dt_line, "$1dt = \"auto\"", std::regex_constants::format_first_only);
    ASSERT_NE(text, original) << entry.path();
    const Scene scene = parse_scene(text, entry.path().string());
    const auto run = testing::simulate(scene.spec);
    testing::report(entry.path().filename().string() + " auto dt", scene.spec.sim.dt, "s");
    EXPECT_EQ(run.result.status, RunStatus::ok) << entry.path() << ": " << run.result.cause;
    ++scenes;
  }
  EXPECT_GE(scenes, 8);
}

}  // namespace
}  // namespace springbok
