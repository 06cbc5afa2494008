// Migration between islands: every `every` generations each island sends
// copies of some members along the topology; each arrival replaces a member of
// the destination by the replacement policy. As in pagmo, emigrants are chosen
// from every island before any arrives, so the order in which islands are
// visited does not matter. Every move is recorded.
#pragma once

#include <cstdint>
#include <vector>

#include "evolution/individual.hpp"

namespace springbok {

enum class Topology {
  ring,             // island i sends to i + 1 (mod n)
  fully_connected,  // to every other island
  random,           // to one other island, drawn afresh at every migration
};

enum class EmigrantPolicy {
  best,     // the best members
  random,   // members drawn uniformly, without replacement
};

enum class ReplacementPolicy {
  worst,      // an arrival replaces the destination's worst member
  random,     // a uniformly drawn member
  if_better,  // the worst member, but only if the arrival ranks above it
};

struct MigrationConfig {
  int every = 5;        // generations between migrations; 0: never
  int migrants = 1;     // emigrants per island per destination
  Topology topology = Topology::ring;
  EmigrantPolicy emigrants = EmigrantPolicy::best;
  ReplacementPolicy replace = ReplacementPolicy::worst;
};

struct MigrationRecord {
  std::uint32_t generation = 0;
  std::uint32_t from = 0, to = 0;
  IndividualId id = 0;          // the migrant
  Fitness fitness;              // the migrant's
  IndividualId replaced = 0;    // the member it replaced
};

// The islands `from` sends to at `generation` (empty with a single island).
std::vector<std::uint32_t> destinations(Topology topology, std::uint32_t from, std::uint32_t islands,
                                        std::uint64_t seed, std::uint32_t generation);

// Migrates when generation is a multiple of config.every; returns the moves
// made. Arrivals replace residents only, never each other, so k migrants
// replace the k worst residents under `worst`. A migrant whose id the
// destination already holds is not sent (it would only duplicate itself), and
// one refused by if_better is not recorded. Populations stay sorted by rank.
std::vector<MigrationRecord> migrate(std::vector<Island>& islands, std::uint32_t generation,
                                     const MigrationConfig& config, std::uint64_t seed);

}  // namespace springbok
