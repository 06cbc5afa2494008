// Migration follows its topology and policies, and records every move.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "evolution/migration.hpp"

namespace springbok {
namespace {

Individual member(std::uint32_t island, std::uint32_t index, double fitness) {
  Individual m;
  m.id = make_id(island, 0, index);
  m.fitness.valid = true;
  m.fitness.value = fitness;
  return m;
}

// island i holds fitnesses 10 i + (4, 3, 2, 1, 0), sorted
std::vector<Island> islands(std::uint32_t n) {
  std::vector<Island> out(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    out[i].index = i;
    for (std::uint32_t k = 0; k < 5; ++k) out[i].population.push_back(member(i, k, 10.0 * i + 4 - k));
  }
  return out;
}

bool holds(const Island& island, IndividualId id) {
  return std::any_of(island.population.begin(), island.population.end(), [&](const Individual& m) { return m.id == id; });
}

TEST(Topology, RingFullyConnectedAndRandom) {
  EXPECT_EQ(destinations(Topology::ring, 2, 4, 1, 5), (std::vector<std::uint32_t>{3}));
  EXPECT_EQ(destinations(Topology::ring, 3, 4, 1, 5), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(destinations(Topology::fully_connected, 1, 4, 1, 5), (std::vector<std::uint32_t>{0, 2, 3}));
  EXPECT_TRUE(destinations(Topology::ring, 0, 1, 1, 5).empty());
  std::map<std::uint32_t, int> seen;
  for (std::uint32_t g = 0; g < 3000; ++g) {
    const auto to = destinations(Topology::random, 1, 4, 9, g);
    ASSERT_EQ(to.size(), 1u);
    ASSERT_NE(to[0], 1u);
    ASSERT_EQ(to, destinations(Topology::random, 1, 4, 9, g));   // deterministic
    ++seen[to[0]];
  }
  ASSERT_EQ(seen.size(), 3u);
  for (const auto& [to, count] : seen) EXPECT_NEAR(count / 3000.0, 1.0 / 3.0, 0.04) << to;
}

TEST(Migration, RingBestReplacesWorst) {
  auto arch = islands(3);
  const MigrationConfig config{5, 2, Topology::ring, EmigrantPolicy::best, ReplacementPolicy::worst};
  EXPECT_TRUE(migrate(arch, 4, config, 1).empty());   // not due
  const auto records = migrate(arch, 10, config, 1);
  ASSERT_EQ(records.size(), 6u);
  // island 0 -> 1: its two best (fitness 4, 3) replace island 1's two worst (10, 11)
  for (const auto& r : records) {
    EXPECT_EQ(r.to, (r.from + 1) % 3);
    EXPECT_EQ(r.generation, 10u);
    EXPECT_TRUE(holds(arch[r.to], r.id));
    EXPECT_FALSE(holds(arch[r.to], r.replaced));
    EXPECT_TRUE(holds(arch[r.from], r.id)) << "a migrant is a copy";
  }
  EXPECT_EQ(records[0].id, make_id(2, 0, 0));   // destinations in order: island 0 first, from island 2
  EXPECT_EQ(records[0].fitness.value, 24.0);
  EXPECT_EQ(records[0].replaced, make_id(0, 0, 4));
  EXPECT_EQ(records[2].from, 0u);
  EXPECT_EQ(records[2].to, 1u);
  EXPECT_EQ(records[2].id, make_id(0, 0, 0));
  EXPECT_EQ(records[2].replaced, make_id(1, 0, 4));
  EXPECT_EQ(records[3].replaced, make_id(1, 0, 3));
  for (const auto& island : arch) {
    EXPECT_EQ(island.population.size(), 5u);
    EXPECT_TRUE(std::is_sorted(island.population.begin(), island.population.end(), ranks_above));
  }
}

TEST(Migration, IfBetterRefusesWorseMigrants) {
  auto arch = islands(2);
  const MigrationConfig config{1, 1, Topology::ring, EmigrantPolicy::best, ReplacementPolicy::if_better};
  const auto records = migrate(arch, 3, config, 1);
  // island 1's best (14) beats island 0's worst (0); island 0's best (4) does not beat island 1's worst (10)
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].from, 1u);
  EXPECT_EQ(records[0].to, 0u);
  EXPECT_EQ(records[0].replaced, make_id(0, 0, 4));
  EXPECT_FALSE(holds(arch[1], make_id(0, 0, 0)));
}

TEST(Migration, FullyConnectedRandomEmigrantsAndRandomReplacement) {
  auto arch = islands(4);
  const MigrationConfig config{2, 1, Topology::fully_connected, EmigrantPolicy::random, ReplacementPolicy::random};
  const auto before = arch;
  const auto records = migrate(arch, 2, config, 7);
  std::map<std::uint32_t, int> arrivals;
  std::set<std::pair<std::uint32_t, std::uint32_t>> links;
  for (const auto& r : records) {
    ++arrivals[r.to];
    links.insert({r.from, r.to});
    EXPECT_TRUE(holds(before[r.from], r.id));
    EXPECT_EQ(split_id(r.id).island, r.from);
  }
  EXPECT_EQ(records.size(), 12u);   // 4 islands x 3 destinations x 1 migrant
  EXPECT_EQ(links.size(), 12u);
  for (const auto& [to, n] : arrivals) EXPECT_EQ(n, 3);
  // each source sends the same (randomly chosen) emigrant to every destination
  std::map<std::uint32_t, std::set<IndividualId>> sent;
  for (const auto& r : records) sent[r.from].insert(r.id);
  for (const auto& [from, ids] : sent) EXPECT_EQ(ids.size(), 1u);
  // and the run is reproducible
  auto again = before;
  const auto records2 = migrate(again, 2, config, 7);
  ASSERT_EQ(records2.size(), records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i].id, records2[i].id);
    EXPECT_EQ(records[i].replaced, records2[i].replaced);
  }
}

TEST(Migration, RandomEmigrantsAreNotAlwaysTheBest) {
  std::set<IndividualId> chosen;
  for (std::uint32_t g = 1; g <= 50; ++g) {
    auto arch = islands(2);
    const auto records = migrate(arch, g, {1, 1, Topology::ring, EmigrantPolicy::random, ReplacementPolicy::worst}, 3);
    for (const auto& r : records)
      if (r.from == 0) chosen.insert(r.id);
  }
  EXPECT_EQ(chosen.size(), 5u);
}

TEST(Migration, AMigrantAlreadyThereIsNotSentAgain) {
  auto arch = islands(2);
  arch[1].population[4] = arch[0].population[0];   // island 1 already holds island 0's best
  sort_by_rank(arch[1].population);
  const IndividualId best = arch[0].population[0].id;
  const auto records = migrate(arch, 1, {1, 1, Topology::ring, EmigrantPolicy::best, ReplacementPolicy::worst}, 1);
  // island 1's best still goes to island 0; island 0's does not go where it already is
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].from, 1u);
  EXPECT_EQ(records[0].to, 0u);
  EXPECT_EQ(std::count_if(arch[1].population.begin(), arch[1].population.end(),
                          [&](const Individual& m) { return m.id == best; }),
            1);
}

}  // namespace
}  // namespace springbok
