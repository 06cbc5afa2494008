// The id every evaluated genome carries: where and when the GA made it. The
// evaluators match results to candidates by it and name candidates by it in
// their errors; the GA's individuals keep it for life (evolution/individual.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace springbok {

// (island, generation, index) packed as 16 | 24 | 24 bits: the id says where
// and when an individual was made, the same in every run of the same config
// and seed. A migrant keeps its id: it is the same individual.
using IndividualId = std::uint64_t;

constexpr std::uint32_t kMaxIslands = (1u << 16) - 1;
constexpr std::uint32_t kMaxGenerations = (1u << 24) - 1;
constexpr std::uint32_t kMaxIndex = (1u << 24) - 1;

struct IdParts {
  std::uint32_t island = 0, generation = 0, index = 0;
};

constexpr IndividualId make_id(std::uint32_t island, std::uint32_t generation, std::uint32_t index) {
  return (static_cast<IndividualId>(island) << 48) | (static_cast<IndividualId>(generation) << 24) | index;
}

constexpr IdParts split_id(IndividualId id) {
  return {static_cast<std::uint32_t>(id >> 48), static_cast<std::uint32_t>((id >> 24) & kMaxIndex),
          static_cast<std::uint32_t>(id & kMaxIndex)};
}

// "i<island>.g<generation>.n<index>"
std::string id_name(IndividualId id);

// The id id_name() names; nullopt for a text that is not such a name or is out of range.
std::optional<IndividualId> parse_id_name(const std::string& name);

}  // namespace springbok
