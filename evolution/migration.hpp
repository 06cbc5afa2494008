// Migration between islands: every `every` generations each island sends
// copies of some members along the topology; each arrival replaces a member of
// the destination by the replacement policy. As in pagmo, an island's
// emigrants are chosen when it has survived, before any migrant arrives, and
// an island takes its arrivals in the order of their sources: so islands that
// advance on their own (evolution/archipelago.hpp) migrate exactly as if they
// moved in step. Every move is recorded.
#pragma once

#include <cstdint>
#include <span>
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

// Whether migrants move at the end of `generation`: a multiple of `every`,
// never generation 0.
bool migrates_at(std::uint32_t generation, const MigrationConfig& config);

// The islands that send to `to` at `generation`, in island order.
std::vector<std::uint32_t> sources(Topology topology, std::uint32_t to, std::uint32_t islands, std::uint64_t seed,
                                   std::uint32_t generation);

// What `island` sends each of its destinations at `generation`.
std::vector<Individual> choose_emigrants(const Island& island, const MigrationConfig& config, std::uint64_t seed,
                                         std::uint32_t generation);

// One source's emigrants.
struct Emigration {
  std::uint32_t from = 0;
  std::vector<Individual> migrants;
};

// The arrivals into `island` at `generation`, sources in island order; returns
// the moves made. Arrivals replace residents only, never each other, so k
// migrants replace the k worst residents under `worst`. A migrant whose id
// the island already holds is not taken (it would only duplicate itself), and
// one refused by if_better is not recorded. The population stays sorted by rank.
std::vector<MigrationRecord> receive(Island& island, std::span<const Emigration> arrivals,
                                     const MigrationConfig& config, std::uint64_t seed, std::uint32_t generation);

// Migrates every island when migrates_at(generation); returns the moves
// made, destination by destination.
std::vector<MigrationRecord> migrate(std::vector<Island>& islands, std::uint32_t generation,
                                     const MigrationConfig& config, std::uint64_t seed);

}  // namespace springbok
