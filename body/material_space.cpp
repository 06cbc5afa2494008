#include "body/material_space.hpp"

#include "body/cell_operators.hpp"
#include "body/distributions.hpp"

namespace springbok {

MaterialSpace::MaterialSpace(const GenomeConfig& genome, const BodyConfig& body,
                             const PhysicsConfig& physics)
    : enc_(body.cells, genome, body, physics) {}

Genome MaterialSpace::random(Rng& rng) const {
  MaterialGenome g;
  g.table = starting_table(enc_.materials, enc_.ranges, rng);
  g.cell_material.resize(cells());
  for (auto& m : g.cell_material) m = static_cast<std::int32_t>(uniform_below(rng, enc_.materials));
  g.omega = uniform_real(rng, enc_.omega.lo, enc_.omega.hi);
  return g;
}

std::string MaterialSpace::check(const Genome& genome) const {
  const auto* g = std::get_if<MaterialGenome>(&genome);
  if (!g) return "not a materials genome";
  if (auto problem = check_table(g->table, enc_.materials, enc_.ranges); !problem.empty()) return problem;
  if (g->cell_material.size() != cells())
    return "expected " + std::to_string(cells()) + " cells, got " + std::to_string(g->cell_material.size());
  for (std::size_t c = 0; c < cells(); ++c)
    if (g->cell_material[c] < 0 || static_cast<std::size_t>(g->cell_material[c]) >= enc_.materials)
      return "cell " + std::to_string(c) + ": material " + std::to_string(g->cell_material[c]) +
             " is not in the table of " + std::to_string(enc_.materials);
  if (!enc_.omega.contains(g->omega)) return out_of_range("omega", g->omega, enc_.omega);
  return {};
}

// genes: the cells, then the table's (when it evolves), then omega (when it evolves)
void MaterialSpace::mutate(Genome& genome, double rate, Rng& rng) const {
  auto& g = std::get<MaterialGenome>(genome);
  const std::size_t n_cells = cells();
  const std::size_t n_table = enc_.evolve_table ? table_genes(enc_.materials) : 0;
  const std::size_t genes = n_cells + n_table + (enc_.omega.fixed() ? 0 : 1);
  const auto n = static_cast<std::int32_t>(enc_.materials);
  for_mutated_genes(genes, rate, rng, [&](std::size_t i) {
    if (i < n_cells)
      g.cell_material[i] = other_value(g.cell_material[i], n, rng);
    else if (i < n_cells + n_table)
      mutate_table_gene(g.table, i - n_cells, enc_.ranges, enc_.sigma, rng);
    else
      g.omega = gaussian_step(g.omega, enc_.omega, enc_.sigma, rng);
  });
}

Genome MaterialSpace::crossover(const Genome& ga, const Genome& gb, Rng& rng) const {
  const auto& a = std::get<MaterialGenome>(ga);
  const auto& b = std::get<MaterialGenome>(gb);
  MaterialGenome child;
  child.cell_material = plane_crossover(a.cell_material, b.cell_material, enc_.dims, rng);
  child.table = enc_.evolve_table ? crossover_tables(a.table, b.table, rng) : a.table;
  child.omega = bernoulli(rng, 0.5) ? b.omega : a.omega;
  return child;
}

ModelSpec MaterialSpace::decode(const Genome& genome) const {
  const auto& g = std::get<MaterialGenome>(genome);
  VoxelGrid grid;
  grid.dims = enc_.dims;
  grid.cells.resize(cells());
  for (std::size_t c = 0; c < cells(); ++c) grid.cells[c] = g.cell_material[c] + 1;
  ModelSpec spec;
  spec.sim = enc_.physics.sim;
  spec.sim.omega = g.omega;
  spec.ground = enc_.physics.ground;
  add_voxels(spec, grid, g.table, enc_.voxel);
  return spec;
}

double MaterialSpace::distance(const Genome& ga, const Genome& gb) const {
  return fraction_different(std::get<MaterialGenome>(ga).cell_material,
                            std::get<MaterialGenome>(gb).cell_material);
}

}  // namespace springbok
