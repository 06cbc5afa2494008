// `springbok simulate` as a user runs it: every example scene, the built-in
// default, the JSON summary's fields, exit codes for divergence and bad input,
// and the trajectory file.
#include <fcntl.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "../root_attribute.hpp"

namespace {

namespace fs = std::filesystem;

using cli_test::expect_refused;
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

TEST(SimulateCli, VersionNamesTheBuildTheSimdTargetAndTheInstall) {
  const Outcome o = springbok("--version");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(std::regex_match(
      o.out, std::regex(R"(springbok \d+\.\d+\.\d+ \(commit ([0-9a-f]{12}(-dirty)?|unknown), \w+, .+, SIMD \w+\)\n)"
                        R"(build tree at .+, source .+\n)")))
      << o.out;
  EXPECT_NE(o.out.find("build tree at " SPRINGBOK_BINARY_DIR ", source " SPRINGBOK_SOURCE_DIR "\n"), std::string::npos)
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
  EXPECT_TRUE(j["displacement"].is_null()) << "a diverged run reports no result";
  EXPECT_TRUE(j["com_end"].is_null());
  const Outcome text = springbok("simulate --dt 0.02 --allow-unstable-dt " + scene("bouncing_cube.toml"));
  EXPECT_NE(text.out.find("DIVERGED"), std::string::npos);
  EXPECT_NE(text.out.find("displacement none: a diverged run has no result"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find(" m horizontally"), std::string::npos) << text.out;
}

// Above its stability limit the walking cube stays within its bounds while its
// energy grows from 22 J to 13 kJ: the ledger calls that a divergence, not ok.
TEST(SimulateCli, EnergyTheIntegratorMadeIsADivergence) {
  const Outcome o = springbok("simulate --json --dt 0.002 --allow-unstable-dt");
  EXPECT_EQ(o.exit_code, 3) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["status"], "diverged");
  EXPECT_NE(j["cause"].get<std::string>().find("the integrator made"), std::string::npos) << j["cause"];
  EXPECT_NE(j["cause"].get<std::string>().find("dt = 0.002 s is too large"), std::string::npos) << j["cause"];
  // the same cube at its default dt makes a few percent of its work at most
  const auto fine = nlohmann::json::parse(springbok("simulate --json").out);
  EXPECT_EQ(fine["status"], "ok");
  EXPECT_LT(fine["energy"]["max_created"].get<double>(), 0.05);
}

// Runs `springbok ARGS` without a shell (so that it gets SIGINT as a terminal's
// Ctrl-C would give it), sends it `signal` a second after `wait_for` appears,
// and returns how it exited and what it printed.
Outcome run_and_signal(const std::vector<std::string>& args, const fs::path& wait_for, int signal) {
  const fs::path out = fs::temp_directory_path() / ("springbok_signal_out_" + std::to_string(getpid()));
  const fs::path err = fs::temp_directory_path() / ("springbok_signal_err_" + std::to_string(getpid()));
  const pid_t child = cli_test::start_springbok(args, out.string(), err.string());
  for (int i = 0; i < 200 && !fs::exists(wait_for); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  kill(child, signal);
  int status = 0;
  waitpid(child, &status, 0);
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream o_in(out), e_in(err);
  o.out.assign(std::istreambuf_iterator<char>(o_in), {});
  o.err.assign(std::istreambuf_iterator<char>(e_in), {});
  fs::remove(out);
  fs::remove(err);
  return o;
}

// Ctrl-C or SIGTERM ends the run where it is: the summary says so, the
// trajectory and its sidecar hold the frames up to then, the exit status is
// the shell's for the signal.
TEST(SimulateCli, ASignalCutsTheRunShortAndKeepsTheTrajectory) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const std::string name = signal == SIGINT ? "SIGINT" : "SIGTERM";
    SCOPED_TRACE(name);
    const fs::path h5 = fs::temp_directory_path() / "springbok_cli_cut.h5";
    fs::remove(h5);
    fs::remove(fs::path(h5).replace_extension(".xdmf"));
    const Outcome o = run_and_signal({"simulate", "--json", "--duration", "10000", "--every", "1000", "--out", h5.string()},
                                     h5, signal);
    EXPECT_EQ(o.exit_code, 128 + signal) << o.err;
    EXPECT_NE(o.err.find("cut short by " + name), std::string::npos) << o.err;
    const auto j = nlohmann::json::parse(o.out);
    EXPECT_EQ(j["status"], "interrupted");
    EXPECT_LT(j["t_end"].get<double>(), 10000.0);
    EXPECT_NE(j["cause"].get<std::string>().find("interrupted at t = "), std::string::npos);
    EXPECT_EQ(test_files::root_text_attribute(h5.string(), "status"), "interrupted");
    const fs::path xdmf = fs::path(h5).replace_extension(".xdmf");
    ASSERT_TRUE(fs::exists(xdmf));
    std::ifstream in(xdmf);
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    EXPECT_NE(text.find("</Xdmf>"), std::string::npos);
    fs::remove(h5);
    fs::remove(xdmf);
  }
}

