// A genome's robot as a scene file, to simulate, view or render: the run's
// champion (evolve --champion-scene) or any genome of its space.
#pragma once

#include <string>

#include "body/genome_space.hpp"
#include "evolution/config.hpp"
#include "evolution/evolve.hpp"

namespace springbok {

// The decoded genome's robot as one run of its evaluation: its settle and
// measured phases back to back, with breathing ramping in over the settle
// time as during evaluation.
ModelSpec evaluation_run_spec(const FitnessConfig& fitness, const GenomeSpace& space, const Genome& genome);

// The champion's scene file text: its evaluation_run_spec, described by its
// id, the run's seed and its fitness.
std::string champion_scene_text(const EvolutionConfig& config, const GenomeSpace& space, const Individual& champion);

// Writes champion_scene_text to `path`. Throws std::runtime_error when the
// file cannot be written.
void write_champion_scene(const std::string& path, const EvolutionConfig& config, const GenomeSpace& space,
                          const Individual& champion);

}  // namespace springbok
