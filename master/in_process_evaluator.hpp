// The master evaluating in-process, when it runs alone (one rank or no
// mpirun): the same GA and the same candidates as with workers, simulated
// here, with the same statistics for the log.
#pragma once

#include "body/evaluator.hpp"
#include "master/dispatch_stats.hpp"

namespace springbok::master {

class InProcessEvaluator final : public Evaluator {
 public:
  InProcessEvaluator(const GenomeSpace& space, const FitnessConfig& fitness, const BatchOptions& options);

  std::vector<Result> evaluate(std::span<const Candidate> batch) override;

  // What it simulated since the last call (or since it was made), over the
  // wall time since then.
  DispatchStats take_interval();

 private:
  LocalEvaluator local_;
  int threads_ = 1;  // the threads it simulates on
  DispatchStats interval_;
  SpanClock clock_;
};

}  // namespace springbok::master
