#include "evolution/merge_groups.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace springbok {

namespace {

void check_islands(const EvolutionResult& r, IslandRange range, std::uint32_t group) {
  const auto wrong = [&] {
    return std::invalid_argument("group " + std::to_string(group) + " does not hold islands " +
                                 std::to_string(range.first) + " to " + std::to_string(range.end - 1));
  };
  if (r.islands.size() != range.size()) throw wrong();
  for (std::uint32_t k = 0; k < range.size(); ++k)
    if (r.islands[k].index != range.first + k) throw wrong();
  for (const GenerationReport& g : r.history)
    if (g.islands.size() != range.size()) throw wrong();
}

// whether a champion (id, fitness) ranks above another
bool ranks_above(IndividualId a_id, const Fitness& a, IndividualId b_id, const Fitness& b) {
  Individual x, y;
  x.id = a_id, x.fitness = a;
  y.id = b_id, y.fitness = b;
  return springbok::ranks_above(x, y);
}

}  // namespace

EvolutionResult merge_groups(std::vector<EvolutionResult> groups, std::uint32_t islands) {
  if (groups.empty()) throw std::invalid_argument("no group to merge");
  const auto count = static_cast<std::uint32_t>(groups.size());
  const std::size_t generations = groups[0].history.size();
  for (std::uint32_t g = 0; g < count; ++g) {
    check_islands(groups[g], islands_of({g, count}, islands), g);
    if (groups[g].history.size() != generations)
      throw std::invalid_argument("group " + std::to_string(g) + " has made " +
                                  std::to_string(groups[g].history.size()) + " generations, group 0 " +
                                  std::to_string(generations) + ": the jobs are not at the same point");
  }
  EvolutionResult merged;
  for (std::size_t k = 0; k < generations; ++k) {
    GenerationReport report;
    report.generation = groups[0].history[k].generation;
    bool has_champion = false;
    for (const EvolutionResult& group : groups) {
      const GenerationReport& part = group.history[k];
      if (part.generation != report.generation) throw std::invalid_argument("the groups' generations differ");
      report.islands.insert(report.islands.end(), part.islands.begin(), part.islands.end());
      report.migrations.insert(report.migrations.end(), part.migrations.begin(), part.migrations.end());
      report.evaluations_total += part.evaluations_total;
      report.invalid_total += part.invalid_total;
      if (!has_champion || ranks_above(part.champion_id, part.champion, report.champion_id, report.champion)) {
        report.champion_id = part.champion_id;
        report.champion = part.champion;
        has_champion = true;
      }
    }
    merged.migrations.insert(merged.migrations.end(), report.migrations.begin(), report.migrations.end());
    merged.history.push_back(std::move(report));
  }
  bool has_champion = false;
  for (EvolutionResult& group : groups) {
    merged.islands.insert(merged.islands.end(), group.islands.begin(), group.islands.end());
    merged.evaluations += group.evaluations;
    merged.invalid += group.invalid;
    merged.stopped = merged.stopped || group.stopped;
    if (!has_champion || ranks_above(group.champion, merged.champion)) {
      merged.champion = group.champion;
      has_champion = true;
    }
  }
  return merged;
}

}  // namespace springbok