// On a terminal a run draws a progress bar on stderr (first at its 4096th
// step, whatever the machine's speed); through a pipe it prints nothing there.
TEST(SimulateCli, AProgressBarOnATerminalOnly) {
  const Outcome piped = springbok("simulate --duration 2");
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err, "");
  // script(1) (util-linux) runs the command on a terminal of its own
  const std::string command = "script -qec '" + std::string(SPRINGBOK_EXE) + " simulate --duration 2' /dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  EXPECT_EQ(pclose(pipe), 0) << text;
  EXPECT_NE(text.find("simulate ["), std::string::npos) << text;
  EXPECT_NE(text.find(" of 2 s"), std::string::npos) << text;
  EXPECT_NE(text.find(" left"), std::string::npos) << text;
  EXPECT_NE(text.find("status       ok"), std::string::npos) << text;
}

// view, render and plot take a trajectory or a run file (its champion,
// re-simulated) and refuse anything else before starting.
TEST(ToolsCli, RefuseWhatIsNeitherATrajectoryNorARunFile) {
  const fs::path text = fs::temp_directory_path() / "springbok_cli_not_hdf5.h5";
  std::ofstream(text) << "not HDF5\n";
  const fs::path other = fs::temp_directory_path() / "springbok_cli_other.h5";
  H5Fclose(H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  for (const std::string tool : {"view", "render", "plot"}) {
    SCOPED_TRACE(tool);
    const std::string out = tool == "view" ? "" : " --out x.png";
    const Outcome a = springbok(tool + " " + text.string() + out);
    EXPECT_EQ(a.exit_code, 2) << a.err;
    EXPECT_NE(a.err.find(text.string() + " is not an HDF5 file"), std::string::npos) << a.err;
    const Outcome b = springbok(tool + " " + other.string() + out);
    EXPECT_EQ(b.exit_code, 2) << b.err;
    EXPECT_NE(b.err.find("is an HDF5 file but not springbok's (no 'format' attribute)"), std::string::npos) << b.err;
  }
  fs::remove(text);
  fs::remove(other);
}

TEST(ToolsCli, ARunFileShowsItsChampion) {
  const fs::path run = fs::temp_directory_path() / "springbok_cli_tool_run.h5";
  const fs::path png = fs::temp_directory_path() / "springbok_cli_tool_run.png";
  fs::remove(png);
  fs::remove(run);   // a run file is not replaced without --force
  const Outcome evolve = springbok("evolve --config " + (fs::path(SPRINGBOK_SOURCE_DIR) / "launch/configs/gait.toml").string() +
                                   " --generations 1 --threads 2 --out " + run.string());
  ASSERT_EQ(evolve.exit_code, 0) << evolve.err;
  const Outcome plot = springbok("plot " + run.string() + " --out " + png.string());
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_NE(plot.err.find(run.string() + " is an evolution run; showing its champion"), std::string::npos) << plot.err;
  EXPECT_NE(plot.out.find("status       ok"), std::string::npos) << plot.out;
  EXPECT_TRUE(fs::exists(png));
  fs::remove(run);
  fs::remove(png);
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
  EXPECT_EQ(test_files::root_text_attribute(out.string(), "status"), "ok");
  // the build that wrote it
  const auto j = nlohmann::json::parse(o.out);
  for (const char* key : {"version", "commit", "build_type", "compiler", "simd"})
    EXPECT_EQ(test_files::root_text_attribute(out.string(), ("springbok_" + std::string(key)).c_str()),
              j["build"][key].get<std::string>())
        << key;
}

TEST(SimulateCli, NumbersOutOfRangeSayWhatIsWrong) {
  expect_refused("simulate " + scene("walking_cube.toml"), {{"--dt inf", "--dt: must be a number, got inf"},
                                                            {"--dt 0", "--dt: must be more than 0, got 0"},
                                                            {"--duration nan", "--duration: must be a number, got nan"},
                                                            {"--duration -1", "--duration: must be 0 or more, got -1"},
                                                            {"--dt 1e-300", "steps, more than 1e+11: the run would not end"}});
}

// A lattice that would exhaust the memory is refused at once, before it is
// built, rather than grown until the kernel kills the process.
TEST(SimulateCli, ASceneTooLargeForThisMachineIsRefusedAtOnce) {
  const fs::path huge = fs::temp_directory_path() / "springbok_huge_lattice.toml";
  std::ofstream(huge) << "[simulation]\ndt = 1e-4\nduration = 1\n\n[[lattice]]\ncenter = [0, 0, 1]\n"
                         "cells = [300, 300, 300]\n";
  const Outcome o = springbok("simulate " + huge.string());
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find(huge.string() + ":5:1: lattice[0]: the scene would take about "),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("GB to simulate (27.3 M masses, 352 M springs), more than the "), std::string::npos) << o.err;
  fs::remove(huge);
}

}  // namespace
