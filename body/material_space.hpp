// Materials on a fixed voxel body (indirect encoding): every cell of a block
// of cells names one material of a small table, and the table evolves too.
#pragma once

#include "body/genome_space.hpp"
#include "body/voxel_encoding.hpp"

namespace springbok {

class MaterialSpace final : public GenomeSpace {
 public:
  MaterialSpace(const GenomeConfig& genome, const BodyConfig& body, const PhysicsConfig& physics);

  std::string_view kind() const override { return "materials"; }
  Genome random(Rng& rng) const override;
  std::string check(const Genome& g) const override;
  void mutate(Genome& g, double rate, Rng& rng) const override;
  Genome crossover(const Genome& a, const Genome& b, Rng& rng) const override;
  ModelSpec decode(const Genome& g) const override;
  double distance(const Genome& a, const Genome& b) const override;

  std::size_t cells() const { return enc_.cells(); }

 private:
  VoxelEncoding enc_;   // its grid is body.cells
};

}  // namespace springbok
