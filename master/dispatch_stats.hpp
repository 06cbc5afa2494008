// What the master measures of the work it hands out, over a span of time (the
// time between two generations' reports, or the whole run): the evaluation times the workers report, how busy their threads were,
// and the master's own CPU time per evaluation and per message.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "body/fitness.hpp"

namespace springbok::master {

struct DispatchStats {
  std::uint64_t evaluations = 0;
  std::uint64_t requests = 0;        // messages with genomes sent
  std::uint64_t messages = 0;        // all messages sent and received
  std::uint64_t retries = 0;         // candidates sent again after an error result
  std::uint64_t copies = 0;          // requests copied to an idle worker when nothing was pending
  std::uint64_t errors = 0;          // candidates that threw on every attempt
  std::uint64_t hung = 0;            // workers reported silent past their time limit (master/hang_watch.hpp)
  std::uint64_t hung_copies = 0;     // requests of theirs whose candidates went to other workers
  double wall_s = 0.0;               // the span's length
  // thread-seconds spent simulating, summed over the evaluations (EvaluationCost)
  double thread_busy_s = 0.0;
  double master_cpu_s = 0.0;         // the master process's CPU time over the same span
  int workers = 0;                   // worker ranks; 0 when evaluating in-process
  int threads = 0;                   // simulating threads, over all workers
  std::vector<double> evaluation_s;  // each evaluation's thread-seconds
  // evaluations stepped side by side with others (core/lane_group.hpp), and
  // the sum of their lanes' fill
  std::uint64_t side_by_side = 0;
  double lane_fill_sum = 0.0;

  // records one evaluation's thread-seconds and lanes
  void add_evaluation(const EvaluationCost& cost);

  // thread-seconds simulating over threads x wall time: the share of the
  // simulating threads' time that went into simulations (not waiting for work,
  // nor for the slowest robot of a request, nor in messages)
  double utilisation() const;
  // the share of evaluations stepped side by side, and their lanes' mean fill
  double side_by_side_share() const;
  double mean_lane_fill() const;
  // the q-quantile (0..1) of evaluation_s, nearest rank; 0 when empty
  double evaluation_quantile(double q) const;

  void add(const DispatchStats& other);   // evaluation_s is not accumulated
};

// The CPU time this process has used so far [s].
double process_cpu_seconds();

// Spans of time one after another, from when it is made: close(d) gives `d`
// the wall time and this process's CPU time since the span began, and begins
// the next.
class SpanClock {
 public:
  SpanClock();
  void close(DispatchStats& d);

 private:
  std::chrono::steady_clock::time_point start_;
  double cpu_start_ = 0.0;
};

}  // namespace springbok::master
