#include "evolution/archipelago.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "evolution/algorithm.hpp"
#include "evolution/genome_space.hpp"

namespace springbok {

namespace {

double mean_pairwise_distance(const std::vector<Individual>& population, const GenomeSpace& space) {
  double sum = 0.0;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < population.size(); ++i)
    for (std::size_t j = i + 1; j < population.size(); ++j, ++pairs)
      sum += space.distance(population[i].genome, population[j].genome);
  return pairs == 0 ? 0.0 : sum / static_cast<double>(pairs);
}

}  // namespace

Archipelago::Archipelago(const EvolutionConfig& config, const GenomeSpace& space, Evaluator& evaluator)
    : config_(config), space_(space), evaluator_(evaluator) {
  if (auto problem = validate(config))
    throw std::invalid_argument(problem->field + ": " + problem->problem);
}

std::uint64_t Archipelago::evaluations_per_generation() const {
  return static_cast<std::uint64_t>(config_.run.islands) *
         offspring_count(config_.algorithm, static_cast<std::size_t>(config_.run.population));
}

GenerationReport Archipelago::initialize(std::span<const Genome> seeds) {
  const auto n_islands = static_cast<std::uint32_t>(config_.run.islands);
  const auto population = static_cast<std::size_t>(config_.run.population);
  if (seeds.size() > n_islands * population)
    throw std::invalid_argument("more seed genomes (" + std::to_string(seeds.size()) + ") than places (" +
                                std::to_string(n_islands * population) + ")");
  for (std::size_t s = 0; s < seeds.size(); ++s)
    if (auto problem = space_.check(seeds[s]); !problem.empty())
      throw std::invalid_argument("seed genome " + std::to_string(s) + ": " + problem);

  // generation 0 is the islands' "offspring": every member is new
  std::vector<std::vector<Individual>> members(n_islands);
  for (std::uint32_t i = 0; i < n_islands; ++i) {
    members[i] = initial_population(i, population, space_, config_.run.seed);
    for (std::size_t m = 0; m < population; ++m)
      if (const std::size_t s = i * population + m; s < seeds.size()) members[i][m].genome = seeds[s];
  }
  GenerationReport report;
  evaluate(members, report);
  islands_.assign(n_islands, Island{});
  for (std::uint32_t i = 0; i < n_islands; ++i) {
    islands_[i].index = i;
    islands_[i].population = members[i];
    sort_by_rank(islands_[i].population);
  }
  generation_ = 0;
  finish(report, members);
  return report;
}

GenerationReport Archipelago::step() {
  if (islands_.empty()) throw std::logic_error("Archipelago::step before initialize");
  if (generation_ >= kMaxGenerations) throw std::length_error("too many generations for the id space");
  ++generation_;
  GenerationReport report;

  // 1. every island breeds
  std::vector<std::vector<Individual>> offspring(islands_.size());
  for (std::size_t i = 0; i < islands_.size(); ++i)
    offspring[i] = make_offspring(islands_[i], generation_, config_.algorithm, space_, config_.run.seed);

  // 2. one evaluation batch for all islands
  evaluate(offspring, report);

  // 3. survival; the offspring are kept (copied) for the report's counts
  for (std::size_t i = 0; i < islands_.size(); ++i) survive(islands_[i], offspring[i], config_.algorithm);

  // 4. migration
  report.migrations = migrate(islands_, generation_, config_.migration, config_.run.seed);

  finish(report, offspring);
  return report;
}

void Archipelago::evaluate(std::vector<std::vector<Individual>>& offspring, GenerationReport& report) {
  std::vector<Candidate> batch;
  std::unordered_map<IndividualId, Individual*> by_id;
  for (auto& island : offspring)
    for (auto& ind : island) {
      batch.push_back({ind.id, ind.genome});
      by_id.emplace(ind.id, &ind);
    }
  const std::vector<Result> results = evaluator_.evaluate(batch);

  // reassemble by id: exactly one result per candidate
  if (results.size() != batch.size())
    throw std::runtime_error("evaluator returned " + std::to_string(results.size()) + " results for " +
                             std::to_string(batch.size()) + " candidates");
  std::unordered_map<IndividualId, const Result*> answered;
  for (const Result& r : results) {
    const auto it = by_id.find(r.id);
    if (it == by_id.end()) throw std::runtime_error("evaluator returned unknown id " + id_name(r.id));
    if (!answered.emplace(r.id, &r).second)
      throw std::runtime_error("evaluator returned id " + id_name(r.id) + " twice");
    it->second->fitness = r.fitness;
  }

  // in batch order, which is id order: island, then index
  for (const auto& island : offspring)
    for (const auto& ind : island) {
      ++evaluations_;
      if (!ind.fitness.valid) ++invalid_;
      if (!has_champion_ || ranks_above(ind, champion_)) {
        champion_ = ind;
        has_champion_ = true;
      }
      const Result& r = *answered.at(ind.id);
      report.evaluations.push_back({ind, r.worker, r.cost});
    }
}

