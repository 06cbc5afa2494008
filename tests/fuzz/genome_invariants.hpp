// What the genome spaces promise of a valid genome (body/genome_space.hpp),
// checked by the config and genome targets alike.
#pragma once

#include <string>

#include "body/genome_space.hpp"
#include "core/model.hpp"
#include "fuzz_support.hpp"
#include "proto/codec.hpp"
#include "proto/serialize_types.hpp"

namespace springbok::fuzz {

// A valid genome decodes, twice alike, to a spec that validates and builds;
// its mutants and its children with `mate` (valid too) are valid.
inline void require_valid_decoding(const GenomeSpace& space, const Genome& genome, const Genome& mate, Rng& rng) {
  require(space.check(mate).empty(), "the mate is valid");
  const ModelSpec spec = space.decode(genome);
  const std::string problem = validate(spec);
  if (!problem.empty()) std::fprintf(stderr, "decoded spec: %s\n", problem.c_str());
  require(problem.empty(), "a valid genome decodes to a spec that validates");
  require(proto::portable_bytes(space.decode(genome)) == proto::portable_bytes(spec),
          "decoding is pure: the same genome gives the same spec");
  build_model(spec);

  Genome mutant = genome;
  space.mutate(mutant, 0.5, rng);
  require(space.check(mutant).empty(), "a mutant of a valid genome is valid");
  require(space.check(space.crossover(genome, mate, rng)).empty(), "a child of two valid genomes is valid");
  const double d = space.distance(genome, mate);
  require(d >= 0.0 && d <= 1.0, "the distance of two genomes is in [0, 1]");
}

}  // namespace springbok::fuzz
