// The standard measurements of `springbok bench` (docs/PERFORMANCE.md): one
// table per SIMD target this CPU runs, each with the single models, the
// batches and their ratio to the naive baseline; narrower lanes for the
// batches; the energy ledger's cost; feature costs; a large model beside a busy
// core; memory; and the goals, each with its verdict.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench/machine.hpp"
#include "bench/memory.hpp"
#include "bench/throughput.hpp"
#include "core/simd_target.hpp"

namespace springbok::bench {

struct TableRow {
  std::string scene;
  std::size_t springs = 0, masses = 0;  // per step, all models of the row together
  std::size_t models = 1;
  Measurement one_thread;
  std::optional<Measurement> two_threads;
  double speedup = 0.0;                 // median(2 threads) / median(1 thread)
  std::string naive_scene;              // the baseline's scene it compares with
  double vs_naive = 0.0;                // median(1 thread) / median(naive)
};

struct TargetTable {
  SimdTarget simd = SimdTarget::scalar;
  std::size_t lanes = 1;  // doubles per register
  std::vector<TableRow> rows;
};

// A batch stepped with fewer robots per register than the target holds.
struct LaneRow {
  SimdTarget simd = SimdTarget::scalar;
  std::string scene;
  std::size_t lanes = 1;
  Measurement one_thread;
};

// `springbok simulate`'s run: the ledger on, against the same run without it.
struct LedgerRow {
  std::string scene;
  Measurement with_ledger, without;
  double cost = 0.0;      // time with / time without - 1
  double vs_naive = 0.0;  // with the ledger, over the naive baseline
};

struct FeatureCost {
  std::string variant, description;
  std::size_t springs = 0;
  Measurement measurement;
  double rate_vs_all_on = 0.0;  // median / median(all on)
  double time_vs_all_on = 0.0;  // median(all on) / median: > 1 costs more than all on
};

// The 10x10x10 lattice beside another process spinning on core 0.
struct LoadRow {
  std::string threads;  // "default", "1", "2"
  Measurement measurement;
};

struct MemoryRow {
  std::string scene;
  Footprint footprint;
};

// A goal of docs/PERFORMANCE.md with what this run measured for it.
struct Goal {
  std::string what;      // "batch of same-shape robots, AVX-512, 1 thread"
  std::string measured;  // "812 M/s (11.2x the naive baseline)"
  std::string target;    // ">= 800 M/s (floor 500), >= 10x naive"
  std::string verdict;   // "met", "missed", "not on this CPU: ..."
};

struct Report {
  std::string date;  // UTC, when the run started
  Machine machine;
  MeasureOptions options;
  SimdTarget simd = SimdTarget::scalar;  // the default target (what runs use unless told)
  double load_before = -1.0, load_after = -1.0;  // 1-minute load average
  double total_wall_s = 0.0;
  std::vector<Measurement> naive;  // the baseline on each scene it compares on
  std::vector<TargetTable> tables;
  std::vector<LaneRow> lanes;
  std::vector<LedgerRow> ledger;
  std::vector<FeatureCost> features;  // the 10x10x10 lattice on 1 thread, default target
  bool busy_core = false;             // the busy process could be started
  std::vector<LoadRow> under_load;
  std::vector<MemoryRow> memory;
  std::vector<Goal> goals;
};

struct StandardOptions {
  bool quick = false;  // 3 trials of ~0.1 s (a smoke test, not a figure to quote)
  int trials = 0;      // > 0: overrides the number of trials
  std::optional<SimdTarget> only;  // one target's table instead of every one this CPU runs
  std::function<void(const std::string&)> progress;
};

Report standard_report(const StandardOptions& options);

}  // namespace springbok::bench
