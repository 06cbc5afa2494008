// The island model. Each island breeds its next generation as soon as its own
// evaluations and the migrants it is owed are in, so the evaluator always has
// work while any island has; generation g is reported once every island has
// made it. A run split over several jobs evolves one group of the islands
// here, the migrants to and from the others' going through a MigrantExchange
// (evolution/migrant_exchange.hpp); its reports and state are its group's. Pure and deterministic: the run depends only on the config, the
// seed and the evaluator's results, never on timing, on how the evaluator
// orders its answers, nor on how far islands run ahead of each other.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "body/evaluator.hpp"
#include "evolution/config.hpp"
#include "evolution/individual.hpp"
#include "evolution/migrant_exchange.hpp"
#include "evolution/migration.hpp"

namespace springbok {

class GenomeSpace;

struct IslandStats {
  std::uint32_t island = 0;
  IndividualId best_id = 0;
  Fitness best;                   // of the population after survival and migration
  std::optional<double> mean;     // mean fitness of the valid members; none when none is valid
  double diversity = 0.0;         // mean pairwise genome distance of the members [0, 1]
  std::uint64_t evaluations = 0;  // made this generation
  std::uint64_t invalid = 0;      // of those, invalid
};

// One evaluation as it was made: the individual (id, parents, genome, the
// fitness or the cause of its invalidity), the worker that ran it and its cost.
struct EvaluationRecord {
  Individual individual;
  std::uint32_t worker = 0;   // the rank that simulated it; 0 for this process
  EvaluationCost cost;
};

struct GenerationReport {
  std::uint32_t generation = 0;
  std::vector<IslandStats> islands;
  // this generation's, in id order: given to the observers, not kept in a
  // run's history (a run file's evaluation table holds them)
  std::vector<EvaluationRecord> evaluations;
  std::vector<MigrationRecord> migrations;    // made at the end of this generation
  std::uint64_t evaluations_total = 0;        // since the start, this generation included
  std::uint64_t invalid_total = 0;
  IndividualId champion_id = 0;               // best individual evaluated so far
  Fitness champion;
};

// Everything an archipelago holds at a reported generation: with the config,
// enough to continue the run exactly as if it had not stopped (the random
// streams are keyed by seed, island, generation and individual, so they hold
// no state).
struct ArchipelagoState {
  std::vector<Island> islands;
  Individual champion;
  bool has_champion = false;
  std::uint32_t generation = 0;
  std::uint64_t evaluations = 0, invalid = 0;
};

class Archipelago {
 public:
  // How many generations an island may run ahead of the last report: enough
  // to keep the evaluator busy while the slowest island finishes, few enough
  // to bound what the islands ahead hold.
  static constexpr std::uint32_t kLookAhead = 8;

  // The config, space, evaluator and exchange must outlive the archipelago;
  // a group of more than one needs an exchange.
  Archipelago(const EvolutionConfig& config, const GenomeSpace& space, Evaluator& evaluator,
              IslandGroup group = {}, MigrantExchange* exchange = nullptr);

  // Generation 0, reported: random genomes, except that `seeds` (valid
  // genomes, checked) take the first places of island 0, then of island 1,
  // and so on.
  GenerationReport initialize(std::span<const Genome> seeds = {});

  // The next generation's report, once every island has made it; meanwhile
  // the islands breed on up to generation `last` (and kLookAhead past the
  // report). nullopt when `stop` returned true while every island waited for
  // another job's migrants (then abandon()). initialize() or restore() first.
  std::optional<GenerationReport> next_generation(std::uint32_t last, const std::function<bool()>& stop = {});
  // The next generation with the islands in step: none runs ahead.
  GenerationReport step() { return *next_generation(generation_ + 1); }
  // Drops what the islands made past the last report (a run that stops there).
  void abandon();

  // All as of the last report; islands() are the group's.
  std::uint32_t generation() const { return generation_; }
  std::uint64_t evaluations() const { return evaluations_; }
  const std::vector<Island>& islands() const { return islands_; }
  const Individual& champion() const { return champion_; }
  ArchipelagoState state() const;
  // Continues from a state taken from an archipelago of the same config;
  // throws std::invalid_argument when its islands do not fit the config.
  void restore(ArchipelagoState state);

 private:
  enum class Phase { idle, evaluating, survived };   // survived: waiting for the migrants it is owed
  // One island as it runs ahead of the reports.
  struct IslandRun {
    Island island;                       // as of generation `finished`
    std::uint32_t finished = 0;
    std::uint32_t making = 0;            // the generation of `offspring`
    std::vector<Individual> offspring;
    std::vector<std::uint32_t> sources;  // the islands that send to it at `making`, when it migrates
    Phase phase = Phase::idle;
  };
  // What one island made at a generation, for that generation's report.
  struct IslandPart {
    std::vector<EvaluationRecord> evaluations;   // in id order
    std::vector<MigrationRecord> arrivals;
    Island island;                               // after survival and arrivals
  };
  struct Unreported {
    std::vector<std::optional<IslandPart>> parts;                    // by island
    std::vector<std::optional<std::vector<Individual>>> emigrants;   // by island, at a migration
    std::size_t finished = 0;
  };

  static IslandRun island_at(const Island& island, std::uint32_t generation);   // idle, as of `generation`
  Unreported& unreported(std::uint32_t generation);
  void submit(std::uint32_t island, std::uint32_t generation, std::vector<Individual> offspring);
  void take(DoneBatch done);          // an island's evaluations in: it survives
  // the emigrants of `source` at `generation`, fetched from the exchange for another job's island
  const std::optional<std::vector<Individual>>& emigrants_of(std::uint32_t source, std::uint32_t generation);
  bool owed_migrants_in(std::uint32_t island);
  bool evaluating() const;
  void advance();                     // islands finish and breed as far as they may
  std::optional<GenerationReport> wait_for(std::uint32_t generation, const std::function<bool()>& stop = {});
  GenerationReport report(std::uint32_t generation);

  const EvolutionConfig& config_;
  const GenomeSpace& space_;
  Evaluator& evaluator_;
  IslandGroup group_;
  IslandRange range_;
  MigrantExchange* exchange_;
  std::vector<IslandRun> runs_;            // by island; the group's only are used
  std::map<std::uint32_t, Unreported> unreported_;
  std::uint32_t last_ = 0;            // islands breed up to this generation
  // as of the last report
  std::vector<Island> islands_;            // the group's, first to last
  Individual champion_;
  bool has_champion_ = false;
  std::uint32_t generation_ = 0;
  std::uint64_t evaluations_ = 0, invalid_ = 0;
};

}  // namespace springbok
