#include "bench/machine.hpp"

#include <omp.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/build_info.hpp"

namespace springbok::bench {

namespace {

std::string trim(std::string s) {
  const auto first = s.find_first_not_of(" \t\"");
  const auto last = s.find_last_not_of(" \t\"\n");
  return first == std::string::npos ? std::string{} : s.substr(first, last - first + 1);
}

// The value of the first "key : value" line of /proc/cpuinfo with this key.
std::string cpuinfo(const std::string& key) {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    if (trim(line.substr(0, colon)) == key) return trim(line.substr(colon + 1));
  }
  return {};
}

}  // namespace

double load_average_1min() {
  std::ifstream in("/proc/loadavg");
  double one = -1.0;
  if (!(in >> one)) return -1.0;
  return one;
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Machine this_machine() {
  Machine m;
  // the model name alone can be as vague as "AMD EPYC" under a hypervisor:
  // family and model tell the generations apart (AMD 23/1 Zen 1, 23/49 Zen 2)
  m.cpu = cpuinfo("model name");
  if (m.cpu.empty()) m.cpu = "unknown";
  const std::string family = cpuinfo("cpu family"), model = cpuinfo("model");
  if (!family.empty() && !model.empty()) m.cpu += " (family " + family + " model " + model + ")";
  m.logical_cpus = static_cast<int>(std::thread::hardware_concurrency());
  m.omp_max_threads = omp_get_max_threads();
  {
    std::istringstream flags(cpuinfo("flags"));
    std::string f, simd;
    while (flags >> f)
      if (f == "sse4_2" || f == "avx" || f == "avx2" || f == "fma" || f == "avx512f")
        simd += (simd.empty() ? "" : " ") + f;
    m.cpu_flags = simd;
  }
  m.compiler = build_info().compiler;
  m.build_type = build_info().build_type;
  m.build_flags = build_info().flags;
  {
    std::ifstream in("/etc/os-release");
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("PRETTY_NAME=", 0) == 0) m.os = trim(line.substr(12));
  }
  {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    if (in >> a >> b >> c) m.load_average = a + " " + b + " " + c;
  }
  return m;
}

}  // namespace springbok::bench
