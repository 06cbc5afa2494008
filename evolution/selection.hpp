// Parent selection and survival.
#pragma once

#include <cstddef>
#include <vector>

#include "body/random.hpp"
#include "evolution/individual.hpp"

namespace springbok {

// Tournament: `size` members drawn uniformly with replacement; the one that
// ranks highest wins. Size 1 is uniform selection. Returns its index.
std::size_t tournament(const std::vector<Individual>& population, int size, Rng& rng);

// Elitist generational survival: the `elites` best of the population, then
// every offspring. Sorted by rank.
std::vector<Individual> elitist_survivors(const std::vector<Individual>& population,
                                          std::vector<Individual> offspring, std::size_t elites);

// Age-fitness Pareto survival (Schmidt and Lipson, "Age-fitness Pareto
// optimization", GPTP 2010): among the valid individuals, one dominates
// another when it is no older and no less fit, and strictly one of the two;
// survivors are taken front by front (non-dominated first), within a front by
// rank, until n are kept. Invalid individuals come after every valid one.
// Young random newcomers thus survive beside old champions long enough to be
// improved. Sorted by rank.
std::vector<Individual> afpo_survivors(std::vector<Individual> pool, std::size_t n);

}  // namespace springbok
