// What `springbok evolve --summary` writes: per generation per island the best
// and mean fitness and the evaluations, the migrations, and the champion with
// its genome. No timings, so two runs of the same config and seed give the
// same bytes.
#pragma once

#include <nlohmann/json.hpp>

#include "evolution/evolve.hpp"
#include "evolution/config.hpp"

namespace springbok {

nlohmann::json genome_json(const Genome& genome);
nlohmann::json evolve_summary_json(const EvolutionConfig& config, const EvolutionResult& result);

// "gait", "materials", "morphology (direct)", ... and the algorithm's name
std::string kind_name(const GenomeConfig& genome);
std::string algorithm_name(const AlgorithmConfig& algorithm);

}  // namespace springbok
