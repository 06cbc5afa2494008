// What every benchmark of springbok_benchmarks reports: spring evaluations as
// items, per iteration of a fixed number of steps.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace springbok::bench {

// Steps per benchmark iteration: about 5e6 spring evaluations (~10-50 ms).
inline std::uint64_t chunk_steps(std::size_t springs) {
  return std::max<std::uint64_t>(10, 5'000'000 / std::max<std::size_t>(springs, 1));
}

inline void set_counters(benchmark::State& st, std::size_t springs, std::size_t masses, int threads,
                  double steps_per_iteration) {
  const auto iterations = static_cast<double>(st.iterations());
  st.SetItemsProcessed(static_cast<std::int64_t>(iterations * steps_per_iteration *
                                                 static_cast<double>(springs)));
  st.counters["springs"] = static_cast<double>(springs);
  st.counters["masses"] = static_cast<double>(masses);
  st.counters["threads"] = threads;
  st.counters["steps"] = benchmark::Counter(iterations * steps_per_iteration,
                                            benchmark::Counter::kIsRate);
}

}  // namespace springbok::bench
