// The evolved material table of the materials and morphology genomes: the
// course notes' four materials to start from, and the table's operators.
#pragma once

#include <cstddef>
#include <string>

#include "body/gene_operators.hpp"
#include "body/genome.hpp"

namespace springbok {

struct MaterialRanges {
  Range k;   // [N/m]
  Range b;   // [-]
  Range c;   // [rad], periodic
};

// Bone (k = 20000, b = 0), tissue (k = 1000, b = 0), muscle (k = 5000,
// b = 0.25, c = 0) and counter-phase muscle (k = 5000, b = 0.25, c = pi).
MaterialTable notes_materials();

// The first population's table: the notes' materials (the first `size` of
// them, each folded into the ranges), then random materials up to `size`.
MaterialTable starting_table(std::size_t size, const MaterialRanges& ranges, Rng& rng);

// Empty when the table has `size` materials, each in range; else the problem.
std::string check_table(const MaterialTable& table, std::size_t size, const MaterialRanges& ranges);

// Genes of a table: k, b, c of material 0, then of material 1, ...
constexpr std::size_t table_genes(std::size_t size) { return 3 * size; }
void mutate_table_gene(MaterialTable& table, std::size_t gene, const MaterialRanges& ranges,
                       double sigma, Rng& rng);

// Uniform crossover of whole materials: material m of the child is a's or b's.
MaterialTable crossover_tables(const MaterialTable& a, const MaterialTable& b, Rng& rng);

}  // namespace springbok
