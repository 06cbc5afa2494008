// `inspect` on runs as they are met outside the happy path: a run still being
// written (said to be running, by whom), one whose process died (to be
// resumed), damaged files (refused on one line of springbok's, HDF5 printing
// nothing of its own), and a damaged text (printed escaped, the JSON valid).
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;

using cli_test::Outcome;
using cli_test::read;
using cli_test::springbok;

std::string tiny_config() { return std::string(SPRINGBOK_SOURCE_DIR) + "/tests/mpi/tiny_gait.toml"; }

std::string this_host() {
  char name[HOST_NAME_MAX + 1] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

// `evolve` of a run with no end in sight, started in the background once its
// first checkpoint is on disk (the history and its lock come before it).
pid_t start_endless_run(const std::string& run) {
  const pid_t child = cli_test::start_springbok(
      {"evolve", "--config", tiny_config(), "--generations", "1000000", "--out", run});
  for (int i = 0; i < 600 && !fs::exists(run); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return child;
}

// A run still being written is said to be running, by its process on this
// host, not to be resumed; once stopped (SIGTERM: exit 75, checkpointed) it is.
TEST(Inspect, ARunBeingWrittenIsSaidRunningByWhom) {
  const fs::path dir = cli_test::fresh_folder("inspect_running");
  const std::string run = (dir / "run.h5").string();
  const pid_t writer = start_endless_run(run);
  ASSERT_TRUE(fs::exists(run)) << "the run wrote no checkpoint in 30 s";

  const Outcome text = springbok("inspect " + run);
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("running (pid " + std::to_string(writer) + " on host " + this_host() + ", since "),
            std::string::npos)
      << text.out;
  EXPECT_EQ(text.out.find("--resume"), std::string::npos) << text.out;
  const Outcome json = springbok("inspect --json " + run);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["complete"], false);
  ASSERT_TRUE(j["running"].is_object()) << j["running"];
  EXPECT_EQ(j["running"]["pid"], writer);
  EXPECT_EQ(j["running"]["host"], this_host());
  EXPECT_EQ(j["running"]["checked"], true);
  EXPECT_EQ(j["running"]["since"].get<std::string>().size(), std::string("2026-01-01T00:00:00Z").size());

  int status = 0;
  ASSERT_EQ(waitpid(writer, &status, WNOHANG), 0) << "the run ended early";
  kill(writer, SIGTERM);
  ASSERT_EQ(waitpid(writer, &status, 0), writer);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 75);
  EXPECT_FALSE(fs::exists(dir / "run.history.h5.writer")) << "an ended run leaves no record of its writer";
  const Outcome stopped = springbok("inspect " + run);
  EXPECT_NE(stopped.out.find("not complete: go on with springbok evolve --resume " + run), std::string::npos)
      << stopped.out;
  EXPECT_TRUE(nlohmann::json::parse(springbok("inspect --json " + run).out)["running"].is_null());
  fs::remove_all(dir);
}

// A run whose process was killed leaves its writer's record behind, naming a
// process that is gone: a stale lock, read as a run to resume.
TEST(Inspect, AStaleLockOfADeadProcessReadsAsARunToResume) {
  const fs::path dir = cli_test::fresh_folder("inspect_stale");
  const std::string run = (dir / "run.h5").string();
  const pid_t writer = start_endless_run(run);
  ASSERT_TRUE(fs::exists(run)) << "the run wrote no checkpoint in 30 s";
  kill(writer, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(writer, &status, 0), writer);
  ASSERT_TRUE(fs::exists(dir / "run.history.h5.writer")) << "killed, the run could not remove its record";
  EXPECT_NE(read(dir / "run.history.h5.writer").find("pid " + std::to_string(writer) + "\n"), std::string::npos);

  const Outcome text = springbok("inspect " + run);
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("not complete: go on with springbok evolve --resume " + run), std::string::npos)
      << text.out;
  EXPECT_EQ(text.out.find("running"), std::string::npos) << text.out;
  EXPECT_TRUE(nlohmann::json::parse(springbok("inspect --json " + run).out)["running"].is_null());

  // a record of another host's process cannot be checked: said so
  std::ofstream(dir / "run.history.h5.writer") << "pid 1\nhost another-host.example\nsince 2026-01-01T00:00:00Z\n";
  const Outcome elsewhere = springbok("inspect " + run);
  EXPECT_NE(elsewhere.out.find("running (on another host, pid 1 on host another-host.example, since "
                               "2026-01-01T00:00:00Z, which cannot be checked from this one)"),
            std::string::npos)
      << elsewhere.out;
  const nlohmann::json j = nlohmann::json::parse(springbok("inspect --json " + run).out);
  EXPECT_EQ(j["running"]["checked"], false);
  EXPECT_EQ(j["running"]["host"], "another-host.example");
  fs::remove_all(dir);
}

