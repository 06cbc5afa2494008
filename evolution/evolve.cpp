#include "evolution/evolve.hpp"

#include <optional>
#include <stdexcept>
#include <utility>

#include "evolution/algorithm.hpp"

namespace springbok {

std::uint32_t last_generation(const EvolutionConfig& config) {
  const auto last = static_cast<std::uint32_t>(config.run.generations);
  const std::uint64_t cap = config.run.max_evaluations;
  if (cap == 0) return last;
  const auto islands = static_cast<std::uint64_t>(config.run.islands);
  const std::uint64_t first = islands * static_cast<std::uint64_t>(config.run.population);   // generation 0
  const std::uint64_t per = islands * offspring_count(config.algorithm, static_cast<std::size_t>(config.run.population));
  if (cap <= first || per == 0) return 0;
  return static_cast<std::uint32_t>(std::min<std::uint64_t>(last, (cap - first) / per));
}

EvolutionResult evolve(const EvolutionConfig& config, const GenomeSpace& space, Evaluator& evaluator,
                       GenerationObserver* observer, std::span<const Genome> seeds, const Checkpoint* from,
                       const std::function<bool()>& stop, const SplitRun& split) {
  Archipelago archipelago(config, space, evaluator, split.group, split.exchange);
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
  const std::uint32_t last = last_generation(config);
  bool stopped = false;
  while (archipelago.generation() < last) {
    if (stop && stop()) {
      archipelago.abandon();
      stopped = true;
      break;
    }
    std::optional<GenerationReport> report = archipelago.next_generation(last, stop);
    if (!report) {
      archipelago.abandon();
      stopped = true;
      break;
    }
    keep(std::move(*report));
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
