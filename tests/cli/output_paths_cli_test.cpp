// Where the commands write, as a user gets it wrong: a missing folder, a
// folder for a file, a read-only folder, a file of another kind, a run not
// meant to be replaced, a file another process has open. Each is refused
// with exit 2 and one line naming the option and the path, before any work,
// and what was there before is left as it was.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <chrono>
#include <csignal>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;

using cli_test::Outcome;
using cli_test::read;
using cli_test::springbok;

fs::path folder(const std::string& name) { return cli_test::fresh_folder("output_paths_" + name); }

std::string tiny_config() { return std::string(SPRINGBOK_SOURCE_DIR) + "/tests/mpi/tiny_gait.toml"; }

// Refused as bad input, on one line naming `what`, before any work was done.
void expect_refused_early(const Outcome& o, const std::string& what) {
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find(what), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << "more than one line:\n" << o.err;
  EXPECT_EQ(o.err.find("generation"), std::string::npos) << "work was done first:\n" << o.err;
  EXPECT_EQ(o.err.find("HDF5-DIAG"), std::string::npos) << o.err;
}

TEST(OutputPaths, AMissingFolderIsRefusedBeforeAnyWork) {
  const fs::path dir = folder("missing");
  ASSERT_EQ(springbok("simulate --duration 0.05 --out " + (dir / "walk.h5").string()).exit_code, 0);
  ASSERT_EQ(springbok("evolve --config " + tiny_config() + " --generations 1 --out " + (dir / "run.h5").string())
                .exit_code, 0);
  const std::string missing = (dir / "nowhere").string();
  const std::string evolve = "evolve --config " + tiny_config() + " ";
  expect_refused_early(springbok(evolve + "--out " + missing + "/run.h5"),
                       "--out: " + missing + "/run.h5: the folder " + missing + " does not exist");
  expect_refused_early(springbok(evolve + "--summary " + missing + "/s.json"), "--summary: " + missing);
  expect_refused_early(springbok(evolve + "--champion-scene " + missing + "/c.toml"), "--champion-scene: " + missing);
  expect_refused_early(springbok("simulate --out " + missing + "/walk.h5"), "--out: " + missing);
  const std::string walk = (dir / "walk.h5").string(), run = (dir / "run.h5").string();
  expect_refused_early(springbok("render " + walk + " --out " + missing + "/walk.png"), "--out: " + missing);
  expect_refused_early(springbok("plot " + walk + " --out " + missing + "/energy.png"), "--out: " + missing);
  expect_refused_early(springbok("replay " + run + " --out " + missing + "/champion.h5"), "--out: " + missing);
  const std::string scene = std::string(SPRINGBOK_SOURCE_DIR) + "/scenes/walking_cube.toml";
  expect_refused_early(springbok("audit " + scene + " --csv " + missing + "/audit.csv"), "--csv: " + missing);
  fs::remove_all(dir);
}

TEST(OutputPaths, AFolderIsNoFileName) {
  const fs::path dir = folder("is_folder");
  expect_refused_early(springbok("simulate --out " + dir.string()), "--out: " + dir.string() + ": is a folder");
  expect_refused_early(springbok("evolve --config " + tiny_config() + " --out " + dir.string()), "is a folder");
  fs::remove_all(dir);
}

TEST(OutputPaths, ARunIsReplacedOnlyWithForce) {
  const fs::path dir = folder("force");
  const std::string run = (dir / "run.h5").string();
  const std::string evolve = "evolve --config " + tiny_config() + " --out " + run;
  ASSERT_EQ(springbok(evolve + " --generations 3").exit_code, 0);
  const std::string before = read(run), history_before = read(dir / "run.history.h5");

  expect_refused_early(springbok(evolve + " --generations 1"),
                       "--out: " + run + ": holds a run; --resume continues it, --force replaces it");
  EXPECT_EQ(read(run), before) << "the refused run changed the run file";
  EXPECT_EQ(read(dir / "run.history.h5"), history_before);

  const Outcome forced = springbok(evolve + " --generations 1 --force");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(read(run), before);
  // a resumed run goes on writing its own file: no --force needed
  EXPECT_EQ(springbok("evolve --resume " + run + " --generations 2").exit_code, 0);
  // a history without its run file (killed before its first checkpoint, torn) is replaced
  fs::remove(run);
  std::ofstream(dir / "run.history.h5") << "torn";
  const Outcome again = springbok(evolve + " --generations 1");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  fs::remove_all(dir);
}

