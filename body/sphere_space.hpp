// Morphology and control, sphere encoding: a handful of spheres, each with a
// centre, a radius and a material; a cell of the grid takes the material of
// the sphere it lies in and is empty where none reaches. Bodies come out
// blobby and connected, and a genome of a few dozen numbers spans the grid.
#pragma once

#include "body/genome_space.hpp"
#include "body/voxel_encoding.hpp"

namespace springbok {

class SphereSpace final : public GenomeSpace {
 public:
  SphereSpace(const GenomeConfig& genome, const BodyConfig& body, const PhysicsConfig& physics);

  std::string_view kind() const override { return "morphology (spheres)"; }
  Genome random(Rng& rng) const override;
  std::string check(const Genome& g) const override;
  void mutate(Genome& g, double rate, Rng& rng) const override;
  Genome crossover(const Genome& a, const Genome& b, Rng& rng) const override;
  ModelSpec decode(const Genome& g) const override;
  double distance(const Genome& a, const Genome& b) const override;

  // The grid a genome paints, before the largest piece is taken. A cell lies
  // in a sphere when its centre does; of several, the one with the smallest
  // d/r wins (then the lower index), so the spheres' order does not matter.
  VoxelGrid paint(const SphereGenome& g) const;

 private:
  void add_random_sphere(SphereGenome& g, Rng& rng) const;

  VoxelEncoding enc_;   // its grid is genome.grid
  Range radius_;
  std::array<Range, 3> centre_;   // [0, n] along each axis [cells]
  std::size_t min_spheres_, max_spheres_;
};

}  // namespace springbok
