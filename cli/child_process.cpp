#include "cli/child_process.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>

namespace springbok {

int run_child(const std::vector<std::string>& words, const std::string& who) {
  std::vector<std::string> copy = words;
  std::vector<char*> argv;
  for (std::string& w : copy) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::cout.flush();
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::cerr << who << ": cannot start " << words[0] << ": " << std::strerror(errno) << "\n";
    return -1;
  }
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    std::cerr << who << ": cannot run " << words[0] << ": " << std::strerror(errno) << "\n";
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace springbok
