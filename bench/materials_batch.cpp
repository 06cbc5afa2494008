// Robot-seconds per wall second of a materials population on a solid N^3
// block: 64 random genomes of the first generation of CONFIG (its body made N
// cells a side) through measure_fitness() on one core. It uses only what
// earlier builds have too, so that the same file, built in an earlier
// checkout, measures that build on blocks its configs refuse
// (docs/PERFORMANCE.md, "Materials populations on solid blocks"):
//   materials_batch bench/configs/materials_block_3.toml 10
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "body/fitness.hpp"
#include "body/genome_space.hpp"
#include "body/random.hpp"
#include "core/batch.hpp"
#include "evolution/config_file.hpp"

int main(int argc, char** argv) {
  using namespace springbok;
  if (argc != 3) {
    std::fprintf(stderr, "usage: materials_batch CONFIG N\n");
    return 2;
  }
  try {
    const int n = std::atoi(argv[2]);
    EvolutionConfig c = load_config(std::string(argv[1]));
    c.body.cells = {n, n, n};
    const auto space = make_genome_space(c.genome, c.body, c.physics);
    std::vector<ModelSpec> specs;
    for (std::uint32_t i = 0; i < 64; ++i) {
      Rng rng(RngKey{1, 0, 0, i});
      specs.push_back(space->decode(space->random(rng)));
    }
    BatchOptions o;
    o.threads = 1;
    const auto start = std::chrono::steady_clock::now();
    const auto fitness = measure_fitness(specs, c.fitness, o);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double sum = 0.0;
    for (const auto& f : fitness) sum += f.value;
    std::printf("block %d^3: %zu springs, %.2f robot-s/s (%.2f s wall; fitness sum %.17g)\n", n,
                specs[0].springs.size(), 64 * (c.fitness.settle + c.fitness.duration) / wall, wall, sum);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "materials_batch: %s\n", e.what());
    return 2;
  }
}
