// A run's champion as a scene file, to simulate, view or render.
#pragma once

#include <string>

#include "body/genome_space.hpp"
#include "evolution/config.hpp"
#include "evolution/evolve.hpp"

namespace springbok {

// The champion's robot as a scene: its settle and measured phases in one run,
// with breathing ramping in over the settle time as during evaluation. Throws
// std::runtime_error when the file cannot be written.
void write_champion_scene(const std::string& path, const EvolutionConfig& config, const GenomeSpace& space,
                          const Individual& champion);

}  // namespace springbok
