// What one island does each generation: the GA (tournaments, crossover,
// mutation, then elitist or age-fitness Pareto survival) and, over the same
// evaluator and islands, the two baselines: a parallel hill climber and random
// search. Offspring are made here, evaluated by the caller (all islands in one
// batch), then handed back to survive().
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/name_table.hpp"
#include "evolution/individual.hpp"

namespace springbok {

class GenomeSpace;

enum class Algorithm {
  ga,             // genetic algorithm
  hill_climber,   // every member is a climber: it makes one mutant, and the better of the two stays
  random_search,  // random genomes; the island keeps the best it has seen
};

// Each algorithm's name in configs, on the command line and in summaries.
inline constexpr NameTable<Algorithm> kAlgorithmNames[] = {
    {"ga", Algorithm::ga}, {"hill_climber", Algorithm::hill_climber}, {"random_search", Algorithm::random_search}};

constexpr std::string_view name_of(Algorithm a) { return name_in(kAlgorithmNames, a); }

enum class Survival {
  generational,   // the elites plus the offspring
  afpo,           // age-fitness Pareto: offspring plus one random newcomer compete with the parents
};

struct AlgorithmConfig {
  Algorithm name = Algorithm::ga;
  int tournament = 3;              // tournament size
  int elitism = 1;                 // generational: the best kept unchanged
  double crossover_rate = 0.7;     // chance a child is a crossover of two parents (else a copy of one)
  double mutation_rate = 0.05;     // chance each gene mutates (at least one does); also the hill climber's
  Survival survival = Survival::generational;
};

// Evaluations an island of `population` members makes per generation.
std::size_t offspring_count(const AlgorithmConfig& config, std::size_t population);

// Generation 0 of an island: random genomes, not yet evaluated.
std::vector<Individual> initial_population(std::uint32_t island, std::size_t population,
                                           const GenomeSpace& space, std::uint64_t seed);

// The offspring of `island` at `generation` (>= 1), not yet evaluated. Their ids
// are (island, generation, 0..n-1).
std::vector<Individual> make_offspring(const Island& island, std::uint32_t generation,
                                       const AlgorithmConfig& config, const GenomeSpace& space,
                                       std::uint64_t seed);

// The island's next population from its current one and its evaluated offspring.
void survive(Island& island, std::vector<Individual> offspring, const AlgorithmConfig& config);

}  // namespace springbok
