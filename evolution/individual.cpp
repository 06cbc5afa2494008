#include "evolution/individual.hpp"

#include <algorithm>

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

bool ranks_above(const Individual& a, const Individual& b) {
  if (a.fitness.valid != b.fitness.valid) return a.fitness.valid;
  if (a.fitness.valid && a.fitness.value != b.fitness.value) return a.fitness.value > b.fitness.value;
  return a.id < b.id;
}

void sort_by_rank(std::vector<Individual>& individuals) {
  std::sort(individuals.begin(), individuals.end(), ranks_above);
}

}  // namespace springbok
