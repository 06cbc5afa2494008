// Gene-level pieces the genome spaces share: ranges, bounded Gaussian steps,
// per-gene mutation masks.
#pragma once

#include <cstddef>
#include <string>

#include "body/distributions.hpp"
#include "body/random.hpp"

namespace springbok {

// A closed interval [lo, hi] of a real gene; lo == hi fixes the gene.
struct Range {
  double lo = 0.0, hi = 0.0;

  double width() const { return hi - lo; }
  bool fixed() const { return !(hi > lo); }
  bool contains(double v) const { return v >= lo && v <= hi; }
};

// Folds v back into [lo, hi] by reflection at the bounds (a mirror, period
// 2 (hi - lo)): unlike clamping, it does not pile genomes up at the bounds.
double reflect(double v, const Range& r);

// Folds v into [lo, hi) periodically: phases.
double wrap(double v, const Range& r);

// v + N(0, (sigma * width)^2), reflected into the range.
double gaussian_step(double v, const Range& r, double sigma, Rng& rng);

// Same, for a periodic gene: wrapped instead of reflected.
double gaussian_step_periodic(double v, const Range& r, double sigma, Rng& rng);

// A phase gene's value must lie in [lo, hi) (hi itself is lo again).
bool contains_periodic(const Range& r, double v);

// "what: v outside [lo, hi]"
std::string out_of_range(const std::string& what, double v, const Range& r);
// The same for a periodic gene (contains_periodic): [lo, hi).
std::string out_of_periodic_range(const std::string& what, double v, const Range& r);

// The genes to mutate: each of n with probability rate, and always at least
// one (a copy that no mutation touched would only be evaluated twice).
// Calls mutate(i) for each chosen gene, in increasing i.
template <class Mutate>
void for_mutated_genes(std::size_t n, double rate, Rng& rng, Mutate mutate) {
  if (n == 0) return;
  bool any = false;
  for (std::size_t i = 0; i < n; ++i)
    if (bernoulli(rng, rate)) {
      mutate(i);
      any = true;
    }
  if (!any) mutate(static_cast<std::size_t>(uniform_below(rng, n)));
}

}  // namespace springbok
