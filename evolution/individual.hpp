// Individuals: a genome with a stable id, its parents' ids, its fitness and
// (for age-fitness Pareto selection) its age; how individuals rank; an
// island's population.
#pragma once

#include <cstdint>
#include <vector>

#include "body/fitness.hpp"
#include "body/genome.hpp"
#include "body/individual_id.hpp"

namespace springbok {

struct Individual {
  IndividualId id = 0;
  std::vector<IndividualId> parents;   // none for a random genome; one for a mutant; two after crossover
  Genome genome;
  Fitness fitness;
  std::uint32_t age = 0;               // AFPO: generations since its oldest ancestor was made
};

// True when a ranks strictly above b: valid before invalid, then the higher
// fitness, then the lower id, so ties break the same way everywhere.
bool ranks_above(const Individual& a, const Individual& b);

// Best first.
void sort_by_rank(std::vector<Individual>& individuals);

struct Island {
  std::uint32_t index = 0;
  std::vector<Individual> population;  // kept sorted by rank, best first
};

}  // namespace springbok
