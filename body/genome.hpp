// The genomes, as plain structs of vectors of doubles and ints: what a run file
// or a message stores. Their meaning (ranges, operators, decoding into a
// ModelSpec) lives in the genome spaces (genome_space.hpp).
#pragma once

#include <cstdint>
#include <numbers>
#include <variant>
#include <vector>

namespace springbok {

// A table of materials; a material is a (k, b, c) triple applied to springs.
struct MaterialTable {
  std::vector<double> k;   // stiffness [N/m] (n_materials)
  std::vector<double> b;   // breathing amplitude [-] (n_materials)
  std::vector<double> c;   // breathing phase [rad] (n_materials)

  std::size_t size() const { return k.size(); }
};

// Gait for a fixed body (direct encoding): one (k, b, c) per spring of the
// body, in the body's spring order, and the breathing frequency.
struct GaitGenome {
  std::vector<double> k;   // [N/m] (n_springs)
  std::vector<double> b;   // [-] (n_springs)
  std::vector<double> c;   // [rad] (n_springs)
  double omega = 2.0 * std::numbers::pi;   // [rad/s]
};

// Materials on a fixed voxel body (indirect encoding): each cell of the body
// names a material of a small evolved table.
struct MaterialGenome {
  MaterialTable table;
  std::vector<std::int32_t> cell_material;   // index into table (n_body_cells)
  double omega = 2.0 * std::numbers::pi;     // [rad/s]
};

// Morphology and control, direct: every cell of the grid is empty (0) or holds
// material m (m + 1); x varies fastest, then y, then z.
struct VoxelGenome {
  MaterialTable table;
  std::vector<std::int32_t> cells;           // (nx ny nz)
  double omega = 2.0 * std::numbers::pi;     // [rad/s]
};

// Morphology and control, spheres: a cell takes the material of the sphere it
// lies in (the one whose surface is relatively farthest, d/r smallest, when
// several overlap), and is empty when it lies in none. Centres and radii are in
// cell units: the grid spans [0, nx] x [0, ny] x [0, nz].
struct SphereGenome {
  MaterialTable table;
  std::vector<double> x, y, z;               // centre [cells] (n_spheres)
  std::vector<double> radius;                // [cells] (n_spheres)
  std::vector<std::int32_t> material;        // index into table (n_spheres)
  double omega = 2.0 * std::numbers::pi;     // [rad/s]
};

// Morphology and control, CPPN: a small feed-forward network over a cell's
// position (x, y, z, distance from the grid's centre, a bias input) whose
// outputs say whether the cell is filled and with which material
// (body/cppn.hpp). Nodes and links carry innovation numbers, so that two
// genomes' networks align gene by gene in crossover.
struct CppnGenome {
  MaterialTable table;
  // the nodes other than the inputs: the outputs first (ids in output order),
  // then the hidden nodes
  std::vector<std::uint64_t> node_id;
  std::vector<std::int32_t> node_activation;   // a CppnActivation
  // the links, each with the innovation number of its (from, to) pair
  std::vector<std::uint64_t> link_innovation, link_from, link_to;
  std::vector<double> link_weight;
  std::vector<std::uint8_t> link_enabled;      // 0: disabled by a node inserted on it
  double omega = 2.0 * std::numbers::pi;       // [rad/s]
};

using Genome = std::variant<GaitGenome, MaterialGenome, VoxelGenome, SphereGenome, CppnGenome>;

}  // namespace springbok
