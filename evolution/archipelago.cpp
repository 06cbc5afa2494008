#include "evolution/archipelago.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "body/genome_space.hpp"
#include "evolution/algorithm.hpp"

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

// an island's batch at a generation, as the evaluator tags it: the evaluator
// serves the lowest tag first, so the islands behind catch up
std::uint64_t batch_tag(std::uint32_t island, std::uint32_t generation) {
  return (static_cast<std::uint64_t>(generation) << 32) | island;
}

IslandStats island_stats(const Island& island, const std::vector<EvaluationRecord>& evaluations,
                         const GenomeSpace& space) {
  const auto& population = island.population;
  IslandStats s;
  s.island = island.index;
  s.best_id = population.front().id;
  s.best = population.front().fitness;
  double sum = 0.0;
  std::size_t valid = 0;
  for (const auto& m : population)
    if (m.fitness.valid) sum += m.fitness.value, ++valid;
  if (valid > 0) s.mean = sum / static_cast<double>(valid);
  s.diversity = mean_pairwise_distance(population, space);
  s.evaluations = evaluations.size();
  s.invalid = static_cast<std::uint64_t>(std::count_if(
      evaluations.begin(), evaluations.end(), [](const EvaluationRecord& e) { return !e.individual.fitness.valid; }));
  return s;
}

}  // namespace

Archipelago::Archipelago(const EvolutionConfig& config, const GenomeSpace& space, Evaluator& evaluator,
                         IslandGroup group, MigrantExchange* exchange)
    : config_(config), space_(space), evaluator_(evaluator), group_(group), exchange_(exchange) {
  if (auto problem = validate(config))
    throw std::invalid_argument(problem->field + ": " + problem->problem);
  const auto n = static_cast<std::uint32_t>(config.run.islands);
  if (const std::string problem = check_group(group, n); !problem.empty()) throw std::invalid_argument(problem);
  if (group.count > 1 && !exchange) throw std::invalid_argument("a run split into groups needs a migrant exchange");
  range_ = islands_of(group, n);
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
  runs_.assign(n_islands, IslandRun{});
  unreported_.clear();
  last_ = 0;
  for (std::uint32_t i = 0; i < n_islands; ++i) runs_[i].island.index = i;
  for (std::uint32_t i = range_.first; i < range_.end; ++i) {
    std::vector<Individual> members = initial_population(i, population, space_, config_.run.seed);
    for (std::size_t m = 0; m < population; ++m)
      if (const std::size_t s = i * population + m; s < seeds.size()) members[m].genome = seeds[s];
    submit(i, 0, std::move(members));
  }
  return *wait_for(0);
}

std::optional<GenerationReport> Archipelago::next_generation(std::uint32_t last, const std::function<bool()>& stop) {
  if (runs_.empty()) throw std::logic_error("Archipelago::next_generation before initialize");
  if (last <= generation_ || last > kMaxGenerations)
    throw std::length_error("Archipelago::next_generation: no generation left to make up to " + std::to_string(last));
  last_ = last;
  return wait_for(generation_ + 1, stop);
}

Archipelago::Unreported& Archipelago::unreported(std::uint32_t generation) {
  Unreported& u = unreported_[generation];
  if (u.parts.empty()) {
    u.parts.resize(runs_.size());
    u.emigrants.resize(runs_.size());
  }
  return u;
}

void Archipelago::submit(std::uint32_t island, std::uint32_t generation, std::vector<Individual> offspring) {
  IslandRun& run = runs_[island];
  std::vector<Candidate> batch;
  batch.reserve(offspring.size());
  for (const Individual& ind : offspring) batch.push_back({ind.id, ind.genome});
  run.offspring = std::move(offspring);
  run.making = generation;
  run.phase = Phase::evaluating;
  evaluator_.submit(batch_tag(island, generation), std::move(batch));
}

void Archipelago::take(DoneBatch done) {
  const auto island = static_cast<std::uint32_t>(done.tag & 0xffffffffu);
  const auto generation = static_cast<std::uint32_t>(done.tag >> 32);
  if (!range_.contains(island) || runs_[island].phase != Phase::evaluating || runs_[island].making != generation)
    throw std::runtime_error("evaluator returned batch " + std::to_string(done.tag) + ", which is not in flight");
  IslandRun& run = runs_[island];
  std::vector<IndividualId> ids;
  for (const Individual& ind : run.offspring) ids.push_back(ind.id);
  const std::vector<Result> results = match_results(ids, std::move(done.results));

  IslandPart part;
  for (std::size_t k = 0; k < results.size(); ++k) {
    run.offspring[k].fitness = results[k].fitness;
    part.evaluations.push_back({run.offspring[k], results[k].worker, results[k].cost});
  }
  if (generation == 0) {
    run.island.population = std::move(run.offspring);
    sort_by_rank(run.island.population);
  } else {
    survive(run.island, std::move(run.offspring), config_.algorithm);
  }
  run.offspring = {};
  Unreported& u = unreported(generation);
  run.sources.clear();
  if (migrates_at(generation, config_.migration)) {
    u.emigrants[island] = choose_emigrants(run.island, config_.migration, config_.run.seed, generation);
    const auto n = static_cast<std::uint32_t>(runs_.size());
    run.sources = sources(config_.migration.topology, island, n, config_.run.seed, generation);
    std::vector<std::uint32_t> to_groups;   // the other jobs owed them, each once
    for (const std::uint32_t d : destinations(config_.migration.topology, island, n, config_.run.seed, generation))
      if (const std::uint32_t g = group_of(d, group_.count, n);
          !range_.contains(d) && std::find(to_groups.begin(), to_groups.end(), g) == to_groups.end())
        to_groups.push_back(g);
    for (const std::uint32_t g : to_groups) exchange_->post(island, generation, g, *u.emigrants[island]);
  }
  u.parts[island] = std::move(part);
  run.phase = Phase::survived;
}

