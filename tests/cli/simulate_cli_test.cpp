// `springbok simulate` as a user runs it: every example scene, the built-in
// default, the JSON summary's fields, exit codes for divergence and bad input,
// and the trajectory file.
#include <hdf5.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "../root_attribute.hpp"

namespace {

namespace fs = std::filesystem;

using cli_test::Outcome;
using cli_test::springbok;

std::string scene(const std::string& name) {
  return (fs::path(SPRINGBOK_SOURCE_DIR) / "scenes" / name).string();
}

TEST(SimulateCli, EveryExampleSceneRunsOk) {
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SPRINGBOK_SOURCE_DIR) / "scenes")) {
    if (entry.path().extension() != ".toml") continue;
    ++scenes;
    const Outcome o = springbok("simulate --json " + entry.path().string());
    ASSERT_EQ(o.exit_code, 0) << entry.path() << "\n" << o.err;
    const auto j = nlohmann::json::parse(o.out);
    EXPECT_EQ(j["status"], "ok") << entry.path();
    EXPECT_GT(j["steps"].get<long>(), 0);
  }
  EXPECT_GE(scenes, 7);
}

TEST(SimulateCli, JsonHasTheDocumentedFields) {
  const Outcome o = springbok("simulate --json --duration 0.5 " + scene("bouncing_cube.toml"));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  for (const char* key : {"status", "t_end", "steps", "dt", "integrator", "masses", "springs",
                          "com_start", "com_end", "displacement", "energy", "momentum_drift",
                          "wall_s", "spring_evals_per_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"initial", "final", "max_rel_drift", "dissipated"})
    EXPECT_TRUE(j["energy"].contains(key)) << key;
  EXPECT_EQ(j["masses"], 8);
  EXPECT_EQ(j["springs"], 28);
  EXPECT_EQ(j["steps"], 5000);
  EXPECT_NEAR(j["t_end"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(j["com_start"].size(), 3u);
  for (const char* key : {"version", "commit", "build_type", "compiler", "simd"})
    EXPECT_TRUE(j["build"].contains(key)) << key;
  EXPECT_EQ(j["build"]["simd"], j["simd"]);
  EXPECT_NE(springbok("--version").out.find("commit " + j["build"]["commit"].get<std::string>() + ","),
            std::string::npos);
}

TEST(SimulateCli, VersionNamesTheBuildAndTheSimdTarget) {
  const Outcome o = springbok("--version");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(std::regex_match(
      o.out, std::regex(R"(springbok \d+\.\d+\.\d+ \(commit ([0-9a-f]{12}(-dirty)?|unknown), \w+, .+, SIMD \w+\)\n)")))
      << o.out;
  setenv("SPRINGBOK_SIMD", "scalar", 1);  // the command inherits it
  const Outcome scalar = springbok("--version");
  unsetenv("SPRINGBOK_SIMD");
  EXPECT_NE(scalar.out.find(", SIMD scalar)"), std::string::npos) << scalar.out;
}

TEST(SimulateCli, BuiltinDefaultIsTheWalkingCubeAndItWalks) {
  const Outcome o = springbok("simulate --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["springs"], 28);
  EXPECT_GT(j["displacement"].get<double>(), 0.1);  // metres in its 10 s
  const Outcome human = springbok("simulate");
  EXPECT_EQ(human.exit_code, 0);
  EXPECT_NE(human.out.find("displacement"), std::string::npos);
}

TEST(SimulateCli, DivergedRunExitsNonZeroAndSaysSo) {
  // 0.02 s is ten times the stability limit: refused unless allowed, then it diverges
  const Outcome o = springbok("simulate --json --dt 0.02 --allow-unstable-dt " + scene("bouncing_cube.toml"));
  EXPECT_EQ(o.exit_code, 3);
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["status"], "diverged");
  EXPECT_FALSE(j["cause"].get<std::string>().empty());
  EXPECT_NE(o.err.find("diverged"), std::string::npos);
}

TEST(SimulateCli, DtAboveTheStabilityLimitIsRefused) {
  const Outcome o = springbok("simulate --json --dt 0.02 " + scene("bouncing_cube.toml"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("--dt: dt = 0.02 s is above the stability limit"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("omega_max = "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("--allow-unstable-dt"), std::string::npos) << o.err;
  EXPECT_TRUE(o.out.empty());
}

TEST(SimulateCli, ImplicitEulerRunsAtTenTimesTheLimit) {
  const Outcome o =
      springbok("simulate --json --dt 0.02 --integrator implicit_euler " + scene("bouncing_cube.toml"));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["integrator"], "implicit_euler");
}

TEST(SimulateCli, BadSceneExitsTwoNamingKeyAndLine) {
  const fs::path bad = fs::temp_directory_path() / "springbok_bad_scene.toml";
  std::ofstream(bad) << "[simulation]\ndt = 1e-4\nduration = 1.0\nspeed = 3\n\n[[mass]]\n"
                        "position = [0.0, 0.0, 0.0]\nmass = 0.1\n";
  const Outcome o = springbok("simulate " + bad.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("simulation.speed"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(":4:"), std::string::npos) << o.err;
  EXPECT_TRUE(o.out.empty());
}

TEST(SimulateCli, MissingSceneFileIsBadInput) {
  const Outcome o = springbok("simulate /nonexistent/scene.toml");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_FALSE(o.err.empty());
}

TEST(SimulateCli, WritesTrajectoryWithFrameZeroAndEveryNthStep) {
  const fs::path out = fs::temp_directory_path() / "springbok_cli_traj.h5";
  fs::remove(out);
  const Outcome o =
      springbok("simulate --json --duration 0.1 --every 10 --out " + out.string() + " " +
                scene("bouncing_cube.toml"));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  ASSERT_TRUE(fs::exists(out));
  EXPECT_TRUE(fs::exists(fs::path(out).replace_extension(".xdmf")));
  const hid_t file = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t positions = H5Dopen2(file, "/positions", H5P_DEFAULT);
  const hid_t space = H5Dget_space(positions);
  hsize_t dims[3] = {0, 0, 0};
  ASSERT_EQ(H5Sget_simple_extent_ndims(space), 3);
  H5Sget_simple_extent_dims(space, dims, nullptr);
  EXPECT_EQ(dims[0], 1000u / 10u + 1u);  // frame 0, then every 10th of 1000 steps
  EXPECT_EQ(dims[1], 8u);
  EXPECT_EQ(dims[2], 3u);
  H5Sclose(space);
  H5Dclose(positions);
  H5Fclose(file);
  // the build that wrote it
  const auto j = nlohmann::json::parse(o.out);
  for (const char* key : {"version", "commit", "build_type", "compiler", "simd"})
    EXPECT_EQ(test_files::root_text_attribute(out.string(), ("springbok_" + std::string(key)).c_str()),
              j["build"][key].get<std::string>())
        << key;
}

}  // namespace
