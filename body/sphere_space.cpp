#include "body/sphere_space.hpp"

#include "body/cell_operators.hpp"
#include "body/distributions.hpp"
#include "body/voxel_space.hpp"

namespace springbok {

namespace {

void append(SphereGenome& to, const SphereGenome& from, std::size_t s) {
  to.x.push_back(from.x[s]);
  to.y.push_back(from.y[s]);
  to.z.push_back(from.z[s]);
  to.radius.push_back(from.radius[s]);
  to.material.push_back(from.material[s]);
}

void erase(SphereGenome& g, std::size_t s) {
  const auto at = static_cast<std::ptrdiff_t>(s);
  g.x.erase(g.x.begin() + at);
  g.y.erase(g.y.begin() + at);
  g.z.erase(g.z.begin() + at);
  g.radius.erase(g.radius.begin() + at);
  g.material.erase(g.material.begin() + at);
}

const double& centre_of(const SphereGenome& g, std::size_t s, int axis) {
  return axis == 0 ? g.x[s] : axis == 1 ? g.y[s] : g.z[s];
}

}  // namespace

SphereSpace::SphereSpace(const GenomeConfig& genome, const BodyConfig& body, const PhysicsConfig& physics)
    : enc_(genome.grid, genome, body, physics), radius_(genome.radius),
      centre_{Range{0.0, static_cast<double>(genome.grid[0])}, Range{0.0, static_cast<double>(genome.grid[1])},
              Range{0.0, static_cast<double>(genome.grid[2])}},
      min_spheres_(static_cast<std::size_t>(genome.min_spheres)),
      max_spheres_(static_cast<std::size_t>(genome.max_spheres)) {}

void SphereSpace::add_random_sphere(SphereGenome& g, Rng& rng) const {
  g.x.push_back(uniform_real(rng, centre_[0].lo, centre_[0].hi));
  g.y.push_back(uniform_real(rng, centre_[1].lo, centre_[1].hi));
  g.z.push_back(uniform_real(rng, centre_[2].lo, centre_[2].hi));
  g.radius.push_back(uniform_real(rng, radius_.lo, radius_.hi));
  g.material.push_back(static_cast<std::int32_t>(uniform_below(rng, enc_.materials)));
}

Genome SphereSpace::random(Rng& rng) const {
  SphereGenome g;
  g.table = starting_table(enc_.materials, enc_.ranges, rng);
  const auto n = static_cast<std::size_t>(uniform_int(rng, static_cast<std::int64_t>(min_spheres_),
                                                      static_cast<std::int64_t>(max_spheres_)));
  for (std::size_t s = 0; s < n; ++s) add_random_sphere(g, rng);
  g.omega = uniform_real(rng, enc_.omega.lo, enc_.omega.hi);
  return g;
}

std::string SphereSpace::check(const Genome& genome) const {
  const auto* g = std::get_if<SphereGenome>(&genome);
  if (!g) return "not a sphere morphology genome";
  if (auto problem = check_table(g->table, enc_.materials, enc_.ranges); !problem.empty()) return problem;
  const std::size_t n = g->x.size();
  if (g->y.size() != n || g->z.size() != n || g->radius.size() != n || g->material.size() != n)
    return "sphere fields of different lengths";
  if (n < min_spheres_ || n > max_spheres_)
    return std::to_string(n) + " spheres, outside [" + std::to_string(min_spheres_) + ", " +
           std::to_string(max_spheres_) + "]";
  for (std::size_t s = 0; s < n; ++s) {
    const std::string who = "sphere " + std::to_string(s);
    for (int axis = 0; axis < 3; ++axis)
      if (!centre_[axis].contains(centre_of(*g, s, axis)))
        return out_of_range(who + ": centre " + "xyz"[axis], centre_of(*g, s, axis), centre_[axis]);
    if (!radius_.contains(g->radius[s])) return out_of_range(who + ": radius", g->radius[s], radius_);
    if (g->material[s] < 0 || static_cast<std::size_t>(g->material[s]) >= enc_.materials)
      return who + ": material " + std::to_string(g->material[s]) + " is not in the table of " +
             std::to_string(enc_.materials);
  }
  if (!enc_.omega.contains(g->omega)) return out_of_range("omega", g->omega, enc_.omega);
  return {};
}

// genes: x, y, z, radius, material of each sphere; the table's (when it
// evolves); omega (when it evolves); last, one structural gene that adds or
// removes a sphere (last, so that it does not renumber genes still to come)
void SphereSpace::mutate(Genome& genome, double rate, Rng& rng) const {
  auto& g = std::get<SphereGenome>(genome);
  const std::size_t n_sphere = 5 * g.x.size();
  const std::size_t n_table = enc_.evolve_table ? table_genes(enc_.materials) : 0;
  const std::size_t n_omega = enc_.omega.fixed() ? 0 : 1;
  const std::size_t genes = n_sphere + n_table + n_omega + 1;
  const auto n_materials = static_cast<std::int32_t>(enc_.materials);
  for_mutated_genes(genes, rate, rng, [&](std::size_t i) {
    if (i < n_sphere) {
      const std::size_t s = i / 5;
      switch (i % 5) {
        case 0: g.x[s] = gaussian_step(g.x[s], centre_[0], enc_.sigma, rng); break;
        case 1: g.y[s] = gaussian_step(g.y[s], centre_[1], enc_.sigma, rng); break;
        case 2: g.z[s] = gaussian_step(g.z[s], centre_[2], enc_.sigma, rng); break;
        case 3: g.radius[s] = gaussian_step(g.radius[s], radius_, enc_.sigma, rng); break;
        default: g.material[s] = other_value(g.material[s], n_materials, rng); break;
      }
    } else if (i < n_sphere + n_table) {
      mutate_table_gene(g.table, i - n_sphere, enc_.ranges, enc_.sigma, rng);
    } else if (i < n_sphere + n_table + n_omega) {
      g.omega = gaussian_step(g.omega, enc_.omega, enc_.sigma, rng);
    } else if (min_spheres_ < max_spheres_) {
      const std::size_t n = g.x.size();
      const bool add = n == min_spheres_ || (n < max_spheres_ && bernoulli(rng, 0.5));
      if (add)
        add_random_sphere(g, rng);
      else
        erase(g, static_cast<std::size_t>(uniform_below(rng, n)));
    }
  });
}

// spatial crossover: a random plane across a random axis; a's spheres whose
// centres lie below it, b's above, topped up from a's others to the minimum
// count and cut at the maximum
Genome SphereSpace::crossover(const Genome& ga, const Genome& gb, Rng& rng) const {
  const auto& a = std::get<SphereGenome>(ga);
  const auto& b = std::get<SphereGenome>(gb);
  const auto axis = static_cast<int>(uniform_below(rng, 3));
  const double cut = uniform_real(rng, centre_[axis].lo, centre_[axis].hi);
  SphereGenome child;
  for (std::size_t s = 0; s < a.x.size(); ++s)
    if (centre_of(a, s, axis) < cut) append(child, a, s);
  for (std::size_t s = 0; s < b.x.size(); ++s)
    if (centre_of(b, s, axis) >= cut) append(child, b, s);
  for (std::size_t s = 0; s < a.x.size() && child.x.size() < min_spheres_; ++s)
    if (centre_of(a, s, axis) >= cut) append(child, a, s);
  while (child.x.size() > max_spheres_) erase(child, child.x.size() - 1);
  child.table = enc_.evolve_table ? crossover_tables(a.table, b.table, rng) : a.table;
  child.omega = bernoulli(rng, 0.5) ? b.omega : a.omega;
  return child;
}

VoxelGrid SphereSpace::paint(const SphereGenome& g) const {
  VoxelGrid grid;
  grid.dims = enc_.dims;
  grid.cells.assign(enc_.cells(), 0);
  for (int k = 0; k < enc_.dims[2]; ++k)
    for (int j = 0; j < enc_.dims[1]; ++j)
      for (int i = 0; i < enc_.dims[0]; ++i) {
        const double px = i + 0.5, py = j + 0.5, pz = k + 0.5;
        double best = 2.0;   // (d/r)^2 of the winning sphere; a cell inside has <= 1
        std::int32_t material = -1;
        for (std::size_t s = 0; s < g.x.size(); ++s) {
          const double dx = px - g.x[s], dy = py - g.y[s], dz = pz - g.z[s];
          const double ratio = (dx * dx + dy * dy + dz * dz) / (g.radius[s] * g.radius[s]);
          if (ratio <= 1.0 && ratio < best) {
            best = ratio;
            material = g.material[s];
          }
        }
        grid.cells[grid.index(i, j, k)] = material + 1;
      }
  return grid;
}

ModelSpec SphereSpace::decode(const Genome& genome) const {
  const auto& g = std::get<SphereGenome>(genome);
  return decode_grid(paint(g), g.table, g.omega, enc_.voxel, enc_.physics);
}

double SphereSpace::distance(const Genome& ga, const Genome& gb) const {
  return fraction_different(paint(std::get<SphereGenome>(ga)).cells, paint(std::get<SphereGenome>(gb)).cells);
}

}  // namespace springbok
