// Morphology and control, CPPN encoding (Cheney, MacCurdy, Clune and Lipson
// 2013): a network of sine, Gaussian, sigmoid, linear and absolute-value
// nodes (body/cppn.hpp) is asked, at each cell's centre, for a presence
// output and one output per material; a cell is filled when its presence is
// positive, with the material of the largest material output. Bodies come out
// regular (symmetries, repetitions) whatever the grid's size, and the genome
// grows with the pattern's complexity, not with the grid.
//
// Genes, as mutation sees them: each link's weight, each node's activation,
// the table's (when it evolves), omega (when it evolves), then two structural
// genes: add a link (between two unlinked nodes, keeping the network acyclic)
// and add a node (on an enabled link, which it disables: from -> new with
// weight 1, new -> to with the old weight, the new node linear, so the
// network computes what it did). Crossover aligns the parents' genes by
// innovation number: matching genes come from either parent, the others from
// the first, whose structure the child keeps (NEAT gives the disjoint genes to
// the fitter parent; the GA's first parent is a tournament winner too).
#pragma once

#include "body/genome_space.hpp"
#include "body/voxel_encoding.hpp"

namespace springbok {

class CppnSpace final : public GenomeSpace {
 public:
  CppnSpace(const GenomeConfig& genome, const BodyConfig& body, const PhysicsConfig& physics);

  std::string_view kind() const override { return "morphology (cppn)"; }
  Genome random(Rng& rng) const override;
  std::string check(const Genome& g) const override;
  void mutate(Genome& g, double rate, Rng& rng) const override;
  Genome crossover(const Genome& a, const Genome& b, Rng& rng) const override;
  ModelSpec decode(const Genome& g) const override;
  double distance(const Genome& a, const Genome& b) const override;

  // The grid a genome paints, before the largest piece is taken. When no
  // cell's presence is positive, the cell where it is largest is filled, so
  // every genome has a body.
  VoxelGrid paint(const CppnGenome& g) const;

  // the presence output and one per material
  std::size_t outputs() const { return 1 + enc_.materials; }

  // The two structural mutations, as mutate() applies them; each leaves g
  // unchanged when it has nothing to add.
  void add_link(CppnGenome& g, Rng& rng) const;
  void add_node(CppnGenome& g, Rng& rng) const;

 private:
  VoxelEncoding enc_;   // its grid is genome.grid
  Range weight_;
  std::size_t max_hidden_;
};

}  // namespace springbok
