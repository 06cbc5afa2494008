// Evaluators turn genomes into fitness. The GA hands over a batch of
// candidates and matches the results to them by id, so an evaluator may
// answer in any order: an in-process one (here), or one that farms the batch
// out to other processes.
#pragma once

#include <span>
#include <vector>

#include "core/batch.hpp"
#include "evolution/fitness.hpp"
#include "evolution/genome.hpp"
#include "evolution/individual.hpp"

namespace springbok {

class GenomeSpace;

struct Candidate {
  IndividualId id = 0;
  Genome genome;
};

struct Result {
  IndividualId id = 0;
  Fitness fitness;
  EvaluationCost cost;
  std::uint32_t worker = 0;   // the rank that simulated it; 0 for this process
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // One result per candidate, in any order.
  virtual std::vector<Result> evaluate(std::span<const Candidate> batch) = 0;
};

// Decodes every candidate and simulates the batch in this process.
class LocalEvaluator final : public Evaluator {
 public:
  LocalEvaluator(const GenomeSpace& space, const FitnessConfig& fitness, const BatchOptions& options);
  std::vector<Result> evaluate(std::span<const Candidate> batch) override;

 private:
  const GenomeSpace& space_;
  FitnessConfig fitness_;
  BatchOptions options_;
};

}  // namespace springbok
