// The jobs of a split run read back as the one run they make together: their
// groups' islands side by side, generation by generation.
#pragma once

#include <vector>

#include "evolution/evolve.hpp"

namespace springbok {

// `groups[g]`: what group g of groups.size() made (evolve() with SplitRun
// {g, groups.size()}, or a checkpoint's result_so_far). Each generation holds
// every group's islands in island order, their arrivals in destination order,
// the evaluations and invalid individuals summed, and the best of the groups'
// champions: the report one job would have made. Up to the last generation
// every group has reached. Throws std::invalid_argument when a group's
// islands are not its own.
EvolutionResult merge_groups(std::vector<EvolutionResult> groups, std::uint32_t islands);

}  // namespace springbok
