// What the three voxel genome spaces (materials, direct and sphere morphology)
// are configured with alike: a grid of cells coloured from a material table
// that may evolve, a global omega, and the cell geometry and physics of every
// decoded body.
#pragma once

#include <array>
#include <cstddef>

#include "body/genome_config.hpp"
#include "body/material_table.hpp"
#include "body/voxel_body.hpp"

namespace springbok {

struct VoxelEncoding {
  VoxelEncoding(const std::array<int, 3>& grid, const GenomeConfig& genome, const BodyConfig& body,
                const PhysicsConfig& physics_config)
      : dims(grid), materials(static_cast<std::size_t>(genome.materials)), evolve_table(genome.evolve_table),
        ranges{genome.k, genome.b, genome.c}, omega(genome.omega), sigma(genome.sigma),
        voxel{body.cell_size, body.mass_per_node, genome.damping_ratio}, physics(physics_config) {}

  std::size_t cells() const { return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]; }

  std::array<int, 3> dims;
  std::size_t materials;   // the table's size
  bool evolve_table;
  MaterialRanges ranges;
  Range omega;
  double sigma;
  VoxelBodyParams voxel;
  PhysicsConfig physics;
};

}  // namespace springbok
