#include "body/individual_id.hpp"

#include <cstdio>

namespace springbok {

std::string id_name(IndividualId id) {
  const IdParts p = split_id(id);
  std::string name = "i";
  name += std::to_string(p.island);
  name += ".g";
  name += std::to_string(p.generation);
  name += ".n";
  name += std::to_string(p.index);
  return name;
}

std::optional<IndividualId> parse_id_name(const std::string& name) {
  unsigned long island = 0, generation = 0, index = 0;
  int used = 0;
  if (std::sscanf(name.c_str(), "i%lu.g%lu.n%lu%n", &island, &generation, &index, &used) != 3 ||
      static_cast<std::size_t>(used) != name.size() || name.find_first_of("+- ") != std::string::npos)
    return std::nullopt;
  if (island > kMaxIslands || generation > kMaxGenerations || index > kMaxIndex) return std::nullopt;
  const auto id = make_id(static_cast<std::uint32_t>(island), static_cast<std::uint32_t>(generation),
                          static_cast<std::uint32_t>(index));
  if (id_name(id) != name) return std::nullopt;   // leading zeros and the like: not a name id_name gives
  return id;
}

}  // namespace springbok
