// A whole evolution run's settings, with defaults and one validation function.
// config_file.hpp reads them from TOML.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "body/evaluation_config.hpp"
#include "body/fitness.hpp"
#include "body/genome_config.hpp"
#include "evolution/algorithm.hpp"
#include "evolution/migration.hpp"

namespace springbok {

struct RunConfig {
  std::uint64_t seed = 1;
  int generations = 20;               // after generation 0, the random start
  std::uint64_t max_evaluations = 0;  // stop before a generation that would pass it; 0: no cap
  int islands = 2;
  int population = 16;                // per island
  int threads = 0;                    // simulation threads; 0: OpenMP's default
};

// When the master takes a silent worker's work elsewhere (master/hang_watch.hpp):
// a request is overdue once it has taken `hang_after` times what the running
// estimate of the time per candidate gives for it, and at least `hang_floor`.
// Results do not depend on it: an evaluation gives the same answer wherever it runs.
struct WorkersConfig {
  double hang_after = 20.0;   // times a request's expected time
  double hang_floor = 60.0;   // seconds a request may always take [s]
};

struct EvolutionConfig {
  RunConfig run;
  WorkersConfig workers;
  AlgorithmConfig algorithm;
  MigrationConfig migration;
  FitnessConfig fitness;
  PhysicsConfig physics;
  GenomeConfig genome;
  BodyConfig body;
};

// The defaults: a morphology-and-control task on a 6 x 6 x 6 grid with the
// course notes' physics (dt = 1e-4 s, damping 0.999 per step, ground
// K_G = 1e5 N/m, mu_s = 1, mu_k = 0.8) and materials.
EvolutionConfig default_config();

// The part of the run's settings a worker evaluates with.
EvaluationConfig evaluation_config(const EvolutionConfig& config);

// The first bad field, named by its config path ("run.population"), and what is wrong.
struct ConfigProblem {
  std::string field;
  std::string problem;
};

std::optional<ConfigProblem> validate(const EvolutionConfig& config);

}  // namespace springbok
