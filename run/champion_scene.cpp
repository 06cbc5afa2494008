#include "run/champion_scene.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/scene_writer.hpp"

namespace springbok {

ModelSpec evaluation_run_spec(const FitnessConfig& fitness, const GenomeSpace& space, const Genome& genome) {
  ModelSpec spec = space.decode(genome);
  spec.sim.duration = fitness.settle + fitness.duration;
  spec.sim.breathing_ramp = fitness.settle;
  return spec;
}

std::string champion_scene_text(const EvolutionConfig& config, const GenomeSpace& space, const Individual& champion) {
  char settle[32];
  std::snprintf(settle, sizeof settle, "%g", config.fitness.settle);
  const std::string description =
      "champion " + id_name(champion.id) + " of seed " + std::to_string(config.run.seed) + ": " +
      fitness_text(champion.fitness, fitness_unit(config.fitness)) +
      " measured from t = " + settle + " s";
  return write_scene(evaluation_run_spec(config.fitness, space, champion.genome), "champion", description);
}

void write_champion_scene(const std::string& path, const EvolutionConfig& config, const GenomeSpace& space,
                          const Individual& champion) {
  std::ofstream out(path, std::ios::binary);
  out << champion_scene_text(config, space, champion);
  if (!out) throw std::runtime_error("cannot write the champion scene " + path);
}

}  // namespace springbok
