#include "master/in_process_evaluator.hpp"

#include <omp.h>


namespace springbok::master {

InProcessEvaluator::InProcessEvaluator(const GenomeSpace& space, const FitnessConfig& fitness,
                                       const BatchOptions& options)
    : local_(space, fitness, options),
      threads_(options.threads > 0 ? options.threads : omp_get_max_threads()) {}

std::vector<Result> InProcessEvaluator::evaluate(std::span<const Candidate> batch) {
  std::vector<Result> results = local_.evaluate(batch);
  interval_.evaluations += results.size();
  for (const Result& r : results) interval_.add_evaluation(r.cost);
  return results;
}

DispatchStats InProcessEvaluator::take_interval() {
  const auto now = std::chrono::steady_clock::now();
  const double cpu = process_cpu_seconds();
  DispatchStats d = std::move(interval_);
  d.threads = threads_;
  d.wall_s = std::chrono::duration<double>(now - interval_start_).count();
  d.master_cpu_s = cpu - interval_cpu_start_;
  interval_ = {};
  interval_start_ = now;
  interval_cpu_start_ = cpu;
  return d;
}

}  // namespace springbok::master
