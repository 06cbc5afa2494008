// Evaluators turn genomes into fitness. The GA hands over batches of
// candidates (one per island and generation) and matches the results to them
// by id, so an evaluator may answer in any order: an in-process one (here),
// or one that farms the batches out to other processes.
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <utility>
#include <vector>

#include "body/fitness.hpp"
#include "body/genome.hpp"
#include "body/individual_id.hpp"
#include "core/batch.hpp"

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

// A submitted batch whose results are all in.
struct DoneBatch {
  std::uint64_t tag = 0;
  std::vector<Result> results;   // one per candidate, in any order
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // One batch, start to end: one result per candidate, in any order.
  virtual std::vector<Result> evaluate(std::span<const Candidate> batch) = 0;

  // Batches in flight side by side, each under the caller's `tag` (distinct
  // among those submitted and not yet done; where an evaluator has the
  // choice, it serves the batch of the lowest tag first). By default a batch is kept until
  // next_done(), which evaluates every batch kept as one (side by side in
  // this process) and hands them back one by one, in the order submitted; an
  // evaluator with workers of its own overrides both and starts at once.
  virtual void submit(std::uint64_t tag, std::vector<Candidate> batch);
  // Waits for a submitted batch to be done; throws std::logic_error when none
  // is submitted.
  virtual DoneBatch next_done();
  // Forgets the batches submitted and not yet done (the run stops).
  virtual void abandon();

 private:
  std::vector<std::pair<std::uint64_t, std::vector<Candidate>>> kept_;
  std::deque<DoneBatch> done_;
};

// `results` in the order of the candidates' `ids`, matched by id; throws
// std::runtime_error unless there is exactly one result per candidate.
std::vector<Result> match_results(std::span<const IndividualId> ids, std::vector<Result> results);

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
