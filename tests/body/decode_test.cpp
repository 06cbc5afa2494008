// Decoding: the same genome gives the same spec bit for bit, every kind
// decodes to a model that builds, and the sphere painting rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../evolution/fixtures.hpp"
#include "body/gait_space.hpp"
#include "body/genome_space.hpp"
#include "body/sphere_space.hpp"
#include "core/model.hpp"
#include "evolution/config.hpp"

namespace springbok {
namespace {

EvolutionConfig config_of(GenomeKind kind, MorphologyEncoding encoding = MorphologyEncoding::direct) {
  EvolutionConfig c = default_config();
  c.genome.kind = kind;
  c.genome.encoding = encoding;
  c.body.cells = {2, 2, 1};
  c.genome.grid = {4, 4, 3};
  return c;
}

void expect_deterministic_decode(const EvolutionConfig& c) {
  const auto space = make_genome_space(c.genome, c.body, c.physics);
  const auto other = make_genome_space(c.genome, c.body, c.physics);
  for (std::uint32_t i = 0; i < 50; ++i) {
    Rng rng({21, 0, 0, i, Stream::initial});
    const Genome g = space->random(rng);
    const Genome copy = g;
    const ModelSpec a = space->decode(g);
    ASSERT_EQ(test::spec_bits(a), test::spec_bits(space->decode(g)));
    ASSERT_EQ(test::spec_bits(a), test::spec_bits(other->decode(copy)));
    ASSERT_EQ(validate(a), "") << i;
    ASSERT_NO_THROW(build_model(a));
    EXPECT_TRUE(a.ground.enabled);
    EXPECT_EQ(a.sim.damping, 0.999);
  }
}

TEST(Decode, GaitIsDeterministic) { expect_deterministic_decode(config_of(GenomeKind::gait)); }
TEST(Decode, MaterialsIsDeterministic) { expect_deterministic_decode(config_of(GenomeKind::materials)); }
TEST(Decode, DirectMorphologyIsDeterministic) { expect_deterministic_decode(config_of(GenomeKind::morphology)); }
TEST(Decode, SphereMorphologyIsDeterministic) {
  expect_deterministic_decode(config_of(GenomeKind::morphology, MorphologyEncoding::spheres));
}

TEST(Decode, GaitSetsEverySpringAndOmegaOnTheBody) {
  EvolutionConfig c = config_of(GenomeKind::gait);
  c.genome.omega = {2.0, 8.0};
  GaitSpace space(test::cube_body(), c.genome, c.physics);
  Rng rng({22, 0, 0, 0, Stream::initial});
  const auto g = std::get<GaitGenome>(space.random(rng));
  const ModelSpec s = space.decode(g);
  ASSERT_EQ(s.springs.size(), 28u);
  for (std::size_t i = 0; i < 28; ++i) {
    EXPECT_EQ(s.springs[i].k, g.k[i]);
    EXPECT_EQ(s.springs[i].amplitude, g.b[i]);
    EXPECT_EQ(s.springs[i].phase, g.c[i]);
    EXPECT_EQ(s.springs[i].rest, test::cube_body().springs[i].rest);
  }
  EXPECT_EQ(s.sim.omega, g.omega);
}

TEST(Decode, MaterialsColourTheCells) {
  EvolutionConfig c = config_of(GenomeKind::materials);
  c.body.cells = {1, 1, 1};
  const auto space = make_genome_space(c.genome, c.body, c.physics);
  MaterialGenome g;
  Rng rng({23, 0, 0, 0, Stream::initial});
  g = std::get<MaterialGenome>(space->random(rng));
  g.cell_material = {2};   // muscle
  const ModelSpec s = space->decode(g);
  ASSERT_EQ(s.springs.size(), 28u);
  for (const auto& sp : s.springs) {
    EXPECT_EQ(sp.k, 5000.0);
    EXPECT_EQ(sp.amplitude, 0.25);
  }
}

// A material table's damping ratio zeta gives every spring of a voxel body
// the dashpot 2 zeta sqrt(k m / 2) of its own k; 0 gives none.
TEST(Decode, TheDampingRateGivesEverySpringItsDashpot) {
  for (const GenomeKind kind : {GenomeKind::materials, GenomeKind::morphology}) {
    EvolutionConfig c = config_of(kind);
    const auto plain_space = make_genome_space(c.genome, c.body, c.physics);
    c.genome.damping_ratio = 0.2;
    const auto space = make_genome_space(c.genome, c.body, c.physics);
    Rng rng({5, 0, 0, 1, Stream::initial});
    const Genome g = space->random(rng);
    const ModelSpec damped = space->decode(g), plain = plain_space->decode(g);
    ASSERT_EQ(damped.springs.size(), plain.springs.size());
    ASSERT_FALSE(damped.springs.empty());
    for (std::size_t s = 0; s < damped.springs.size(); ++s) {
      const double k = damped.springs[s].k;
      EXPECT_EQ(plain.springs[s].dashpot, 0.0);
      EXPECT_NEAR(damped.springs[s].dashpot, 2.0 * 0.2 * std::sqrt(k * 0.5 * c.body.mass_per_node), 1e-12);
      EXPECT_EQ(damped.springs[s].k, plain.springs[s].k);
    }
    EXPECT_TRUE(build_model(damped).features.dashpots);
  }
}

TEST(SpherePaint, CellsTakeTheSphereTheyLieIn) {
  EvolutionConfig c = config_of(GenomeKind::morphology, MorphologyEncoding::spheres);
  c.genome.grid = {5, 1, 1};
  SphereSpace space(c.genome, c.body, c.physics);
  SphereGenome g;
  g.table = notes_materials();
  // sphere A (material 0) at cell 0's centre, radius 1.2: reaches cells 0 and 1;
  // sphere B (material 2) at cell 2's centre, radius 1.2: cells 1, 2, 3 (cell 1
  // is at d/r = 1/1.2 from both: A, the lower index, wins the tie)
  g.x = {0.5, 2.5};
  g.y = {0.5, 0.5};
  g.z = {0.5, 0.5};
  g.radius = {1.2, 1.2};
  g.material = {0, 2};
  ASSERT_EQ(space.check(g), "");
  EXPECT_EQ(space.paint(g).cells, (std::vector<std::int32_t>{1, 1, 3, 3, 0}));
  // B larger: cell 1 is relatively deeper in B (1/2) than in A (1/1.2)
  g.radius[1] = 2.0;
  EXPECT_EQ(space.paint(g).cells, (std::vector<std::int32_t>{1, 3, 3, 3, 3}));
  // the spheres' order does not matter
  SphereGenome r = g;
  std::reverse(r.x.begin(), r.x.end());
  std::reverse(r.radius.begin(), r.radius.end());
  std::reverse(r.material.begin(), r.material.end());
  EXPECT_EQ(space.paint(r).cells, space.paint(g).cells);
}

TEST(SpherePaint, EverySphereFillsTheCellOfItsCentre) {
  EvolutionConfig c = config_of(GenomeKind::morphology, MorphologyEncoding::spheres);
  c.genome.radius = {0.87, 0.87};
  c.genome.min_spheres = c.genome.max_spheres = 1;
  SphereSpace space(c.genome, c.body, c.physics);
  for (std::uint32_t i = 0; i < 500; ++i) {
    Rng rng({24, 0, 0, i, Stream::initial});
    const auto g = std::get<SphereGenome>(space.random(rng));
    EXPECT_GE(space.paint(g).occupied(), 1u) << i;
  }
}

}  // namespace
}  // namespace springbok
