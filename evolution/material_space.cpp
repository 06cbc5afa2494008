#include "evolution/material_space.hpp"

#include "evolution/cell_operators.hpp"
#include "evolution/distributions.hpp"

namespace springbok {

MaterialSpace::MaterialSpace(const GenomeConfig& genome, const BodyConfig& body,
                             const PhysicsConfig& physics)
    : dims_(body.cells), materials_(static_cast<std::size_t>(genome.materials)),
      evolve_table_(genome.evolve_table), ranges_{genome.k, genome.b, genome.c}, omega_(genome.omega),
      sigma_(genome.sigma), voxel_{body.cell_size, body.mass_per_node}, physics_(physics) {}

std::size_t MaterialSpace::cells() const {
  return static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
}

Genome MaterialSpace::random(Rng& rng) const {
  MaterialGenome g;
  g.table = starting_table(materials_, ranges_, rng);
  g.cell_material.resize(cells());
  for (auto& m : g.cell_material) m = static_cast<std::int32_t>(uniform_below(rng, materials_));
  g.omega = uniform_real(rng, omega_.lo, omega_.hi);
  return g;
}

std::string MaterialSpace::check(const Genome& genome) const {
  const auto* g = std::get_if<MaterialGenome>(&genome);
  if (!g) return "not a materials genome";
  if (auto problem = check_table(g->table, materials_, ranges_); !problem.empty()) return problem;
  if (g->cell_material.size() != cells())
    return "expected " + std::to_string(cells()) + " cells, got " + std::to_string(g->cell_material.size());
  for (std::size_t c = 0; c < cells(); ++c)
    if (g->cell_material[c] < 0 || static_cast<std::size_t>(g->cell_material[c]) >= materials_)
      return "cell " + std::to_string(c) + ": material " + std::to_string(g->cell_material[c]) +
             " is not in the table of " + std::to_string(materials_);
  if (!omega_.contains(g->omega)) return out_of_range("omega", g->omega, omega_);
  return {};
}

// genes: the cells, then the table's (when it evolves), then omega (when it evolves)
void MaterialSpace::mutate(Genome& genome, double rate, Rng& rng) const {
  auto& g = std::get<MaterialGenome>(genome);
  const std::size_t n_cells = cells();
  const std::size_t n_table = evolve_table_ ? table_genes(materials_) : 0;
  const std::size_t genes = n_cells + n_table + (omega_.fixed() ? 0 : 1);
  const auto n = static_cast<std::int32_t>(materials_);
  for_mutated_genes(genes, rate, rng, [&](std::size_t i) {
    if (i < n_cells)
      g.cell_material[i] = other_value(g.cell_material[i], n, rng);
    else if (i < n_cells + n_table)
      mutate_table_gene(g.table, i - n_cells, ranges_, sigma_, rng);
    else
      g.omega = gaussian_step(g.omega, omega_, sigma_, rng);
  });
}

Genome MaterialSpace::crossover(const Genome& ga, const Genome& gb, Rng& rng) const {
  const auto& a = std::get<MaterialGenome>(ga);
  const auto& b = std::get<MaterialGenome>(gb);
  MaterialGenome child;
  child.cell_material = plane_crossover(a.cell_material, b.cell_material, dims_, rng);
  child.table = evolve_table_ ? crossover_tables(a.table, b.table, rng) : a.table;
  child.omega = bernoulli(rng, 0.5) ? b.omega : a.omega;
  return child;
}

ModelSpec MaterialSpace::decode(const Genome& genome) const {
  const auto& g = std::get<MaterialGenome>(genome);
  VoxelGrid grid;
  grid.dims = dims_;
  grid.cells.resize(cells());
  for (std::size_t c = 0; c < cells(); ++c) grid.cells[c] = g.cell_material[c] + 1;
  ModelSpec spec;
  spec.sim = physics_.sim;
  spec.sim.omega = g.omega;
  spec.ground = physics_.ground;
  add_voxels(spec, grid, g.table, voxel_);
  return spec;
}

double MaterialSpace::distance(const Genome& ga, const Genome& gb) const {
  return fraction_different(std::get<MaterialGenome>(ga).cell_material,
                            std::get<MaterialGenome>(gb).cell_material);
}

}  // namespace springbok
