// Throughput measurement: spring evaluations per second (one spring's force in
// one time step = one evaluation; throughput = springs x steps / wall seconds).
//
// A Contender is something that can simulate a given span of simulated time and
// say how many spring evaluations it made: springbok's run() on one model,
// evaluate_batch() on many, or the naive baseline. measure_interleaved()
// calibrates each contender so that one trial takes about target_trial_s of wall
// time, then runs the trials round-robin (A B C A B C ...) so that whatever else
// the machine does hits all of them alike, and reports the median of each.
// Every trial starts from the same initial state, so every trial of a contender
// simulates exactly the same physics.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bench/machine.hpp"
#include "bench/memory.hpp"
#include "core/model_spec.hpp"

namespace springbok::bench {

struct TrialOutcome {
  double spring_evals = 0.0;  // springs x steps actually simulated
  double wall_s = 0.0;        // timed around the whole call
  double cpu_s = 0.0;         // process CPU time over the same call (all threads)
  bool ok = true;             // false: some model diverged (the trial counts what ran)
  std::string cause;
};

struct Contender {
  std::string name;
  std::size_t springs = 0;  // springs per step (all models of a batch)
  int threads = 1;          // threads it computes on (for the CPU share)
  double dt = 1e-4;         // time step, for rounding trial durations to whole steps
  std::function<TrialOutcome(double sim_seconds)> trial;
};

// springbok's run() on one model, energy ledger off. threads = 1: RunOptions
// threads = 1 (plain loops); threads > 1: parallel_min_springs = 0 and that many
// OpenMP threads.
Contender springbok_run(std::string name, const ModelSpec& spec, int threads);

// evaluate_batch() on all specs with BatchOptions::threads = threads (default
// parallel_min_springs: robots below 10,000 springs run one per thread).
Contender springbok_batch(std::string name, const std::vector<ModelSpec>& specs, int threads);

// The naive object-oriented baseline (naive_baseline.hpp) on the same spec.
Contender naive_run(std::string name, const ModelSpec& spec);

struct MeasureOptions {
  int trials = 5;                // N: the median of N trials is reported
  double target_trial_s = 0.2;   // wall time a trial aims at (0.1 - 0.3 s)
  // progress lines ("calibrating ...") go here when set
  std::function<void(const std::string&)> progress;
};

struct Measurement {
  std::string name;
  std::size_t springs = 0;
  double sim_seconds = 0.0;         // simulated time per trial
  std::vector<double> rates;        // spring evaluations / s of each trial, in run order
  std::vector<double> wall_s;       // wall time of each trial
  std::vector<double> cpu_share;    // cpu_s / (wall_s x threads) of each trial
  double median = 0.0, min = 0.0, max = 0.0;  // of rates [spring evaluations / s]
  // median CPU share: about 1 when the contender had its cores to itself, lower
  // when other processes took them (OpenMP threads spin while they wait, so
  // waiting at a barrier still counts as CPU time; being preempted does not)
  double cpu_share_median = 0.0;
  int threads = 1;
  int resized = 0;                  // trials re-run because they were under 1/4 of the target length
  bool ok = true;
  std::string cause;                // of the first trial that diverged
};

// Calibrates every contender, then runs options.trials rounds of one trial each.
std::vector<Measurement> measure_interleaved(const std::vector<Contender>& contenders,
                                             const MeasureOptions& options);

double median(std::vector<double> values);

// ---------------------------------------------------------------------------
// the standard table (docs/PERFORMANCE.md, `springbok bench`)

struct Target {
  double min_rate_1t = 0.0;       // spring evaluations / s on 1 thread
  double min_speedup = 0.0;       // 2 threads / 1 thread; 0: no 2-thread column
};

struct TableRow {
  std::string scene;
  std::size_t springs = 0, masses = 0;  // per step, all models of the row together
  std::size_t models = 1;
  Measurement one_thread;
  bool has_two_threads = false;
  Measurement two_threads;
  double speedup = 0.0;                 // median(2 threads) / median(1 thread)
  Target target;
  bool pass_rate = false, pass_speedup = true;
  bool pass() const { return pass_rate && pass_speedup; }
};

struct FeatureCost {
  std::string variant, description;
  std::size_t springs = 0;
  Measurement measurement;
  double rate_vs_all_on = 0.0;  // median / median(all on)
  double time_vs_all_on = 0.0;  // median(all on) / median: > 1 costs more than all on
};

struct BaselineRow {
  std::string scene;
  std::size_t springs = 0;
  Measurement springbok, naive;
  double ratio = 0.0;           // median(springbok) / median(naive)
  double target_ratio = 3.5;
  bool pass = false;
};

struct MemoryRow {
  std::string scene;
  Footprint footprint;
};

struct Report {
  std::string date;              // UTC, when the run started
  Machine machine;
  MeasureOptions options;
  double load_before = -1.0, load_after = -1.0;  // 1-minute load average
  double total_wall_s = 0.0;
  std::vector<TableRow> rows;
  std::vector<FeatureCost> features;   // the 10x10x10 lattice on 1 thread
  std::vector<BaselineRow> baseline;
  std::vector<MemoryRow> memory;
  bool all_pass() const;
};

// The whole standard set. quick: 3 trials of ~0.1 s (a smoke test, not a figure
// to quote). trials > 0 overrides the number of trials.
struct StandardOptions {
  bool quick = false;
  int trials = 0;
  std::function<void(const std::string&)> progress;
};

Report standard_report(const StandardOptions& options);

}  // namespace springbok::bench
