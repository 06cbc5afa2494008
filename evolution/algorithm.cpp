#include "evolution/algorithm.hpp"

#include <algorithm>
#include <utility>

#include "body/distributions.hpp"
#include "body/genome_space.hpp"
#include "evolution/selection.hpp"

namespace springbok {

namespace {

Individual random_individual(std::uint32_t island, std::uint32_t generation, std::uint32_t index,
                             const GenomeSpace& space, std::uint64_t seed) {
  Rng rng({seed, island, generation, index, Stream::initial});
  Individual ind;
  ind.id = make_id(island, generation, index);
  ind.genome = space.random(rng);
  return ind;
}

// One GA child: numbered blocks as in pagmo's sga
Individual ga_child(const Island& island, std::uint32_t generation, std::uint32_t index,
                    const AlgorithmConfig& config, const GenomeSpace& space, std::uint64_t seed) {
  const auto& population = island.population;
  // 1. selection
  Rng select({seed, island.index, generation, index, Stream::selection});
  const Individual& a = population[tournament(population, config.tournament, select)];
  const Individual& b = population[tournament(population, config.tournament, select)];
  // 2. crossover
  Rng cross({seed, island.index, generation, index, Stream::crossover});
  Individual child;
  child.id = make_id(island.index, generation, index);
  if (bernoulli(cross, config.crossover_rate)) {
    child.genome = space.crossover(a.genome, b.genome, cross);
    child.parents = {a.id, b.id};
    child.age = std::max(a.age, b.age);
  } else {
    child.genome = a.genome;
    child.parents = {a.id};
    child.age = a.age;
  }
  // 3. mutation
  Rng mutate({seed, island.index, generation, index, Stream::mutation});
  space.mutate(child.genome, config.mutation_rate, mutate);
  return child;
}

}  // namespace

std::size_t offspring_count(const AlgorithmConfig& config, std::size_t population) {
  if (config.name != Algorithm::ga) return population;
  if (config.survival == Survival::afpo) return population;   // population - 1 children and a newcomer
  return population - static_cast<std::size_t>(config.elitism);
}

std::vector<Individual> initial_population(std::uint32_t island, std::size_t population,
                                           const GenomeSpace& space, std::uint64_t seed) {
  std::vector<Individual> members;
  for (std::size_t i = 0; i < population; ++i)
    members.push_back(random_individual(island, 0, static_cast<std::uint32_t>(i), space, seed));
  return members;
}

std::vector<Individual> make_offspring(const Island& island, std::uint32_t generation,
                                       const AlgorithmConfig& config, const GenomeSpace& space,
                                       std::uint64_t seed) {
  const std::size_t n = offspring_count(config, island.population.size());
  std::vector<Individual> offspring;
  offspring.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto index = static_cast<std::uint32_t>(j);
    switch (config.name) {
      case Algorithm::ga:
        // AFPO: the last slot is a random newcomer of age 0
        if (config.survival == Survival::afpo && j + 1 == n)
          offspring.push_back(random_individual(island.index, generation, index, space, seed));
        else
          offspring.push_back(ga_child(island, generation, index, config, space, seed));
        break;
      case Algorithm::hill_climber: {
        // climber j is population member j (the population is in rank order;
        // which climber is which does not matter, only that each makes one mutant)
        const Individual& parent = island.population[j];
        Individual child;
        child.id = make_id(island.index, generation, index);
        child.parents = {parent.id};
        child.genome = parent.genome;
        Rng mutate({seed, island.index, generation, index, Stream::mutation});
        space.mutate(child.genome, config.mutation_rate, mutate);
        offspring.push_back(std::move(child));
        break;
      }
      case Algorithm::random_search:
        offspring.push_back(random_individual(island.index, generation, index, space, seed));
        break;
    }
  }
  return offspring;
}

void survive(Island& island, std::vector<Individual> offspring, const AlgorithmConfig& config) {
  auto& population = island.population;
  const std::size_t n = population.size();
  switch (config.name) {
    case Algorithm::ga:
      if (config.survival == Survival::afpo) {
        // every parent grows a generation older; children carry their oldest parent's age
        for (auto& member : population) ++member.age;
        for (auto& child : offspring)
          if (!child.parents.empty()) ++child.age;
        std::vector<Individual> pool = population;
        for (auto& child : offspring) pool.push_back(std::move(child));
        population = afpo_survivors(std::move(pool), n);
      } else {
        population = elitist_survivors(population, std::move(offspring),
                                       static_cast<std::size_t>(config.elitism));
      }
      break;
    case Algorithm::hill_climber:
      // a mutant that is at least as good replaces its climber (ties move: neutral drift)
      for (std::size_t j = 0; j < n; ++j) {
        Individual& parent = population[j];
        Individual& child = offspring[j];
        const bool at_least_as_good =
            child.fitness.valid && (!parent.fitness.valid || child.fitness.value >= parent.fitness.value);
        if (at_least_as_good) parent = std::move(child);
      }
      sort_by_rank(population);
      break;
    case Algorithm::random_search: {
      std::vector<Individual> pool = population;
      for (auto& child : offspring) pool.push_back(std::move(child));
      sort_by_rank(pool);
      pool.resize(n);
      population = std::move(pool);
      break;
    }
  }
}

}  // namespace springbok