TEST(OutputPaths, OneKindOfFileNeverReplacesAnother) {
  const fs::path dir = folder("kinds");
  const std::string run = (dir / "run.h5").string(), walk = (dir / "walk.h5").string();
  ASSERT_EQ(springbok("evolve --config " + tiny_config() + " --generations 1 --out " + run).exit_code, 0);
  ASSERT_EQ(springbok("simulate --duration 0.05 --out " + walk).exit_code, 0);
  const std::string run_bytes = read(run), walk_bytes = read(walk);
  std::ofstream(dir / "walker.toml") << "[meta]\n";

  expect_refused_early(springbok("simulate --duration 0.05 --out " + run),
                       "--out: " + run + ": is a run file (evolve --out), not a trajectory (simulate --out)");
  expect_refused_early(springbok("evolve --config " + tiny_config() + " --out " + walk + " --force"),
                       "is a trajectory (simulate --out), not a run file");
  expect_refused_early(springbok("simulate --duration 0.05 --out " + (dir / "walker.toml").string()),
                       "is a file that is not HDF5, not a trajectory");
  expect_refused_early(springbok("evolve --config " + tiny_config() + " --summary " + run),
                       "--summary: " + run + ": is a run file (evolve --out); it is not replaced");
  EXPECT_EQ(read(run), run_bytes);
  EXPECT_EQ(read(walk), walk_bytes);
  EXPECT_EQ(read(dir / "walker.toml"), "[meta]\n");
  // a trajectory replaces a trajectory, as a re-run simulation does
  EXPECT_EQ(springbok("simulate --duration 0.05 --out " + walk).exit_code, 0);
  fs::remove_all(dir);
}

TEST(OutputPaths, AReadOnlyFolderIsRefused) {
  const fs::path dir = folder("read_only");
  // root writes through every permission: only a read-only mount stops it
  if (mount("tmpfs", dir.c_str(), "tmpfs", MS_RDONLY, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a read-only tmpfs here (needs root in a namespace that allows mounts)";
  expect_refused_early(springbok("simulate --out " + (dir / "walk.h5").string()),
                       "cannot write in the folder " + dir.string() + " (Read-only file system)");
  expect_refused_early(springbok("evolve --config " + tiny_config() + " --out " + (dir / "run.h5").string()),
                       "Read-only file system");
  Outcome report = springbok("study --quick --only work --out " + (dir / "accuracy").string());
  EXPECT_EQ(report.exit_code, 2) << report.err;
  EXPECT_NE(report.err.find("--out: " + (dir / "accuracy").string()), std::string::npos) << report.err;
  umount(dir.c_str());
  fs::remove_all(dir);
}

TEST(OutputPaths, ARunAnotherProcessHasOpenIsNotResumed) {
  const fs::path dir = folder("in_use");
  const std::string run = (dir / "run.h5").string();
  ASSERT_EQ(springbok("evolve --config " + tiny_config() + " --generations 1 --out " + run).exit_code, 0);
  // what HDF5 takes for a program that has the history open to read
  const int fd = open((dir / "run.history.h5").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_SH), 0);
  const std::string before = read(run);
  expect_refused_early(springbok("evolve --resume " + run + " --generations 2"),
                       "--resume: " + (dir / "run.history.h5").string() + " is open in another process");
  EXPECT_EQ(read(run), before);
  close(fd);
  EXPECT_EQ(springbok("evolve --resume " + run + " --generations 2").exit_code, 0);
  fs::remove_all(dir);
}

// A second evolve on the files of a run still going, told to replace it or to
// continue it, is refused before it writes a byte; once the first has ended,
// the run resumes.
TEST(OutputPaths, ARunStillGoingIsNeitherReplacedNorResumedByAnother) {
  const fs::path dir = folder("still_going");
  const std::string run = (dir / "run.h5").string();
  const pid_t first = cli_test::start_springbok({"evolve", "--config", tiny_config(), "--generations", "1000000", "--out", run});
  // the run file appears at the first checkpoint, after the history (and its lock)
  for (int i = 0; i < 600 && !fs::exists(run); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(run)) << "the first run wrote no checkpoint in 30 s";
  const std::string in_use = (dir / "run.history.h5").string() + " is open in another process";
  expect_refused_early(springbok("evolve --config " + tiny_config() + " --generations 2 --force --out " + run),
                       "--out: " + in_use);
  expect_refused_early(springbok("evolve --resume " + run + " --generations 2"), "--resume: " + in_use);
  int status = 0;
  ASSERT_EQ(waitpid(first, &status, WNOHANG), 0) << "the first run ended early";
  kill(first, SIGTERM);   // it stops at its next generation, checkpointed
  ASSERT_EQ(waitpid(first, &status, 0), first);
  // stopped, the run is not complete: resumed with a budget it has met, it ends at once
  const Outcome resumed = springbok("evolve --resume " + run + " --generations 1");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  fs::remove_all(dir);
}

}  // namespace
