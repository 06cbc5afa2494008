#include "body/evaluator.hpp"

#include <exception>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "body/genome_space.hpp"

namespace springbok {

namespace {

std::runtime_error unknown_id(IndividualId id) {
  return std::runtime_error("evaluator returned unknown id " + id_name(id));
}

}  // namespace

void Evaluator::submit(std::uint64_t tag, std::vector<Candidate> batch) {
  kept_.emplace_back(tag, std::move(batch));
}

DoneBatch Evaluator::next_done() {
  if (done_.empty()) {
    if (kept_.empty()) throw std::logic_error("Evaluator::next_done with no batch submitted");
    std::vector<Candidate> all;
    std::unordered_map<IndividualId, std::size_t> batch_of;
    for (std::size_t b = 0; b < kept_.size(); ++b)
      for (Candidate& c : kept_[b].second) {
        batch_of.emplace(c.id, b);
        all.push_back(std::move(c));
      }
    std::vector<DoneBatch> done(kept_.size());
    for (std::size_t b = 0; b < kept_.size(); ++b) done[b].tag = kept_[b].first;
    kept_.clear();
    for (Result& r : evaluate(all)) {
      const auto b = batch_of.find(r.id);
      if (b == batch_of.end()) throw unknown_id(r.id);
      done[b->second].results.push_back(std::move(r));
    }
    done_.assign(std::make_move_iterator(done.begin()), std::make_move_iterator(done.end()));
  }
  DoneBatch next = std::move(done_.front());
  done_.pop_front();
  return next;
}

void Evaluator::abandon() {
  kept_.clear();
  done_.clear();
}

std::vector<Result> match_results(std::span<const IndividualId> ids, std::vector<Result> results) {
  if (results.size() != ids.size())
    throw std::runtime_error("evaluator returned " + std::to_string(results.size()) + " results for " +
                             std::to_string(ids.size()) + " candidates");
  std::unordered_map<IndividualId, std::size_t> index_of;
  for (std::size_t i = 0; i < ids.size(); ++i) index_of.emplace(ids[i], i);
  std::vector<Result> ordered(ids.size());
  std::vector<bool> answered(ids.size(), false);
  for (Result& r : results) {
    const auto it = index_of.find(r.id);
    if (it == index_of.end()) throw unknown_id(r.id);
    if (answered[it->second]) throw std::runtime_error("evaluator returned id " + id_name(r.id) + " twice");
    answered[it->second] = true;
    ordered[it->second] = std::move(r);
  }
  return ordered;
}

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
