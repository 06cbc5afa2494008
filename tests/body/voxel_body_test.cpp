// The voxel builder: shared nodes and springs, counts against the lattice
// primitive, placement, the largest face-connected piece, and the rule for
// springs shared by cells of different materials.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "body/material_table.hpp"
#include "body/voxel_body.hpp"
#include "core/model.hpp"
#include "core/primitives.hpp"

namespace springbok {
namespace {

VoxelGrid grid(std::array<int, 3> dims, std::vector<std::int32_t> cells) { return {dims, std::move(cells)}; }

ModelSpec build(const VoxelGrid& g, double h = 0.1) {
  ModelSpec spec;
  add_voxels(spec, g, notes_materials(), {h, 0.1});
  return spec;
}

TEST(VoxelBody, OneCellIsTheNotesCube) {
  const ModelSpec s = build(grid({1, 1, 1}, {1}));
  ASSERT_EQ(s.masses.size(), 8u);
  ASSERT_EQ(s.springs.size(), 28u);
  std::map<long, int> lengths;   // in units of 1e-6 m
  for (const auto& sp : s.springs) {
    ++lengths[std::lround(sp.rest * 1e6)];
    EXPECT_EQ(sp.k, 20000.0);   // bone
  }
  EXPECT_EQ(lengths[100000], 12);                                 // edges
  EXPECT_EQ(lengths[std::lround(0.1 * std::sqrt(2.0) * 1e6)], 12);  // face diagonals
  EXPECT_EQ(lengths[std::lround(0.1 * std::sqrt(3.0) * 1e6)], 4);   // body diagonals
}

TEST(VoxelBody, NeighboursShareAFace) {
  // two cells side by side: 12 nodes; 56 springs less the shared face's 4 edges and 2 diagonals
  const ModelSpec s = build(grid({2, 1, 1}, {1, 1}));
  EXPECT_EQ(s.masses.size(), 12u);
  EXPECT_EQ(s.springs.size(), 50u);
  // only an edge in common: 14 nodes, 56 - 1 springs
  const ModelSpec e = build(grid({2, 2, 1}, {1, 0, 0, 1}));
  EXPECT_EQ(e.masses.size(), 14u);
  EXPECT_EQ(e.springs.size(), 55u);
}

TEST(VoxelBody, FullBlockMatchesTheLatticePrimitive) {
  const ModelSpec s = build(grid({3, 3, 3}, std::vector<std::int32_t>(27, 2)));
  ModelSpec lattice;
  LatticeParams p;
  p.cells = {3, 3, 3};
  add_lattice(lattice, p);
  EXPECT_EQ(s.masses.size(), 64u);
  EXPECT_EQ(s.springs.size(), lattice.springs.size());
  EXPECT_EQ(s.springs.size(), 468u);
  EXPECT_EQ(validate(s), "");
}

TEST(VoxelBody, RestsOnTheGroundCentredOnTheAxis) {
  // an L of three cells, in the upper layer of a 3 x 2 x 2 grid
  std::vector<std::int32_t> cells(12, 0);
  cells[6] = cells[7] = cells[9] = 1;   // z = 1: (0,0), (1,0), (0,1)
  const ModelSpec s = build(grid({3, 2, 2}, cells));
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  for (const auto& m : s.masses)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], m.position[a]), hi[a] = std::max(hi[a], m.position[a]);
  EXPECT_DOUBLE_EQ(lo[2], 0.0);
  EXPECT_NEAR(hi[2], 0.1, 1e-15);
  EXPECT_NEAR(lo[0] + hi[0], 0.0, 1e-15);
  EXPECT_NEAR(lo[1] + hi[1], 0.0, 1e-15);
  EXPECT_NEAR(hi[0] - lo[0], 0.2, 1e-15);
}

TEST(LargestComponent, KeepsTheBiggestFaceConnectedPiece) {
  // x-row of 5: cells 0, 1 | gap | 3, 4 plus cell 4 of the next row above it
  std::vector<std::int32_t> cells(10, 0);
  cells[0] = cells[1] = 1;
  cells[3] = cells[4] = 2;
  cells[9] = 3;   // (4, 1): face neighbour of (4, 0)
  const VoxelGrid kept = largest_component(grid({5, 2, 1}, cells));
  EXPECT_EQ(kept.cells, (std::vector<std::int32_t>{0, 0, 0, 2, 2, 0, 0, 0, 0, 3}));
}

TEST(LargestComponent, EdgeContactDoesNotConnectAndTiesGoToTheLowestCell) {
  // a diagonal pair in a 2 x 2 x 1 grid: two pieces of one cell each
  const VoxelGrid kept = largest_component(grid({2, 2, 1}, {0, 1, 1, 0}));
  EXPECT_EQ(kept.cells, (std::vector<std::int32_t>{0, 1, 0, 0}));
  EXPECT_EQ(largest_component(grid({2, 1, 1}, {0, 0})).cells, (std::vector<std::int32_t>{0, 0}));
}

TEST(SharedMaterial, OneMaterialIsExactAndMixturesAverageTheMotion) {
  const MaterialTable t = notes_materials();   // bone, tissue, muscle, counter-phase muscle
  const std::int32_t muscle[] = {2, 2, 2};
  const SpringMaterial m = shared_material(muscle, t);
  EXPECT_EQ(m.k, 5000.0);
  EXPECT_EQ(m.amplitude, 0.25);
  EXPECT_EQ(m.phase, 0.0);

  const std::int32_t antagonists[] = {2, 3};
  const SpringMaterial a = shared_material(antagonists, t);
  EXPECT_EQ(a.k, 5000.0);
  EXPECT_LT(a.amplitude, 1e-15);   // the two motions cancel

  const std::int32_t bone_muscle[] = {0, 2};
  const SpringMaterial bm = shared_material(bone_muscle, t);
  EXPECT_EQ(bm.k, 12500.0);
  EXPECT_DOUBLE_EQ(bm.amplitude, 0.125);
  EXPECT_DOUBLE_EQ(bm.phase, 0.0);

  // quarter-phase muscles: the mean motion is at pi/4 with amplitude 0.25/sqrt(2)
  MaterialTable q = t;
  q.c[3] = 0.5 * std::numbers::pi;
  const SpringMaterial quarter = shared_material(antagonists, q);
  EXPECT_NEAR(quarter.amplitude, 0.25 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(quarter.phase, 0.25 * std::numbers::pi, 1e-15);
}

TEST(SharedMaterial, BuilderAppliesTheRuleToSharedSprings) {
  // bone next to muscle: the shared face's 6 springs are the mixture
  const ModelSpec s = build(grid({2, 1, 1}, {1, 3}));
  int bone = 0, muscle = 0, mixed = 0;
  for (const auto& sp : s.springs) {
    if (sp.k == 20000.0) ++bone;
    else if (sp.k == 5000.0) ++muscle;
    else if (sp.k == 12500.0) ++mixed;
  }
  EXPECT_EQ(bone, 22);
  EXPECT_EQ(muscle, 22);
  EXPECT_EQ(mixed, 6);
}

}  // namespace
}  // namespace springbok
