// Morphology and control, direct encoding: the genome is the grid's cell
// array, each cell empty or a material of an evolved table. The decoded body is
// the largest face-connected piece.
#pragma once

#include "body/genome_space.hpp"
#include "body/voxel_encoding.hpp"

namespace springbok {

class VoxelSpace final : public GenomeSpace {
 public:
  VoxelSpace(const GenomeConfig& genome, const BodyConfig& body, const PhysicsConfig& physics);

  std::string_view kind() const override { return "morphology (direct)"; }
  Genome random(Rng& rng) const override;
  std::string check(const Genome& g) const override;
  void mutate(Genome& g, double rate, Rng& rng) const override;
  Genome crossover(const Genome& a, const Genome& b, Rng& rng) const override;
  ModelSpec decode(const Genome& g) const override;
  double distance(const Genome& a, const Genome& b) const override;

  std::size_t cells() const { return enc_.cells(); }

 private:
  VoxelEncoding enc_;   // its grid is genome.grid
  double fill_;
};

// The spec of a grid with its material table, physics and omega: the largest
// piece of the grid, built by add_voxels. Shared with the sphere encoding.
ModelSpec decode_grid(const VoxelGrid& grid, const MaterialTable& table, double omega,
                      const VoxelBodyParams& voxel, const PhysicsConfig& physics);

}  // namespace springbok