// What HDF5 itself may print to stderr: its error stacks ("HDF5-DIAG: Error
// detected ...", "  #000: ... H5A.c ..."), its complaint at exit ("HDF5:
// infinite loop closing library" and a line of interface names); "" when
// there is none of it.
std::string hdf5_text(const std::string& err) {
  std::istringstream lines(err);
  for (std::string line; std::getline(lines, line);) {
    const auto first = line.find_first_not_of(' ');
    const std::string trimmed = first == std::string::npos ? "" : line.substr(first);
    if (line.find("HDF5") != std::string::npos || trimmed.rfind("H5", 0) == 0 || trimmed.rfind("#0", 0) == 0 ||
        line.find("infinite loop") != std::string::npos || line.find("major:") != std::string::npos ||
        line.find("L,T_top") != std::string::npos)
      return line;
  }
  return "";
}

// Each of 300 damaged copies of a real run's files (a fixed seed: bytes
// flipped, the file cut short, blocks zeroed; its run file two times in three,
// its history the third) is read or refused on one line of springbok's, and
// HDF5 prints nothing of its own. Before HDF5's printing was kept off to the
// end and its global heap checked (io/global_heap_check.hpp), 7 of these 300
// ended with HDF5's "infinite loop closing library" after springbok's line,
// and 3 (blocks of the run file's global heap zeroed) never ended.
TEST(Inspect, DamagedRunFilesAreRefusedInSpringboksWordsOnly) {
  const fs::path dir = cli_test::fresh_folder("inspect_damaged");
  const fs::path clean = dir / "clean", work = dir / "work";
  fs::create_directories(clean);
  const std::string run = (clean / "run.h5").string();
  ASSERT_EQ(springbok("evolve --config " + tiny_config() + " --generations 3 --out " + run).exit_code, 0);
  std::mt19937_64 random(20261225);
  const auto below = [&](std::size_t n) { return static_cast<std::size_t>(random() % n); };
  int refused = 0;
  for (int k = 0; k < 300; ++k) {
    fs::remove_all(work);
    fs::create_directories(work);
    for (const char* f : {"run.h5", "run.h5.prev", "run.history.h5"}) fs::copy_file(clean / f, work / f);
    const fs::path target = work / (k % 3 ? "run.h5" : "run.history.h5");
    std::string bytes = read(target);
    std::string what;
    switch (below(4)) {
      case 0:
      case 1: {
        const std::size_t at = below(bytes.size());
        bytes[at] = static_cast<char>(bytes[at] ^ static_cast<char>(1 + below(255)));
        what = "byte " + std::to_string(at) + " flipped";
        break;
      }
      case 2: {
        bytes.resize(below(bytes.size()));
        what = "cut to " + std::to_string(bytes.size()) + " bytes";
        break;
      }
      default: {
        const std::size_t at = below(bytes.size()), n = std::min(1 + below(512), bytes.size() - at);
        bytes.replace(at, n, std::string(n, '\0'));
        what = std::to_string(n) + " bytes zeroed at " + std::to_string(at);
      }
    }
    std::ofstream(target, std::ios::binary | std::ios::trunc) << bytes;
    const std::string name = "case " + std::to_string(k) + ": " + target.filename().string() + ", " + what;

    const Outcome o = springbok("inspect " + (work / "run.h5").string());
    EXPECT_EQ(hdf5_text(o.err), "") << name << "\n" << o.err;
    if (o.exit_code == 0) continue;
    ++refused;
    EXPECT_EQ(o.exit_code, 2) << name << "\n" << o.err;
    EXPECT_EQ(o.err.rfind("springbok inspect: ", 0), 0u) << name << "\n" << o.err;
    EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << name << ": more than one line\n" << o.err;
    // resuming it to the generation it has met: from the previous checkpoint, or refused
    if (k % 10 == 1) {
      const Outcome resumed = springbok("evolve --resume " + (work / "run.h5").string() + " --generations 3");
      EXPECT_EQ(hdf5_text(resumed.err), "") << name << "\n" << resumed.err;
      EXPECT_TRUE(resumed.exit_code == 0 || resumed.exit_code == 2) << name << "\n" << resumed.err;
    }
  }
  EXPECT_GT(refused, 100) << "the damage was mostly not damage";
  fs::remove_all(dir);
}

// A text attribute damaged past UTF-8 is printed escaped, and the JSON stays
// valid UTF-8 (nlohmann::json::parse refuses anything else).
TEST(Inspect, ATextThatIsNotUtf8IsPrintedEscaped) {
  const fs::path dir = cli_test::fresh_folder("inspect_utf8");
  const std::string run = (dir / "run.h5").string();
  ASSERT_EQ(springbok("evolve --config " + tiny_config() + " --generations 1 --out " + run).exit_code, 0);
  {
    const hid_t file = H5Fopen(run.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    H5Adelete(file, "config_source");
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attribute = H5Acreate2(file, "config_source", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* damaged = "config\x8c/default.toml\x1b[2J";
    EXPECT_GE(H5Awrite(attribute, type, &damaged), 0);
    H5Aclose(attribute), H5Sclose(space), H5Tclose(type), H5Fclose(file);
  }
  const Outcome text = springbok("inspect " + run);
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("config config\\x8c/default.toml\\x1b[2J\n"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find('\x8c'), std::string::npos);
  EXPECT_EQ(text.out.find('\x1b'), std::string::npos);
  const Outcome json = springbok("inspect --json " + run);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(json.out)) << json.out;
  EXPECT_EQ(j["config_source"], "config\\x8c/default.toml\\x1b[2J");
  fs::remove_all(dir);
}

}  // namespace
