// Throughput measurement: spring evaluations per second (one spring's force in
// one time step = one evaluation; throughput = springs x steps / wall seconds).
//
// A Contender is something that can simulate a given span of simulated time and
// say how many spring evaluations it made: springbok's run() on one model,
// evaluate_batch() on many, or the naive baseline. measure_interleaved()
// calibrates each contender so that one trial takes about target_trial_s of wall
// time, then runs the trials in rounds (A B C, B C A, C A B ...) so that whatever else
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
#include "core/simd_target.hpp"

namespace springbok::bench {

struct TrialOutcome {
  double spring_evals = 0.0;  // springs x steps actually simulated
  double wall_s = 0.0;        // timed around the whole call
  double cpu_s = 0.0;         // process CPU time over the same call (all threads)
  bool ok = true;             // false: some model diverged (the trial counts what ran)
  std::string cause;
  double side_by_side = 0.0;  // batches: the share of robots stepped side by side
  double lane_fill = 0.0;     // ... and how full their lanes were
};

struct Contender {
  std::string name;
  std::size_t springs = 0;  // springs per step (all models of a batch)
  int threads = 1;          // threads it computes on (for the CPU share)
  double dt = 1e-4;         // time step, for rounding trial durations to whole steps
  std::function<TrialOutcome(double sim_seconds)> trial;
};

struct RunSetup {
  SimdTarget simd = SimdTarget::scalar;
  int threads = 1;      // > 1: that many, parallel_min_springs = 0; 0: the default choice of one or all
  bool ledger = false;  // the energy ledger, as `springbok simulate` keeps it
};

// springbok's run() on one model.
Contender springbok_run(std::string name, const ModelSpec& spec, const RunSetup& setup);

struct BatchSetup {
  SimdTarget simd = SimdTarget::scalar;
  int threads = 1;
  std::size_t lanes = 0;  // robots per register at most; 0: the target's widest; 1: none side by side
};

// evaluate_batch() on all specs (default parallel_min_springs: robots below
// 10,000 springs run one unit per thread).
Contender springbok_batch(std::string name, const std::vector<ModelSpec>& specs, const BatchSetup& setup);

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
  double side_by_side = 0.0, lane_fill = 0.0;  // batches, of the last trial (the same every trial)
  bool ok = true;
  std::string cause;                // of the first trial that diverged
};

// Calibrates every contender, then runs options.trials rounds of one trial each.
std::vector<Measurement> measure_interleaved(const std::vector<Contender>& contenders,
                                             const MeasureOptions& options);

double median(std::vector<double> values);

}  // namespace springbok::bench
