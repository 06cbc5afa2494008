#include "evolution/selection.hpp"

#include <algorithm>

#include "body/distributions.hpp"

namespace springbok {

std::size_t tournament(const std::vector<Individual>& population, int size, Rng& rng) {
  auto best = static_cast<std::size_t>(uniform_below(rng, population.size()));
  for (int t = 1; t < size; ++t) {
    const auto other = static_cast<std::size_t>(uniform_below(rng, population.size()));
    if (ranks_above(population[other], population[best])) best = other;
  }
  return best;
}

std::vector<Individual> elitist_survivors(const std::vector<Individual>& population,
                                          std::vector<Individual> offspring, std::size_t elites) {
  std::vector<Individual> ranked = population;
  sort_by_rank(ranked);
  std::vector<Individual> next(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(std::min(elites, ranked.size())));
  for (auto& child : offspring) next.push_back(std::move(child));
  sort_by_rank(next);
  return next;
}

namespace {

bool dominates(const Individual& a, const Individual& b) {
  const double fa = a.fitness.value, fb = b.fitness.value;
  return a.age <= b.age && fa >= fb && (a.age < b.age || fa > fb);
}

}  // namespace

std::vector<Individual> afpo_survivors(std::vector<Individual> pool, std::size_t n) {
  sort_by_rank(pool);
  const auto valid_end = std::find_if(pool.begin(), pool.end(), [](const Individual& i) { return !i.fitness.valid; });
  const auto n_valid = static_cast<std::size_t>(valid_end - pool.begin());

  // peel off the non-dominated fronts of the valid individuals; the pool is
  // sorted by rank, so each front comes out in rank order
  std::vector<Individual> next;
  std::vector<bool> taken(n_valid, false);
  std::size_t left = n_valid;
  while (next.size() < n && left > 0) {
    std::vector<std::size_t> front;
    for (std::size_t i = 0; i < n_valid; ++i) {
      if (taken[i]) continue;
      bool dominated = false;
      for (std::size_t j = 0; j < n_valid && !dominated; ++j)
        dominated = j != i && !taken[j] && dominates(pool[j], pool[i]);
      if (!dominated) front.push_back(i);
    }
    for (const std::size_t i : front) {
      taken[i] = true;
      --left;
      if (next.size() < n) next.push_back(pool[i]);
    }
  }
  for (std::size_t i = n_valid; i < pool.size() && next.size() < n; ++i) next.push_back(pool[i]);
  sort_by_rank(next);
  return next;
}

}  // namespace springbok
