#include "evolution/evaluator.hpp"

#include <exception>

#include "evolution/genome_space.hpp"

namespace springbok {

LocalEvaluator::LocalEvaluator(const GenomeSpace& space, const FitnessConfig& fitness,
                               const BatchOptions& options)
    : space_(space), fitness_(fitness), options_(options) {}

std::vector<Result> LocalEvaluator::evaluate(std::span<const Candidate> batch) {
  std::vector<ModelSpec> specs(batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) specs[i] = space_.decode(batch[i].genome);
  std::vector<EvaluationCost> costs;
  const std::vector<Fitness> fitness = measure_fitness(specs, fitness_, options_, &costs);
  std::vector<Result> results(batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) results[i] = {batch[i].id, fitness[i], costs[i]};
  return results;
}

}  // namespace springbok
