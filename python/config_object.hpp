// springbok.Config as C++ holds it: a run config (evolution/config.hpp), the
// genome space it makes, and a genome of that space, from which a genome
// given from Python takes its kind and (for a gait) its length.
#pragma once

#include <memory>
#include <string>

#include "body/genome_space.hpp"
#include "evolution/config.hpp"

namespace springbok::python {

struct ConfigObject {
  EvolutionConfig config;
  std::string source;                         // the config file, as the run or the caller named it
  std::shared_ptr<const GenomeSpace> space;   // immutable: shared by copies
  Genome sample;
};

// Throws std::invalid_argument when the genome space refuses the body.
ConfigObject make_config_object(EvolutionConfig config, std::string source);

}  // namespace springbok::python
