// Voxel bodies: a grid of cells, each empty or made of a material, built as a
// lattice of cubes that share vertices and springs. Used by the materials and
// morphology genomes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "body/genome.hpp"
#include "core/model_spec.hpp"
#include "core/primitives.hpp"

namespace springbok {

// Cells are empty (0) or hold material m (m + 1); x varies fastest, then y, then z.
struct VoxelGrid {
  std::array<int, 3> dims{1, 1, 1};   // cells along x, y, z
  std::vector<std::int32_t> cells;    // (nx ny nz)

  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i;
  }
  std::size_t occupied() const;
};

// The grid with only its largest face-connected set of occupied cells kept
// (cells sharing an edge or a corner only are not connected: such a joint
// would be a hinge of one or two springs). Between equally large sets, the
// one holding the lowest-numbered cell wins.
VoxelGrid largest_component(const VoxelGrid& grid);

struct VoxelBodyParams {
  double cell_size = 0.1;      // edge of a cell [m]
  double mass_per_node = 0.1;  // [kg]
  // every material's internal damping ratio: each spring gets the dashpot
  // that damps its two nodes at this ratio, 2 zeta sqrt(k m / 2) [-]
  double damping_ratio = 0.0;
};

// The material of a spring shared by several cells. One material: that
// material, exactly. Several: k is their mean, and the rest-length motion is
// the mean of theirs. L0 (1 + b_i sin(wt + c_i)) averages to
// L0 (1 + A sin wt + B cos wt) with A = mean b_i cos c_i, B = mean b_i sin c_i,
// so b = hypot(A, B) and c = atan2(B, A). A spring between a muscle cell and a
// counter-phase muscle cell therefore does not breathe, and one between bone
// and muscle breathes at half the muscle's amplitude.
SpringMaterial shared_material(std::span<const std::int32_t> materials, const MaterialTable& table);

// The site space of bodies cut from grids of these dimensions
// (ModelSpec::site_space): their nodes are the grid's corners.
std::uint64_t grid_site_space(const VoxelGrid& grid);

// Appends the occupied cells of `grid` (all of them: take largest_component
// first for a single body): a node at every corner of an occupied cell,
// numbered in increasing corner order (x fastest), and one spring for each
// distinct pair of corners of each occupied cell, in order of first appearance
// (cell by cell, corner pairs in a fixed order). The body rests on the ground:
// its lowest nodes at z = 0, its bounding box centred on x = y = 0. Appended
// to an empty spec, its nodes are named by their corners (MassSpec::site) in
// the grid's site space.
Appended add_voxels(ModelSpec& spec, const VoxelGrid& grid, const MaterialTable& table,
                    const VoxelBodyParams& params);

}  // namespace springbok
