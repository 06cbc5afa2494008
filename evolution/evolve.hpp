// A whole run of the island model: generation 0 (or a checkpoint), then
// generation after generation until the last, each report handed to an
// observer as it comes.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "evolution/archipelago.hpp"

namespace springbok {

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

// The run's last generation: config.run.generations, or the last one that
// keeps the evaluations within config.run.max_evaluations (never before 0).
std::uint32_t last_generation(const EvolutionConfig& config);

class GenerationObserver {
 public:
  virtual ~GenerationObserver() = default;
  // `archipelago` as of `report`'s generation
  virtual void on_generation(const GenerationReport& report, const Archipelago& archipelago) = 0;
};

// One job's share of a run split over several (evolution/migrant_exchange.hpp).
struct SplitRun {
  IslandGroup group;
  MigrantExchange* exchange = nullptr;   // needed for more than one group
};

// The whole run (or `split`'s group of it): generation 0, then up to last_generation(config). From a
// checkpoint, the run goes on from the checkpoint's generation (the observer
// sees only the new ones) and the result's history starts with the
// checkpoint's. `stop`, asked after each report but the last (and while the
// job waits for another's migrants), ends the run at the last report when it
// returns true (a signal to stop, say): the generation in flight when it was
// raised is the one just reported, and what islands made past it is dropped.
EvolutionResult evolve(const EvolutionConfig& config, const GenomeSpace& space, Evaluator& evaluator,
                       GenerationObserver* observer = nullptr, std::span<const Genome> seeds = {},
                       const Checkpoint* from = nullptr, const std::function<bool()>& stop = {},
                       const SplitRun& split = {});

}  // namespace springbok
