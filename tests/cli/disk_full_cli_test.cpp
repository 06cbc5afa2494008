// A run whose disk fills up: it stops with one clear error naming the run
// file and the checkpoint it keeps, that checkpoint reads back, and once there
// is room again the run resumes and ends exactly as one that never stopped.
#include <sys/mount.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;

using cli_test::Outcome;
using cli_test::read;
using cli_test::springbok;

fs::path folder(const std::string& name) {
  umount((fs::temp_directory_path() / ("springbok_disk_full_" + name)).c_str());   // left by a test stopped midway
  return cli_test::fresh_folder("disk_full_" + name);
}

TEST(DiskFull, TheRunStopsCleanlyAndResumesOnceThereIsRoom) {
  const std::string config = std::string(SPRINGBOK_SOURCE_DIR) + "/tests/mpi/tiny_gait.toml";
  const fs::path small = folder("small"), roomy = folder("roomy");
  // 320 KiB: a few generations of this run's history
  if (mount("tmpfs", small.c_str(), "tmpfs", 0, "size=320k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root in a namespace that allows mounts)";
  const std::string args = " --generations 30 --threads 1";

  const Outcome full = springbok("evolve --config " + config + args + " --out " + (small / "run.h5").string());
  EXPECT_EQ(full.exit_code, 1) << full.err;
  const std::string run = (small / "run.h5").string();
  EXPECT_NE(full.err.find("springbok evolve: " + run + ": the disk is full ("), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("intact; free some space, then springbok evolve --resume " + run), std::string::npos)
      << full.err;
  EXPECT_EQ(full.err.find("HDF5"), std::string::npos) << full.err;

  // the checkpoint it kept reads back
  const Outcome inspected = springbok("inspect " + run);
  EXPECT_EQ(inspected.exit_code, 0) << inspected.err;
  EXPECT_NE(inspected.out.find("not complete"), std::string::npos) << inspected.out;

  // room again: the files moved to a roomy folder, the run goes on to the end
  for (const char* name : {"run.h5", "run.h5.prev", "run.history.h5"})
    if (fs::exists(small / name)) fs::copy_file(small / name, roomy / name);
  umount(small.c_str());
  const Outcome resumed = springbok("evolve --resume " + (roomy / "run.h5").string() + " --summary " +
                                    (roomy / "resumed.json").string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const Outcome whole = springbok("evolve --config " + config + args + " --out " + (roomy / "whole.h5").string() +
                                  " --summary " + (roomy / "whole.json").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_EQ(read(roomy / "resumed.json"), read(roomy / "whole.json"));
  fs::remove_all(small);
  fs::remove_all(roomy);
}

}  // namespace
