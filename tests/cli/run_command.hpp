// Runs the springbok binary under test as a user would, through the shell,
// and captures what it printed and how it exited.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace cli_test {

struct Outcome {
  int exit_code = -1;   // -1 when the command could not start or did not exit normally
  std::string out;      // stdout
  std::string err;      // stderr
};

// `springbok ARGS`; ARGS goes through the shell as written. stderr goes to a
// file of this process's own, so that test cases run in parallel keep theirs apart.
inline Outcome springbok(const std::string& args) {
  namespace fs = std::filesystem;
  const fs::path err_file =
      fs::temp_directory_path() / ("springbok_cli_stderr_" + std::to_string(getpid()) + ".txt");
  const std::string command = std::string(SPRINGBOK_EXE) + " " + args + " 2>" + err_file.string();
  Outcome o;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return o;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) o.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  {
    std::ifstream err(err_file);
    o.err.assign(std::istreambuf_iterator<char>(err), {});
  }
  fs::remove(err_file);
  return o;
}

// `springbok COMMAND OPTION` for each (OPTION, message): refused as bad input
// (exit 2) with the message, on one short line.
inline void expect_refused(const std::string& command,
                           std::initializer_list<std::pair<const char*, const char*>> options_and_messages) {
  for (const auto& [option, message] : options_and_messages) {
    const Outcome o = springbok(command + " " + option);
    EXPECT_EQ(o.exit_code, 2) << option;
    EXPECT_NE(o.err.find(message), std::string::npos) << o.err;
    EXPECT_LT(o.err.size(), 200u) << o.err;
  }
}

// `springbok ARGS` in a process of its own, without a shell (so that a signal
// sent to it reaches springbok itself), stdout and stderr to the files
// named; the caller waits for it.
inline pid_t start_springbok(const std::vector<std::string>& args, const std::string& out = "/dev/null",
                             const std::string& err = "/dev/null") {
  const pid_t child = fork();
  if (child == 0) {
    dup2(open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 1);
    dup2(open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 2);
    std::vector<char*> argv{const_cast<char*>(SPRINGBOK_EXE)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(SPRINGBOK_EXE, argv.data());
    _exit(127);
  }
  return child;
}

// An empty folder of the test's own: TMPDIR/springbok_NAME, made anew.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("springbok_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// launch/configs/NAME of the source tree
inline std::string config(const std::string& name) {
  return (std::filesystem::path(SPRINGBOK_SOURCE_DIR) / "launch" / "configs" / name).string();
}

inline std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace cli_test
