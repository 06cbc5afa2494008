// What a measurement ran on: CPU, cores, compiler, build flags, load.
#pragma once

#include <string>

namespace springbok::bench {

struct Machine {
  std::string cpu;            // "model name" from /proc/cpuinfo
  int logical_cpus = 0;       // std::thread::hardware_concurrency()
  int omp_max_threads = 0;    // omp_get_max_threads()
  std::string cpu_flags;      // the SIMD extensions among /proc/cpuinfo's flags (sse4_2 avx avx2 fma avx512f)
  std::string compiler;       // __VERSION__
  std::string build_type;     // CMAKE_BUILD_TYPE
  std::string build_flags;    // the compile flags of this library
  std::string os;             // PRETTY_NAME from /etc/os-release
  std::string load_average;   // /proc/loadavg's first three fields, when read
};

Machine this_machine();

// The 1-minute load average now (-1 when unknown).
double load_average_1min();

// UTC now, as "YYYY-MM-DDTHH:MM:SSZ".
std::string utc_now();

}  // namespace springbok::bench
