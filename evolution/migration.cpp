#include "evolution/migration.hpp"

#include <algorithm>
#include <numeric>

#include "body/distributions.hpp"

namespace springbok {

namespace {

// draw indices of the migration stream: which key says what the draw is for
constexpr std::uint32_t kDestinationDraw = 0;
constexpr std::uint32_t kEmigrantDraw = 1;
constexpr std::uint32_t kReplacementDraw = 2;

// the worst resident (not an arrival of this migration); population.size() when none is left
std::size_t worst_resident(const std::vector<Individual>& population, const std::vector<bool>& arrived) {
  std::size_t w = population.size();
  for (std::size_t i = 0; i < population.size(); ++i)
    if (!arrived[i] && (w == population.size() || ranks_above(population[w], population[i]))) w = i;
  return w;
}

// a uniformly drawn resident; population.size() when none is left
std::size_t random_resident(const std::vector<bool>& arrived, Rng& rng) {
  std::vector<std::size_t> residents;
  for (std::size_t i = 0; i < arrived.size(); ++i)
    if (!arrived[i]) residents.push_back(i);
  if (residents.empty()) return arrived.size();
  return residents[static_cast<std::size_t>(uniform_below(rng, residents.size()))];
}

}  // namespace

std::vector<std::uint32_t> destinations(Topology topology, std::uint32_t from, std::uint32_t islands,
                                        std::uint64_t seed, std::uint32_t generation) {
  std::vector<std::uint32_t> to;
  if (islands < 2) return to;
  switch (topology) {
    case Topology::ring:
      to.push_back((from + 1) % islands);
      break;
    case Topology::fully_connected:
      for (std::uint32_t i = 0; i < islands; ++i)
        if (i != from) to.push_back(i);
      break;
    case Topology::random: {
      Rng rng({seed, from, generation, kDestinationDraw, Stream::migration});
      const auto other = static_cast<std::uint32_t>(uniform_below(rng, islands - 1));
      to.push_back(other < from ? other : other + 1);
      break;
    }
  }
  return to;
}

bool migrates_at(std::uint32_t generation, const MigrationConfig& config) {
  return config.every > 0 && generation > 0 && generation % static_cast<std::uint32_t>(config.every) == 0;
}

std::vector<std::uint32_t> sources(Topology topology, std::uint32_t to, std::uint32_t islands, std::uint64_t seed,
                                   std::uint32_t generation) {
  std::vector<std::uint32_t> from;
  for (std::uint32_t i = 0; i < islands; ++i) {
    const auto d = destinations(topology, i, islands, seed, generation);
    if (std::find(d.begin(), d.end(), to) != d.end()) from.push_back(i);
  }
  return from;
}

std::vector<Individual> choose_emigrants(const Island& island, const MigrationConfig& config,
                                         std::uint64_t seed, std::uint32_t generation) {
  const auto& population = island.population;   // sorted by rank
  const auto n = std::min<std::size_t>(static_cast<std::size_t>(config.migrants), population.size());
  if (config.emigrants == EmigrantPolicy::best)
    return {population.begin(), population.begin() + static_cast<std::ptrdiff_t>(n)};
  std::vector<std::size_t> order(population.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  Rng rng({seed, island.index, generation, kEmigrantDraw, Stream::migration});
  shuffle(order, rng);
  std::vector<Individual> chosen;
  for (std::size_t i = 0; i < n; ++i) chosen.push_back(population[order[i]]);
  return chosen;
}

std::vector<MigrationRecord> receive(Island& island, std::span<const Emigration> arrivals,
                                     const MigrationConfig& config, std::uint64_t seed, std::uint32_t generation) {
  std::vector<MigrationRecord> records;
  auto& population = island.population;
  std::vector<bool> arrived(population.size(), false);   // arrivals never replace each other
  Rng replace_rng({seed, island.index, generation, kReplacementDraw, Stream::migration});
  for (const Emigration& e : arrivals)
    for (const Individual& migrant : e.migrants) {
      const bool present = std::any_of(population.begin(), population.end(),
                                        [&](const Individual& m) { return m.id == migrant.id; });
      if (present) continue;
      const std::size_t slot = config.replace == ReplacementPolicy::random ? random_resident(arrived, replace_rng)
                                                                           : worst_resident(population, arrived);
      if (slot == population.size()) continue;   // every place already taken by an arrival
      if (config.replace == ReplacementPolicy::if_better && !ranks_above(migrant, population[slot])) continue;
      records.push_back({generation, e.from, island.index, migrant.id, migrant.fitness, population[slot].id});
      population[slot] = migrant;
      arrived[slot] = true;
    }
  sort_by_rank(population);
  return records;
}

std::vector<MigrationRecord> migrate(std::vector<Island>& islands, std::uint32_t generation,
                                     const MigrationConfig& config, std::uint64_t seed) {
  std::vector<MigrationRecord> records;
  if (!migrates_at(generation, config)) return records;
  const auto n = static_cast<std::uint32_t>(islands.size());
  // 1. every island's emigrants, before anyone arrives
  std::vector<std::vector<Individual>> emigrants(n);
  for (std::uint32_t i = 0; i < n; ++i) emigrants[i] = choose_emigrants(islands[i], config, seed, generation);
  // 2. arrivals, destination by destination, sources in island order
  for (std::uint32_t to = 0; to < n; ++to) {
    std::vector<Emigration> arrivals;
    for (const std::uint32_t from : sources(config.topology, to, n, seed, generation))
      arrivals.push_back({from, emigrants[from]});
    const auto moved = receive(islands[to], arrivals, config, seed, generation);
    records.insert(records.end(), moved.begin(), moved.end());
  }
  return records;
}

}  // namespace springbok
