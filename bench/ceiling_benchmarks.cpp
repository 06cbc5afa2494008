// Upper bounds for a spring-mass step on this CPU, 1 thread, each doing strictly
// less than a row of the table: the arithmetic of one spring on contiguous
// arrays, no index loads, no mass pass (compiled for the default target, and
// vectorised by the compiler as wide as that allows):
//   ceiling/sqrt_div       a correctly rounded square root and divide per spring;
//   ceiling/spring_force   L = |d|, f = k (L - L0) / L, F = f d.
#include "bench/ceiling_benchmarks.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "bench/benchmark_counters.hpp"

namespace springbok::bench {

namespace {

// The floating-point core of a spring evaluation on contiguous arrays (no gathers,
// no mass pass): L = |d|, f = k (L - L0) / L, F = f d. An upper bound for the spring
// pass on this CPU.
void register_ceiling(const std::string& name, std::size_t n, bool with_force) {
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
    std::vector<double> dx(n), dy(n), dz(n), k(n, 1e4), l0(n, 0.1), fx(n), fy(n), fz(n);
    SplitMix64 rng(7);
    for (std::size_t i = 0; i < n; ++i) {
      dx[i] = rng.uniform(0.05, 0.15);
      dy[i] = rng.uniform(-0.1, 0.1);
      dz[i] = rng.uniform(-0.1, 0.1);
    }
    for (auto _ : st) {
      const double *__restrict px = dx.data(), *__restrict py = dy.data(), *__restrict pz = dz.data();
      const double *__restrict pk = k.data(), *__restrict pl = l0.data();
      double *__restrict ox = fx.data(), *__restrict oy = fy.data(), *__restrict oz = fz.data();
      if (with_force) {
        for (std::size_t i = 0; i < n; ++i) {
          const double len = std::sqrt(px[i] * px[i] + py[i] * py[i] + pz[i] * pz[i]);
          const double f = pk[i] * (len - pl[i]) / len;
          ox[i] = f * px[i];
          oy[i] = f * py[i];
          oz[i] = f * pz[i];
        }
      } else {
        for (std::size_t i = 0; i < n; ++i)
          ox[i] = pk[i] / std::sqrt(px[i] * px[i] + py[i] * py[i] + pz[i] * pz[i]);
      }
      benchmark::DoNotOptimize(fx.data());
      benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(n));
    st.counters["springs"] = static_cast<double>(n);
  })->UseRealTime();
}

}  // namespace

void register_ceilings() {
  register_ceiling("ceiling/sqrt_div/14230", 14230, false);
  register_ceiling("ceiling/spring_force/14230", 14230, true);
}

}  // namespace springbok::bench
