// The island model, driven generation by generation: every island breeds, all
// offspring are evaluated in one batch, every island selects its survivors,
// then migrants move when due. Pure and deterministic: the run depends only on
// the config, the seed and the evaluator's results, never on timing or on how
// the evaluator orders its answers.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evolution/config.hpp"
#include "evolution/evaluator.hpp"
#include "evolution/individual.hpp"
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

// Everything an archipelago holds between generations: with the config, enough
// to continue the run exactly as if it had not stopped (the random streams are
// keyed by seed, island, generation and individual, so they hold no state).
struct ArchipelagoState {
  std::vector<Island> islands;
  Individual champion;
  bool has_champion = false;
  std::uint32_t generation = 0;
  std::uint64_t evaluations = 0, invalid = 0;
};

class Archipelago {
 public:
  // The config, space and evaluator must outlive the archipelago.
  Archipelago(const EvolutionConfig& config, const GenomeSpace& space, Evaluator& evaluator);

  // Generation 0: random genomes, except that `seeds` (valid genomes, checked)
  // take the first places of island 0, then of island 1, and so on.
  GenerationReport initialize(std::span<const Genome> seeds = {});

  // One generation on every island; initialize() first.
  GenerationReport step();

  std::uint32_t generation() const { return generation_; }
  std::uint64_t evaluations() const { return evaluations_; }
  std::uint64_t evaluations_per_generation() const;
  const std::vector<Island>& islands() const { return islands_; }
  const Individual& champion() const { return champion_; }

  ArchipelagoState state() const;
  // Continues from a state taken from an archipelago of the same config;
  // throws std::invalid_argument when its islands do not fit the config.
  void restore(ArchipelagoState state);

 private:
  // evaluates every island's offspring as one batch and stores each result by id
  void evaluate(std::vector<std::vector<Individual>>& offspring, GenerationReport& report);
  void finish(GenerationReport& report, const std::vector<std::vector<Individual>>& offspring);

  const EvolutionConfig& config_;
  const GenomeSpace& space_;
  Evaluator& evaluator_;
  std::vector<Island> islands_;
  Individual champion_;
  bool has_champion_ = false;
  std::uint32_t generation_ = 0;
  std::uint64_t evaluations_ = 0, invalid_ = 0;
};

// A run stopped after a generation: the archipelago and every report so far
// (without their evaluations).
struct Checkpoint {
  ArchipelagoState archipelago;
  std::vector<GenerationReport> history;   // generation 0 first
};

struct EvolutionResult {
  std::vector<GenerationReport> history;   // generation 0 first, without their evaluations
  std::vector<MigrationRecord> migrations; // every generation's, in order
  Individual champion;
  std::vector<Island> islands;             // the final populations
  std::uint64_t evaluations = 0, invalid = 0;
  bool stopped = false;                    // ended early because `stop` said so
};

// What a run stopped at `checkpoint` has produced so far, as evolve() would
// have returned it then.
EvolutionResult result_so_far(Checkpoint checkpoint);

class GenerationObserver {
 public:
  virtual ~GenerationObserver() = default;
  virtual void on_generation(const GenerationReport& report, const Archipelago& archipelago) = 0;
};

// The whole run: generation 0, then up to generation config.run.generations,
// stopping early before a generation that would take the evaluations past
// config.run.max_evaluations. From a checkpoint, the run goes on from the
// checkpoint's generation (the observer sees only the new ones) and the
// result's history starts with the checkpoint's. `stop`, asked before each
// generation after the first, ends the run there when it returns true (a
// signal to stop, say): the generation in flight is finished, not lost.
EvolutionResult evolve(const EvolutionConfig& config, const GenomeSpace& space, Evaluator& evaluator,
                       GenerationObserver* observer = nullptr, std::span<const Genome> seeds = {},
                       const Checkpoint* from = nullptr, const std::function<bool()>& stop = {});

}  // namespace springbok
