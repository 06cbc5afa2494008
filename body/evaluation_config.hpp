// What evaluating a run's genomes takes, and nothing of the GA: how a genome
// becomes a body (the genome space's settings), the physics it runs with and
// how it is scored. A worker is set up with this; the GA's run config holds
// it among its own settings (evolution/config.hpp).
#pragma once

#include "body/fitness.hpp"
#include "body/genome_config.hpp"

namespace springbok {

struct EvaluationConfig {
  GenomeConfig genome;
  BodyConfig body;
  PhysicsConfig physics;
  FitnessConfig fitness;
  int threads = 0;   // simulation threads; 0: OpenMP's default
};

}  // namespace springbok
