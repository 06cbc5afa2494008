#include "cli/memory_available.hpp"

#include <algorithm>
#include <fstream>
#include <string>

namespace springbok {

namespace {

// The number in `path` ("max", or a missing file: none).
double number_in(const char* path) {
  std::ifstream in(path);
  double value = 0.0;
  return in >> value ? value : 0.0;
}

// MemAvailable of /proc/meminfo, in bytes.
double kernel_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024.0;
  return 0.0;
}

}  // namespace

double memory_available() {
  double available = kernel_available();
  // cgroup v2: the job's limit less what it uses already
  const double limit = number_in("/sys/fs/cgroup/memory.max");
  if (limit > 0.0) {
    const double left = std::max(0.0, limit - number_in("/sys/fs/cgroup/memory.current"));
    available = available > 0.0 ? std::min(available, left) : left;
  }
  return available;
}

}  // namespace springbok
