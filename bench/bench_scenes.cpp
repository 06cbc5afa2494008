#include "bench/bench_scenes.hpp"

#include <cmath>
#include <stdexcept>

#include "body/material_table.hpp"
#include "body/voxel_body.hpp"
#include "core/primitives.hpp"

namespace springbok::bench {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SplitMix64::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double SplitMix64::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

ModelSpec notes_physics() {
  ModelSpec spec;
  spec.sim.dt = 1e-4;
  spec.sim.duration = 1.0;
  spec.sim.integrator = Integrator::symplectic_euler;
  spec.sim.gravity = {0.0, 0.0, -9.81};
  spec.sim.damping = 0.999;
  spec.sim.drag = 0.0;
  spec.sim.omega = 6.283185307179586;  // one breath per second
  spec.ground.enabled = true;
  spec.ground.stiffness = 100000.0;
  spec.ground.mu_s = 1.0;
  spec.ground.mu_k = 0.8;
  spec.ground.normal = FrictionNormal::applied;
  return spec;
}

void vary_springs(ModelSpec& spec, std::size_t first, std::size_t count, const Variation& v,
                  std::uint64_t seed) {
  SplitMix64 rng(seed);
  for (std::size_t s = first; s < first + count; ++s) {
    SpringSpec& sp = spec.springs.at(s);
    // always three draws per spring, so the ranges can change independently
    const double k = rng.uniform(v.k_lo, v.k_hi);
    const double b = rng.uniform(v.b_lo, v.b_hi);
    const double c = rng.uniform(v.c_lo, v.c_hi);
    sp.k = k;
    sp.amplitude = b;
    sp.phase = c;
  }
}

void relax_springs(ModelSpec& spec) {
  for (auto& sp : spec.springs) {
    const Vec3& a = spec.masses.at(sp.a).position;
    const Vec3& b = spec.masses.at(sp.b).position;
    const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
    const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
    sp.rest = length / (1.0 + sp.amplitude * std::sin(sp.phase));
  }
}

ModelSpec resting_lattice(int cells, std::uint64_t seed) {
  if (cells < 1) throw std::invalid_argument("resting_lattice: cells must be >= 1");
  ModelSpec spec = notes_physics();
  LatticeParams p;
  p.cells = {cells, cells, cells};
  p.cell_size = 0.1;
  p.mass_per_node = 0.1;
  p.center = {0.0, 0.0, 0.5 * cells * p.cell_size - kPressDepth};
  p.material.k = 10000.0;
  const Appended added = add_lattice(spec, p);
  vary_springs(spec, added.first_spring, added.spring_count, Variation{}, seed);
  relax_springs(spec);
  return spec;
}

ModelSpec single_cube() { return resting_lattice(1, 1); }
ModelSpec lattice_3() { return resting_lattice(3, 3); }
ModelSpec lattice_10() { return resting_lattice(10, 10); }
ModelSpec lattice_20() { return resting_lattice(20, 20); }

std::vector<ModelSpec> batch_3(std::size_t robots) {
  std::vector<ModelSpec> out;
  out.reserve(robots);
  Variation v;
  v.k_lo = 5000.0;
  v.k_hi = 15000.0;
  for (std::size_t r = 0; r < robots; ++r) {
    ModelSpec spec = resting_lattice(3, 0);
    vary_springs(spec, 0, spec.springs.size(), v, 1000 + r);
    relax_springs(spec);
    out.push_back(std::move(spec));
  }
  return out;
}

std::vector<ModelSpec> morphologies(int side, std::size_t robots) {
  if (side < 1) throw std::invalid_argument("morphologies: side must be >= 1");
  const auto cells = static_cast<std::size_t>(side) * static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
  SplitMix64 rng(side == 3 ? 27 : 27 + static_cast<std::uint64_t>(side));
  VoxelGrid parent;
  parent.dims = {side, side, side};
  parent.cells.assign(cells, 0);
  for (std::size_t c = 0; c < cells; ++c) parent.cells[c] = 1 + static_cast<std::int32_t>(rng.next() % 4);
  // 5 of every 27 cells empty and up to 2 of every 27 flipped, as on the 3x3x3 grid
  for (std::size_t empty = 0; empty < 5 * cells / 27;) {
    const std::size_t c = rng.next() % cells;
    if (parent.cells[c] != 0) parent.cells[c] = 0, ++empty;
  }
  const std::uint64_t most_flips = 2 * cells / 27;
  const MaterialTable table = notes_materials();
  std::vector<ModelSpec> out;
  for (std::size_t r = 0; r < robots; ++r) {
    VoxelGrid body = parent;
    for (std::uint64_t flips = rng.next() % (most_flips + 1); flips > 0; --flips) {
      const std::size_t c = rng.next() % cells;
      body.cells[c] = body.cells[c] != 0 ? 0 : 1 + static_cast<std::int32_t>(rng.next() % 4);
    }
    ModelSpec spec = notes_physics();
    add_voxels(spec, largest_component(body), table, VoxelBodyParams{});
    for (MassSpec& m : spec.masses) m.position[2] -= kPressDepth;
    out.push_back(std::move(spec));
  }
  return out;
}

ModelSpec bouncing_cube() {
  ModelSpec spec = notes_physics();
  spec.sim.damping = 1.0;
  CubeParams cube;
  cube.center = {0.0, 0.0, 0.35};
  cube.size = 0.1;
  cube.mass = 0.8;
  cube.material.k = 10000.0;
  add_cube(spec, cube);
  return spec;
}

std::string variant_name(Variant v) {
  switch (v) {
    case Variant::all_on: return "all_on";
    case Variant::free_flight: return "free_flight";
    case Variant::ground_no_friction: return "ground_no_friction";
    case Variant::no_breathing: return "no_breathing";
    case Variant::no_damping: return "no_damping";
    case Variant::drag_on: return "drag_on";
    case Variant::cables_on: return "cables_on";
    case Variant::dashpots_on: return "dashpots_on";
  }
  return "unknown";
}

std::string variant_description(Variant v) {
  switch (v) {
    case Variant::all_on: return "all on (ground, friction, breathing, damping)";
    case Variant::free_flight: return "free flight (no ground, no gravity)";
    case Variant::ground_no_friction: return "ground without friction";
    case Variant::no_breathing: return "no breathing (b = 0)";
    case Variant::no_damping: return "no damping (d = 1)";
    case Variant::drag_on: return "all on + drag (c = 0.5)";
    case Variant::cables_on: return "all on + cables (1 spring in 4)";
    case Variant::dashpots_on: return "all on + dashpots (c = 2 N s/m, damping ratio 0.045)";
  }
  return "unknown";
}

ModelSpec apply_variant(ModelSpec spec, Variant v) {
  switch (v) {
    case Variant::all_on: break;
    case Variant::free_flight:
      spec.ground.enabled = false;
      spec.sim.gravity = {0.0, 0.0, 0.0};
      break;
    case Variant::ground_no_friction:
      spec.ground.mu_s = 0.0;
      spec.ground.mu_k = 0.0;
      break;
    case Variant::no_breathing:
      for (auto& s : spec.springs) s.amplitude = 0.0;
      relax_springs(spec);
      break;
    case Variant::no_damping: spec.sim.damping = 1.0; break;
    case Variant::drag_on: spec.sim.drag = 0.5; break;
    case Variant::cables_on:
      for (std::size_t s = 0; s < spec.springs.size(); s += 4) spec.springs[s].cable = true;
      break;
    case Variant::dashpots_on:
      for (auto& s : spec.springs) s.dashpot = 2.0;
      break;
  }
  return spec;
}

ModelSpec lattice_10(Variant v) { return apply_variant(lattice_10(), v); }

}  // namespace springbok::bench
