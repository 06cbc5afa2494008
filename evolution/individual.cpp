#include "evolution/individual.hpp"

#include <algorithm>

namespace springbok {

bool ranks_above(const Individual& a, const Individual& b) {
  if (a.fitness.valid != b.fitness.valid) return a.fitness.valid;
  if (a.fitness.valid && a.fitness.value != b.fitness.value) return a.fitness.value > b.fitness.value;
  return a.id < b.id;
}

void sort_by_rank(std::vector<Individual>& individuals) {
  std::sort(individuals.begin(), individuals.end(), ranks_above);
}

}  // namespace springbok
