// Building blocks that append masses and springs to a ModelSpec: a cube, a
// lattice of cubes sharing vertices and springs, and a regular tetrahedron.
#pragma once

#include <array>
#include <cstddef>

#include "core/model_spec.hpp"

namespace springbok {

struct CubeParams {
  Vec3 center{0.0, 0.0, 0.05};   // [m]
  double size = 0.1;             // edge length [m]
  double mass = 0.8;             // total, split evenly over the 8 corners [kg]
  Vec3 velocity{0.0, 0.0, 0.0};  // [m/s]
  SpringMaterial material;
};

struct LatticeParams {
  Vec3 center{0.0, 0.0, 0.2};                 // [m]
  std::array<int, 3> cells{3, 3, 3};          // cubes along x, y, z
  double cell_size = 0.1;                     // [m]
  double mass_per_node = 0.1;                 // [kg]
  Vec3 velocity{0.0, 0.0, 0.0};               // [m/s]
  SpringMaterial material;
};

struct TetrahedronParams {
  Vec3 center{0.0, 0.0, 0.05};   // centroid [m]
  double size = 0.1;             // edge length [m]
  double mass = 0.4;             // total, split over the 4 vertices [kg]
  Vec3 velocity{0.0, 0.0, 0.0};  // [m/s]
  SpringMaterial material;
};

// Index range [first, first + count) of what a primitive appended.
struct Appended {
  std::size_t first_mass = 0, mass_count = 0;
  std::size_t first_spring = 0, spring_count = 0;
};

// 8 corners, 28 springs: 12 edges, 12 face diagonals, 4 body diagonals.
Appended add_cube(ModelSpec& spec, const CubeParams& p);

// (nx+1)(ny+1)(nz+1) nodes; each cube's 28 springs, shared with its neighbours
// where they coincide (edges and face diagonals appear once).
Appended add_lattice(ModelSpec& spec, const LatticeParams& p);

// How many masses and springs add_lattice makes of `cells`, without making them.
double lattice_masses(const std::array<int, 3>& cells);
double lattice_springs(const std::array<int, 3>& cells);

// Bytes a run of `springs` springs on `masses` masses takes at its peak, all
// told (spec, model, state, scratch, trajectory buffers): the peak resident
// size of `springbok simulate` on 20^3 to 60^3-cell lattices, 600 to 950
// bytes a spring, rounded up.
inline double simulation_bytes(double masses, double springs) { return 1000.0 * springs + 200.0 * masses; }

// 4 vertices, 6 springs; one face rests horizontal at the bottom.
Appended add_tetrahedron(ModelSpec& spec, const TetrahedronParams& p);

}  // namespace springbok
