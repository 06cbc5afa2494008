#include "evolution/migrant_exchange.hpp"

#include <algorithm>

namespace springbok {

IslandRange islands_of(IslandGroup group, std::uint32_t islands) {
  const auto at = [&](std::uint64_t g) {
    return static_cast<std::uint32_t>(g * islands / std::max<std::uint32_t>(group.count, 1));
  };
  return {at(group.index), at(group.index + 1ull)};
}

std::uint32_t group_of(std::uint32_t island, std::uint32_t count, std::uint32_t islands) {
  // the first group whose range ends past the island
  std::uint32_t g = 0;
  while (g + 1 < count && islands_of({g, count}, islands).end <= island) ++g;
  return g;
}

std::string check_group(IslandGroup group, std::uint32_t islands) {
  if (group.count < 1) return "a run is split into at least 1 group";
  if (group.count > islands)
    return "a run of " + std::to_string(islands) + " islands is split into at most as many groups, not " +
           std::to_string(group.count);
  if (group.index >= group.count)
    return "group " + std::to_string(group.index) + " of " + std::to_string(group.count) +
           ": groups are numbered 0 to " + std::to_string(group.count - 1);
  return "";
}

}  // namespace springbok
