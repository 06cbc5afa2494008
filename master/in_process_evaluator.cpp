#include "master/in_process_evaluator.hpp"

#include <omp.h>

#include <utility>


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
  DispatchStats d = std::exchange(interval_, {});
  d.threads = threads_;
  clock_.close(d);
  return d;
}

}  // namespace springbok::master