const std::optional<std::vector<Individual>>& Archipelago::emigrants_of(std::uint32_t source,
                                                                        std::uint32_t generation) {
  auto& emigrants = unreported_.at(generation).emigrants[source];
  if (!emigrants && !range_.contains(source)) {
    emigrants = exchange_->fetch(source, generation);
    // asynchronous: what has not come by now is not waited for
    if (!emigrants && !exchange_->waits()) emigrants.emplace();
  }
  return emigrants;
}

bool Archipelago::owed_migrants_in(std::uint32_t island) {
  const IslandRun& run = runs_[island];
  return std::all_of(run.sources.begin(), run.sources.end(),
                     [&](std::uint32_t s) { return emigrants_of(s, run.making).has_value(); });
}

bool Archipelago::evaluating() const {
  for (std::uint32_t i = range_.first; i < range_.end; ++i)
    if (runs_[i].phase == Phase::evaluating) return true;
  return false;
}

void Archipelago::advance() {
  // finish: an island that survived takes the migrants it is owed, once all are in
  for (std::uint32_t i = range_.first; i < range_.end; ++i) {
    IslandRun& run = runs_[i];
    if (run.phase != Phase::survived || !owed_migrants_in(i)) continue;
    const std::uint32_t g = run.making;
    Unreported& u = unreported_.at(g);
    if (migrates_at(g, config_.migration)) {
      std::vector<Emigration> arrivals;
      for (const std::uint32_t s : run.sources) arrivals.push_back({s, *u.emigrants[s]});
      u.parts[i]->arrivals = receive(run.island, arrivals, config_.migration, config_.run.seed, g);
    }
    u.parts[i]->island = run.island;
    ++u.finished;
    run.finished = g;
    run.phase = Phase::idle;
  }
  // breed: the next generation of every idle island, within bounds
  for (std::uint32_t i = range_.first; i < range_.end; ++i) {
    IslandRun& run = runs_[i];
    const std::uint32_t g = run.finished + 1;
    if (run.phase != Phase::idle || g > last_ || g > generation_ + kLookAhead) continue;
    submit(i, g, make_offspring(run.island, g, config_.algorithm, space_, config_.run.seed));
  }
}

std::optional<GenerationReport> Archipelago::wait_for(std::uint32_t generation, const std::function<bool()>& stop) {
  for (;;) {
    advance();
    const auto u = unreported_.find(generation);
    if (u != unreported_.end() && u->second.finished == range_.size()) return report(generation);
    if (evaluating())
      take(evaluator_.next_done());
    else if (exchange_ && stop && stop())
      return std::nullopt;   // waiting for another job that may not come back soon
    else if (exchange_)
      exchange_->idle();     // every island waits for migrants from another job
    else
      throw std::logic_error("Archipelago: islands wait for migrants no one sends");
  }
}

GenerationReport Archipelago::report(std::uint32_t generation) {
  Unreported u = std::move(unreported_.at(generation));
  unreported_.erase(generation);
  GenerationReport report;
  report.generation = generation;
  islands_.clear();
  for (std::uint32_t i = range_.first; i < range_.end; ++i) {
    auto& part = u.parts[i];
    for (const EvaluationRecord& e : part->evaluations) {
      ++evaluations_;
      if (!e.individual.fitness.valid) ++invalid_;
      if (!has_champion_ || ranks_above(e.individual, champion_)) {
        champion_ = e.individual;
        has_champion_ = true;
      }
    }
    report.islands.push_back(island_stats(part->island, part->evaluations, space_));
    report.evaluations.insert(report.evaluations.end(), std::make_move_iterator(part->evaluations.begin()),
                              std::make_move_iterator(part->evaluations.end()));
    report.migrations.insert(report.migrations.end(), part->arrivals.begin(), part->arrivals.end());
    islands_.push_back(std::move(part->island));
  }
  generation_ = generation;
  report.evaluations_total = evaluations_;
  report.invalid_total = invalid_;
  report.champion_id = champion_.id;
  report.champion = champion_.fitness;
  return report;
}

Archipelago::IslandRun Archipelago::island_at(const Island& island, std::uint32_t generation) {
  IslandRun run;
  run.island = island;
  run.finished = generation;
  return run;
}

void Archipelago::abandon() {
  evaluator_.abandon();
  unreported_.clear();
  for (std::uint32_t i = range_.first; i < range_.end; ++i) runs_[i] = island_at(islands_[i - range_.first], generation_);
}

ArchipelagoState Archipelago::state() const {
  return {islands_, champion_, has_champion_, generation_, evaluations_, invalid_};
}

void Archipelago::restore(ArchipelagoState state) {
  if (state.islands.size() != range_.size())
    throw std::invalid_argument("the state has " + std::to_string(state.islands.size()) + " islands, the " +
                                (range_.size() == static_cast<std::uint32_t>(config_.run.islands) ? "config " : "group ") +
                                std::to_string(range_.size()));
  for (std::size_t k = 0; k < state.islands.size(); ++k) {
    const Island& island = state.islands[k];
    if (island.index != range_.first + k || island.population.empty())
      throw std::invalid_argument("island " + std::to_string(range_.first + k) + " of the state is malformed");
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
  unreported_.clear();
  runs_.assign(static_cast<std::size_t>(config_.run.islands), IslandRun{});
  for (std::uint32_t i = 0; i < runs_.size(); ++i) runs_[i].island.index = i;
  for (const Island& island : islands_) runs_[island.index] = island_at(island, generation_);
}

}  // namespace springbok
