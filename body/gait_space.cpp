#include "body/gait_space.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "body/distributions.hpp"

namespace springbok {

namespace {

// normalised distance of two values of a range, in [0, 1]
double span_distance(double x, double y, const Range& r) {
  return std::abs(x - y) / r.width();
}

// same for a periodic range: the shorter way round, over half a turn
double periodic_distance(double x, double y, const Range& r) {
  const double d = std::fmod(std::abs(x - y), r.width());
  return std::min(d, r.width() - d) / (0.5 * r.width());
}

}  // namespace

GaitSpace::GaitSpace(ModelSpec body, const GenomeConfig& genome, const PhysicsConfig& physics)
    : body_(std::move(body)), k_(genome.k), b_(genome.b), c_(genome.c), omega_(genome.omega),
      sigma_(genome.sigma) {
  if (body_.springs.empty()) throw std::invalid_argument("gait: the body has no springs");
  body_.sim = physics.sim;
  body_.ground = physics.ground;
}

Genome GaitSpace::random(Rng& rng) const {
  GaitGenome g;
  const std::size_t n = springs();
  g.k.resize(n);
  g.b.resize(n);
  g.c.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    g.k[s] = uniform_real(rng, k_.lo, k_.hi);
    g.b[s] = uniform_real(rng, b_.lo, b_.hi);
    g.c[s] = uniform_real(rng, c_.lo, c_.hi);
  }
  g.omega = uniform_real(rng, omega_.lo, omega_.hi);
  return g;
}

std::string GaitSpace::check(const Genome& genome) const {
  const auto* g = std::get_if<GaitGenome>(&genome);
  if (!g) return "not a gait genome";
  const std::size_t n = springs();
  if (g->k.size() != n || g->b.size() != n || g->c.size() != n)
    return "expected " + std::to_string(n) + " springs, got k " + std::to_string(g->k.size()) + ", b " +
           std::to_string(g->b.size()) + ", c " + std::to_string(g->c.size());
  for (std::size_t s = 0; s < n; ++s) {
    const std::string who = "spring " + std::to_string(s);
    if (!k_.contains(g->k[s])) return out_of_range(who + ": k", g->k[s], k_);
    if (!b_.contains(g->b[s])) return out_of_range(who + ": b", g->b[s], b_);
    if (!contains_periodic(c_, g->c[s])) return out_of_periodic_range(who + ": c", g->c[s], c_);
  }
  if (!omega_.contains(g->omega)) return out_of_range("omega", g->omega, omega_);
  return {};
}

// genes: k, b, c of spring 0, of spring 1, ..., then omega when it evolves
void GaitSpace::mutate(Genome& genome, double rate, Rng& rng) const {
  auto& g = std::get<GaitGenome>(genome);
  const std::size_t spring_genes = 3 * springs();
  const std::size_t genes = spring_genes + (omega_.fixed() ? 0 : 1);
  for_mutated_genes(genes, rate, rng, [&](std::size_t i) {
    if (i == spring_genes) {
      g.omega = gaussian_step(g.omega, omega_, sigma_, rng);
      return;
    }
    const std::size_t s = i / 3;
    switch (i % 3) {
      case 0: g.k[s] = gaussian_step(g.k[s], k_, sigma_, rng); break;
      case 1: g.b[s] = gaussian_step(g.b[s], b_, sigma_, rng); break;
      default: g.c[s] = gaussian_step_periodic(g.c[s], c_, sigma_, rng); break;
    }
  });
}

// uniform crossover of whole springs: a spring's k, b and c work together
Genome GaitSpace::crossover(const Genome& ga, const Genome& gb, Rng& rng) const {
  const auto& a = std::get<GaitGenome>(ga);
  const auto& b = std::get<GaitGenome>(gb);
  GaitGenome child = a;
  for (std::size_t s = 0; s < springs(); ++s)
    if (bernoulli(rng, 0.5)) {
      child.k[s] = b.k[s];
      child.b[s] = b.b[s];
      child.c[s] = b.c[s];
    }
  if (bernoulli(rng, 0.5)) child.omega = b.omega;
  return child;
}

ModelSpec GaitSpace::decode(const Genome& genome) const {
  const auto& g = std::get<GaitGenome>(genome);
  ModelSpec spec = body_;
  for (std::size_t s = 0; s < springs(); ++s) {
    spec.springs[s].k = g.k[s];
    spec.springs[s].amplitude = g.b[s];
    spec.springs[s].phase = g.c[s];
  }
  spec.sim.omega = g.omega;
  return spec;
}

double GaitSpace::distance(const Genome& ga, const Genome& gb) const {
  const auto& a = std::get<GaitGenome>(ga);
  const auto& b = std::get<GaitGenome>(gb);
  double sum = 0.0;
  std::size_t genes = 0;
  for (std::size_t s = 0; s < springs(); ++s) {
    if (!k_.fixed()) sum += span_distance(a.k[s], b.k[s], k_), ++genes;
    if (!b_.fixed()) sum += span_distance(a.b[s], b.b[s], b_), ++genes;
    if (!c_.fixed()) sum += periodic_distance(a.c[s], b.c[s], c_), ++genes;
  }
  if (!omega_.fixed()) sum += span_distance(a.omega, b.omega, omega_), ++genes;
  return genes == 0 ? 0.0 : sum / static_cast<double>(genes);
}

}  // namespace springbok
