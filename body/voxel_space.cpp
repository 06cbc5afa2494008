#include "body/voxel_space.hpp"

#include <algorithm>

#include "body/cell_operators.hpp"
#include "body/distributions.hpp"

namespace springbok {

namespace {

bool any_filled(const std::vector<std::int32_t>& cells) {
  return std::any_of(cells.begin(), cells.end(), [](std::int32_t c) { return c != 0; });
}

}  // namespace

ModelSpec decode_grid(const VoxelGrid& grid, const MaterialTable& table, double omega,
                      const VoxelBodyParams& voxel, const PhysicsConfig& physics) {
  ModelSpec spec;
  spec.sim = physics.sim;
  spec.sim.omega = omega;
  spec.ground = physics.ground;
  add_voxels(spec, largest_component(grid), table, voxel);
  return spec;
}

VoxelSpace::VoxelSpace(const GenomeConfig& genome, const BodyConfig& body, const PhysicsConfig& physics)
    : enc_(genome.grid, genome, body, physics), fill_(genome.fill) {}

Genome VoxelSpace::random(Rng& rng) const {
  VoxelGenome g;
  g.table = starting_table(enc_.materials, enc_.ranges, rng);
  g.cells.resize(cells());
  for (auto& c : g.cells)
    c = bernoulli(rng, fill_) ? static_cast<std::int32_t>(1 + uniform_below(rng, enc_.materials)) : 0;
  // a genome has at least one filled cell
  if (!any_filled(g.cells))
    g.cells[uniform_below(rng, cells())] = static_cast<std::int32_t>(1 + uniform_below(rng, enc_.materials));
  g.omega = uniform_real(rng, enc_.omega.lo, enc_.omega.hi);
  return g;
}

std::string VoxelSpace::check(const Genome& genome) const {
  const auto* g = std::get_if<VoxelGenome>(&genome);
  if (!g) return "not a direct morphology genome";
  if (auto problem = check_table(g->table, enc_.materials, enc_.ranges); !problem.empty()) return problem;
  if (g->cells.size() != cells())
    return "expected " + std::to_string(cells()) + " cells, got " + std::to_string(g->cells.size());
  for (std::size_t c = 0; c < cells(); ++c)
    if (g->cells[c] < 0 || static_cast<std::size_t>(g->cells[c]) > enc_.materials)
      return "cell " + std::to_string(c) + ": " + std::to_string(g->cells[c]) + " is neither empty (0) nor a material 1.." +
             std::to_string(enc_.materials);
  if (!any_filled(g->cells)) return "no filled cell";
  if (!enc_.omega.contains(g->omega)) return out_of_range("omega", g->omega, enc_.omega);
  return {};
}

// genes: the cells, the table's (when it evolves), omega (when it evolves)
void VoxelSpace::mutate(Genome& genome, double rate, Rng& rng) const {
  auto& g = std::get<VoxelGenome>(genome);
  const std::size_t n_cells = cells();
  const std::size_t n_table = enc_.evolve_table ? table_genes(enc_.materials) : 0;
  const std::size_t genes = n_cells + n_table + (enc_.omega.fixed() ? 0 : 1);
  const auto values = static_cast<std::int32_t>(enc_.materials + 1);   // empty or a material
  std::size_t last_cell = n_cells;
  for_mutated_genes(genes, rate, rng, [&](std::size_t i) {
    if (i < n_cells) {
      g.cells[i] = other_value(g.cells[i], values, rng);
      last_cell = i;
    } else if (i < n_cells + n_table) {
      mutate_table_gene(g.table, i - n_cells, enc_.ranges, enc_.sigma, rng);
    } else {
      g.omega = gaussian_step(g.omega, enc_.omega, enc_.sigma, rng);
    }
  });
  // emptied the grid: the last cell it emptied is filled again, with a random material
  if (!any_filled(g.cells))
    g.cells[last_cell] = static_cast<std::int32_t>(1 + uniform_below(rng, enc_.materials));
}

Genome VoxelSpace::crossover(const Genome& ga, const Genome& gb, Rng& rng) const {
  const auto& a = std::get<VoxelGenome>(ga);
  const auto& b = std::get<VoxelGenome>(gb);
  VoxelGenome child;
  child.cells = plane_crossover(a.cells, b.cells, enc_.dims, rng);
  if (!any_filled(child.cells)) child.cells = a.cells;   // both halves empty: a's cells
  child.table = enc_.evolve_table ? crossover_tables(a.table, b.table, rng) : a.table;
  child.omega = bernoulli(rng, 0.5) ? b.omega : a.omega;
  return child;
}

ModelSpec VoxelSpace::decode(const Genome& genome) const {
  const auto& g = std::get<VoxelGenome>(genome);
  return decode_grid(VoxelGrid{enc_.dims, g.cells}, g.table, g.omega, enc_.voxel, enc_.physics);
}

double VoxelSpace::distance(const Genome& ga, const Genome& gb) const {
  return fraction_different(std::get<VoxelGenome>(ga).cells, std::get<VoxelGenome>(gb).cells);
}

}  // namespace springbok
