// Operators on cell arrays shared by the materials and direct morphology genomes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "body/random.hpp"

namespace springbok {

// Spatial crossover: a random axis (among those with two cells or more) and a
// random cut plane across it; the child's cells below the plane come from a,
// the others from b, so connected pieces of either parent survive together.
// With a single cell along every axis, the child is a.
std::vector<std::int32_t> plane_crossover(const std::vector<std::int32_t>& a,
                                          const std::vector<std::int32_t>& b,
                                          const std::array<int, 3>& dims, Rng& rng);

// Another value of {0, ..., n - 1} than `current`, uniformly (current when n == 1).
std::int32_t other_value(std::int32_t current, std::int32_t n, Rng& rng);

// The fraction of entries in which a and b differ (0 for empty arrays).
double fraction_different(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b);

}  // namespace springbok
