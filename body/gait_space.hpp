// Gait for a fixed body (direct encoding): every spring of the body gets its
// own stiffness k, breathing amplitude b and phase c; omega is global, fixed or
// evolved.
#pragma once

#include "body/genome_config.hpp"
#include "body/genome_space.hpp"

namespace springbok {

class GaitSpace final : public GenomeSpace {
 public:
  // body: the masses and springs the genome animates (its sim and ground are replaced)
  GaitSpace(ModelSpec body, const GenomeConfig& genome, const PhysicsConfig& physics);

  std::string_view kind() const override { return "gait"; }
  Genome random(Rng& rng) const override;
  std::string check(const Genome& g) const override;
  void mutate(Genome& g, double rate, Rng& rng) const override;
  Genome crossover(const Genome& a, const Genome& b, Rng& rng) const override;
  ModelSpec decode(const Genome& g) const override;
  double distance(const Genome& a, const Genome& b) const override;

  std::size_t springs() const { return body_.springs.size(); }
  const ModelSpec& body() const { return body_; }

 private:
  ModelSpec body_;
  Range k_, b_, c_, omega_;
  double sigma_;
};

}  // namespace springbok
