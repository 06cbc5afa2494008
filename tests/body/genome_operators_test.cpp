// Property tests: for every genome kind, random genomes are valid, and
// mutation and crossover keep them valid, over many random genomes, rates and
// chains of operations. check() catches broken genomes.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "../evolution/fixtures.hpp"
#include "body/cell_operators.hpp"
#include "body/gait_space.hpp"
#include "body/genome_space.hpp"
#include "evolution/config.hpp"

namespace springbok {
namespace {

struct Kind {
  std::string name;
  EvolutionConfig config;
};

std::vector<Kind> kinds() {
  std::vector<Kind> out;
  EvolutionConfig gait = default_config();
  gait.genome.kind = GenomeKind::gait;
  gait.genome.omega = {3.0, 9.0};
  gait.body.cells = {2, 1, 1};
  out.push_back({"gait", gait});

  EvolutionConfig materials = default_config();
  materials.genome.kind = GenomeKind::materials;
  materials.genome.materials = 5;
  materials.body.cells = {3, 2, 2};
  out.push_back({"materials", materials});

  EvolutionConfig direct = default_config();
  direct.genome.kind = GenomeKind::morphology;
  direct.genome.grid = {4, 3, 3};
  direct.genome.fill = 0.1;   // sparse, so that mutation often empties the grid
  out.push_back({"direct", direct});

  EvolutionConfig fixed_table = direct;
  fixed_table.genome.evolve_table = false;
  fixed_table.genome.grid = {1, 1, 1};   // one cell: every mutation of it empties the grid
  out.push_back({"single_cell", fixed_table});

  EvolutionConfig spheres = default_config();
  spheres.genome.kind = GenomeKind::morphology;
  spheres.genome.encoding = MorphologyEncoding::spheres;
  spheres.genome.grid = {5, 4, 3};
  spheres.genome.min_spheres = 1;
  spheres.genome.max_spheres = 4;
  out.push_back({"spheres", spheres});

  EvolutionConfig cppn = default_config();
  cppn.genome.kind = GenomeKind::morphology;
  cppn.genome.encoding = MorphologyEncoding::cppn;
  cppn.genome.grid = {4, 3, 5};
  cppn.genome.materials = 3;
  cppn.genome.hidden_nodes = 6;   // chains of mutations reach the limit
  cppn.genome.omega = {3.0, 9.0};
  out.push_back({"cppn", cppn});
  return out;
}

class Operators : public ::testing::TestWithParam<Kind> {
 protected:
  std::unique_ptr<GenomeSpace> space() const {
    const auto& c = GetParam().config;
    EXPECT_FALSE(validate(c).has_value()) << validate(c)->field << ": " << validate(c)->problem;
    return make_genome_space(c.genome, c.body, c.physics);
  }
};

TEST_P(Operators, RandomGenomesAreValid) {
  const auto s = space();
  for (std::uint32_t i = 0; i < 500; ++i) {
    Rng rng({1, 0, 0, i, Stream::initial});
    const Genome g = s->random(rng);
    ASSERT_EQ(s->check(g), "") << "genome " << i;
  }
}

TEST_P(Operators, MutationKeepsGenomesValidAndChangesThem) {
  const auto s = space();
  for (const double rate : {0.0, 0.05, 0.5, 1.0})
    for (std::uint32_t i = 0; i < 200; ++i) {
      Rng init({2, 0, 0, i, Stream::initial});
      Genome g = s->random(init);
      Rng rng({2, 0, 1, i, Stream::mutation});
      for (int step = 0; step < 20; ++step) {
        const auto before = test::genome_bits(g);
        s->mutate(g, rate, rng);
        ASSERT_EQ(s->check(g), "") << "rate " << rate << " genome " << i << " step " << step;
        // a single cell has nothing else to be; a sphere added and one
        // removed, or a cppn's structural gene with nothing to add, may
        // leave the genome as it was
        if (GetParam().name != "single_cell" && GetParam().name != "spheres" && GetParam().name != "cppn") {
          EXPECT_NE(test::genome_bits(g), before) << "rate " << rate << " genome " << i << " step " << step;
        }
      }
    }
}

TEST_P(Operators, CrossoverOfValidGenomesIsValid) {
  const auto s = space();
  for (std::uint32_t i = 0; i < 300; ++i) {
    Rng ra({3, 0, 0, i, Stream::initial}), rb({3, 1, 0, i, Stream::initial});
    Genome a = s->random(ra), b = s->random(rb);
    Rng mut({3, 0, 1, i, Stream::mutation});
    s->mutate(a, 0.3, mut);   // parents that have been varied already
    Rng cross({3, 0, 1, i, Stream::crossover});
    const Genome child = s->crossover(a, b, cross);
    ASSERT_EQ(s->check(child), "") << "pair " << i;
    // a genome crossed with itself is itself (the sphere encoding may reorder
    // its spheres, which paints the same body)
    const Genome self = s->crossover(a, a, cross);
    EXPECT_EQ(test::spec_bits(s->decode(self)), test::spec_bits(s->decode(a)));
  }
}

TEST_P(Operators, DistanceIsAMetricInTheUnitInterval) {
  const auto s = space();
  Rng ra({4, 0, 0, 0, Stream::initial}), rb({4, 0, 0, 1, Stream::initial});
  const Genome a = s->random(ra), b = s->random(rb);
  EXPECT_EQ(s->distance(a, a), 0.0);
  EXPECT_EQ(s->distance(a, b), s->distance(b, a));
  EXPECT_GE(s->distance(a, b), 0.0);
  EXPECT_LE(s->distance(a, b), 1.0);
}

TEST_P(Operators, OperatorsArePureGivenTheirStreams) {
  const auto s = space();
  Rng r1({5, 0, 0, 0, Stream::initial}), r2({5, 0, 0, 0, Stream::initial});
  Genome a = s->random(r1), b = s->random(r2);
  ASSERT_EQ(test::genome_bits(a), test::genome_bits(b));
  Rng m1({5, 0, 1, 0, Stream::mutation}), m2({5, 0, 1, 0, Stream::mutation});
  s->mutate(a, 0.2, m1);
  s->mutate(b, 0.2, m2);
  EXPECT_EQ(test::genome_bits(a), test::genome_bits(b));
}

INSTANTIATE_TEST_SUITE_P(EveryKind, Operators, ::testing::ValuesIn(kinds()),
                         [](const ::testing::TestParamInfo<Kind>& info) { return info.param.name; });

// ---------------------------------------------------------------- check() catches broken genomes

TEST(GenomeCheck, CatchesBrokenGenomes) {
  const auto all = kinds();
  const auto space_of = [&](std::size_t i) {
    return make_genome_space(all[i].config.genome, all[i].config.body, all[i].config.physics);
  };
  Rng rng({6, 0, 0, 0, Stream::initial});

  const auto gait = space_of(0);
  auto g = std::get<GaitGenome>(gait->random(rng));
  auto bad = g;
  bad.k[3] = 1e9;
  EXPECT_NE(gait->check(bad).find("spring 3: k"), std::string::npos) << gait->check(bad);
  bad = g;
  bad.c.pop_back();
  EXPECT_NE(gait->check(bad), "");
  bad = g;
  bad.omega = 20.0;
  EXPECT_NE(gait->check(bad).find("omega"), std::string::npos);
  EXPECT_NE(gait->check(MaterialGenome{}), "");

  const auto materials = space_of(1);
  auto m = std::get<MaterialGenome>(materials->random(rng));
  m.cell_material[0] = 5;   // the table has 5 materials: 0..4
  EXPECT_NE(materials->check(m).find("cell 0"), std::string::npos);

  const auto direct = space_of(2);
  auto v = std::get<VoxelGenome>(direct->random(rng));
  std::fill(v.cells.begin(), v.cells.end(), 0);
  EXPECT_EQ(direct->check(v), "no filled cell");
  v.cells[0] = 9;
  EXPECT_NE(direct->check(v), "");

  const auto spheres = space_of(4);
  auto sp = std::get<SphereGenome>(spheres->random(rng));
  auto too_big = sp;
  too_big.radius[0] = 10.0;
  EXPECT_NE(spheres->check(too_big).find("radius"), std::string::npos);
  auto none = sp;
  none.x.clear(), none.y.clear(), none.z.clear(), none.radius.clear(), none.material.clear();
  EXPECT_NE(spheres->check(none), "");
  auto outside = sp;
  outside.z[0] = 3.5;   // the grid is 3 cells tall
  EXPECT_NE(spheres->check(outside).find("centre z"), std::string::npos);
}

// the default config's gait genomes
std::unique_ptr<GenomeSpace> gait_space() {
  EvolutionConfig c = default_config();
  c.genome.kind = GenomeKind::gait;
  return make_genome_space(c.genome, c.body, c.physics);
}

TEST(GaitMutation, RateZeroChangesExactlyOneGene) {
  const auto s = gait_space();
  for (std::uint32_t i = 0; i < 100; ++i) {
    Rng init({7, 0, 0, i, Stream::initial}), rng({7, 0, 1, i, Stream::mutation});
    Genome g = s->random(init);
    const auto before = test::genome_bits(g);
    s->mutate(g, 0.0, rng);
    const auto after = test::genome_bits(g);
    int changed = 0;
    for (std::size_t w = 0; w < before.size(); ++w) changed += before[w] != after[w];
    EXPECT_EQ(changed, 1) << i;
  }
}

TEST(GaitMutation, RateOneChangesEverySpringGene) {
  const auto s = gait_space();
  for (std::uint32_t i = 0; i < 20; ++i) {
    Rng init({7, 0, 0, i, Stream::initial}), rng({7, 0, 1, i, Stream::mutation});
    Genome g = s->random(init);
    const GaitGenome before = std::get<GaitGenome>(g);
    s->mutate(g, 1.0, rng);
    const GaitGenome& after = std::get<GaitGenome>(g);
    for (std::size_t k = 0; k < before.k.size(); ++k) {
      EXPECT_NE(after.k[k], before.k[k]) << i << ": spring " << k;
      EXPECT_NE(after.b[k], before.b[k]) << i << ": spring " << k;
      EXPECT_NE(after.c[k], before.c[k]) << i << ": spring " << k;
    }
  }
}

TEST(PlaneCrossover, TheChildIsASlabOfEachParent) {
  // parents that differ in every cell: the child takes cells [0, cut) along one
  // axis from a and the rest from b, 1 <= cut < n, so both always contribute
  const std::array<int, 3> dims{3, 2, 4};
  const std::vector<std::int32_t> a(24, 1), b(24, 2);
  for (std::uint32_t i = 0; i < 300; ++i) {
    Rng rng({5, 0, 0, i, Stream::crossover});
    const std::vector<std::int32_t> child = plane_crossover(a, b, dims, rng);
    bool slab = false;
    for (int axis = 0; axis < 3 && !slab; ++axis)
      for (int cut = 1; cut < dims[axis] && !slab; ++cut) {
        bool matches = true;
        for (int k = 0; k < dims[2]; ++k)
          for (int j = 0; j < dims[1]; ++j)
            for (int x = 0; x < dims[0]; ++x) {
              const int coordinate = axis == 0 ? x : axis == 1 ? j : k;
              const std::size_t c = (static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + x;
              matches = matches && child[c] == (coordinate < cut ? 1 : 2);
            }
        slab = matches;
      }
    EXPECT_TRUE(slab) << "draw " << i << ": not a cut of a into b with both sides non-empty";
  }
}

}  // namespace
}  // namespace springbok