void Archipelago::finish(GenerationReport& report, const std::vector<std::vector<Individual>>& offspring) {
  report.generation = generation_;
  for (std::size_t i = 0; i < islands_.size(); ++i) {
    const auto& population = islands_[i].population;
    IslandStats s;
    s.island = islands_[i].index;
    s.best_id = population.front().id;
    s.best = population.front().fitness;
    double sum = 0.0;
    std::size_t valid = 0;
    for (const auto& m : population)
      if (m.fitness.valid) sum += m.fitness.value, ++valid;
    if (valid > 0) s.mean = sum / static_cast<double>(valid);
    s.diversity = mean_pairwise_distance(population, space_);
    s.evaluations = offspring[i].size();
    s.invalid = static_cast<std::uint64_t>(std::count_if(
        offspring[i].begin(), offspring[i].end(), [](const Individual& ind) { return !ind.fitness.valid; }));
    report.islands.push_back(s);
  }
  report.evaluations_total = evaluations_;
  report.invalid_total = invalid_;
  report.champion_id = champion_.id;
  report.champion = champion_.fitness;
}

ArchipelagoState Archipelago::state() const {
  return {islands_, champion_, has_champion_, generation_, evaluations_, invalid_};
}

void Archipelago::restore(ArchipelagoState state) {
  if (state.islands.size() != static_cast<std::size_t>(config_.run.islands))
    throw std::invalid_argument("the state has " + std::to_string(state.islands.size()) +
                                " islands, the config " + std::to_string(config_.run.islands));
  for (std::size_t i = 0; i < state.islands.size(); ++i) {
    const Island& island = state.islands[i];
    if (island.index != i || island.population.empty())
      throw std::invalid_argument("island " + std::to_string(i) + " of the state is malformed");
    for (const Individual& ind : island.population)
      if (auto problem = space_.check(ind.genome); !problem.empty())
        throw std::invalid_argument("individual " + id_name(ind.id) + " of the state: " + problem);
  }
  if (!state.has_champion || state.generation > kMaxGenerations)
    throw std::invalid_argument("the state has no champion or a generation out of range");
  islands_ = std::move(state.islands);
  champion_ = std::move(state.champion);
  has_champion_ = true;
  generation_ = state.generation;
  evaluations_ = state.evaluations;
  invalid_ = state.invalid;
}

EvolutionResult evolve(const EvolutionConfig& config, const GenomeSpace& space, Evaluator& evaluator,
                       GenerationObserver* observer, std::span<const Genome> seeds, const Checkpoint* from,
                       const std::function<bool()>& stop) {
  Archipelago archipelago(config, space, evaluator);
  std::vector<GenerationReport> history;
  // the observers see a generation's evaluations; the history does not hoard them
  const auto keep = [&](GenerationReport report) {
    if (observer) observer->on_generation(report, archipelago);
    report.evaluations = {};
    history.push_back(std::move(report));
  };
  if (from) {
    if (from->history.empty() || from->history.back().generation != from->archipelago.generation)
      throw std::invalid_argument("the checkpoint's history does not end at its generation");
    archipelago.restore(from->archipelago);
    history = from->history;
  } else {
    keep(archipelago.initialize(seeds));
  }
  const std::uint64_t cap = config.run.max_evaluations;
  bool stopped = false;
  while (archipelago.generation() < static_cast<std::uint32_t>(config.run.generations)) {
    if (cap > 0 && archipelago.evaluations() + archipelago.evaluations_per_generation() > cap) break;
    if (stop && stop()) {
      stopped = true;
      break;
    }
    keep(archipelago.step());
  }
  EvolutionResult result = result_so_far({archipelago.state(), std::move(history)});
  result.stopped = stopped;
  return result;
}

EvolutionResult result_so_far(Checkpoint checkpoint) {
  if (checkpoint.history.empty()) throw std::invalid_argument("the checkpoint has no generation");
  EvolutionResult result;
  result.invalid = checkpoint.history.back().invalid_total;
  result.history = std::move(checkpoint.history);
  for (const GenerationReport& g : result.history)
    result.migrations.insert(result.migrations.end(), g.migrations.begin(), g.migrations.end());
  result.champion = std::move(checkpoint.archipelago.champion);
  result.islands = std::move(checkpoint.archipelago.islands);
  result.evaluations = checkpoint.archipelago.evaluations;
  return result;
}

}  // namespace springbok
