// A genome space is what the GA knows about a genome kind: how to draw a random
// genome, vary one, check one and decode one into a model. Like a pagmo
// problem, it is configured once and then only read: every method is const
// and pure given its random stream.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "body/genome.hpp"
#include "body/random.hpp"
#include "core/model_spec.hpp"

namespace springbok {

struct GenomeConfig;
struct BodyConfig;
struct PhysicsConfig;

class GenomeSpace {
 public:
  virtual ~GenomeSpace() = default;

  virtual std::string_view kind() const = 0;

  // A genome for the first population (and for random search).
  virtual Genome random(Rng& rng) const = 0;

  // Empty when g is a valid genome of this space; else its first problem.
  virtual std::string check(const Genome& g) const = 0;

  // Changes each gene with probability rate, and at least one; keeps g valid.
  virtual void mutate(Genome& g, double rate, Rng& rng) const = 0;

  // A child of two valid genomes; valid.
  virtual Genome crossover(const Genome& a, const Genome& b, Rng& rng) const = 0;

  // The model of a valid genome, with the configured physics (durations are
  // the fitness's business). Pure: the same genome gives the same spec, bit for bit.
  virtual ModelSpec decode(const Genome& g) const = 0;

  // How different two genomes are, in [0, 1]: the islands' diversity.
  virtual double distance(const Genome& a, const Genome& b) const = 0;
};

// The space of config.kind; throws std::invalid_argument on a body it cannot use.
std::unique_ptr<GenomeSpace> make_genome_space(const GenomeConfig& genome, const BodyConfig& body,
                                               const PhysicsConfig& physics);

}  // namespace springbok
