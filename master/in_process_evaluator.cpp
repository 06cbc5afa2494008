#include "master/in_process_evaluator.hpp"

#include <omp.h>

#include <chrono>

namespace springbok::master {

InProcessEvaluator::InProcessEvaluator(const GenomeSpace& space, const FitnessConfig& fitness,
                                       const BatchOptions& options)
    : local_(space, fitness, options),
      threads_(options.threads > 0 ? options.threads : omp_get_max_threads()) {}

std::vector<Result> InProcessEvaluator::evaluate(std::span<const Candidate> batch) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  std::vector<Result> results = local_.evaluate(batch);
  last_ = {};
  last_.evaluations = results.size();
  last_.threads = threads_;
  for (const Result& r : results) last_.add_evaluation(r.cost);
  last_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  last_.master_cpu_s = process_cpu_seconds() - cpu_start;
  return results;
}

}  // namespace springbok::master
