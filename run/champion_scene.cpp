#include "run/champion_scene.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/scene_writer.hpp"
#include "run/evolve_progress.hpp"

namespace springbok {

void write_champion_scene(const std::string& path, const EvolutionConfig& config, const GenomeSpace& space,
                          const Individual& champion) {
  ModelSpec spec = space.decode(champion.genome);
  spec.sim.duration = config.fitness.settle + config.fitness.duration;
  spec.sim.breathing_ramp = config.fitness.settle;
  char settle[32];
  std::snprintf(settle, sizeof settle, "%g", config.fitness.settle);
  const std::string description =
      "champion " + id_name(champion.id) + " of seed " + std::to_string(config.run.seed) + ": " +
      fitness_text(champion.fitness, fitness_unit(config.fitness)) +
      " measured from t = " + settle + " s";
  std::ofstream out(path, std::ios::binary);
  out << write_scene(spec, "champion", description);
  if (!out) throw std::runtime_error("cannot write the champion scene " + path);
}

}  // namespace springbok
