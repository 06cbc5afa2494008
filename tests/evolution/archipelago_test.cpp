// The island GA as a whole: the same config and seed give the same run; the
// thread count changes nothing; results are matched by id whatever order the
// evaluator answers in, and islands that run ahead of each other (their
// batches answered in random order) make the same run as islands in step,
// under every topology; a planted diverging genome is counted invalid while the
// run goes on; on a rugged toy fitness the GA finds the optimum that random
// search misses at the same budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <set>

#include "body/gait_space.hpp"
#include "body/genome_space.hpp"
#include "core/primitives.hpp"
#include "evolution/evolve.hpp"
#include "fixtures.hpp"

namespace springbok {
namespace {

EvolutionResult physics_run(const EvolutionConfig& c, std::span<const Genome> seeds = {}) {
  const auto space = make_genome_space(c.genome, c.body, c.physics);
  LocalEvaluator evaluator(*space, c.fitness, {.threads = c.run.threads});
  return evolve(c, *space, evaluator, nullptr, seeds);
}

TEST(Archipelago, SameConfigAndSeedGiveTheSameRun) {
  EvolutionConfig c = test::small_gait_config();
  const std::string a = test::fingerprint(physics_run(c));
  EXPECT_EQ(a, test::fingerprint(physics_run(c)));
  c.run.seed = 2;
  EXPECT_NE(a, test::fingerprint(physics_run(c)));
}

TEST(Archipelago, ThreadCountChangesNothing) {
  EvolutionConfig c = test::small_gait_config();
  c.run.threads = 1;
  const std::string one = test::fingerprint(physics_run(c));
  c.run.threads = 2;
  EXPECT_EQ(one, test::fingerprint(physics_run(c)));
}

TEST(Archipelago, EveryKindRunsDeterministically) {
  for (const auto kind : {GenomeKind::materials, GenomeKind::morphology}) {
    EvolutionConfig c = test::small_gait_config();
    c.genome.kind = kind;
    c.body.cells = {2, 1, 1};
    c.genome.grid = {3, 2, 2};
    c.run.population = 4;
    c.run.generations = 2;
    c.fitness.duration = 0.3;
    const auto r = physics_run(c);
    EXPECT_EQ(r.evaluations, 2u * (4 + 2 * 3));
    EXPECT_EQ(test::fingerprint(r), test::fingerprint(physics_run(c)));
  }
}

TEST(Archipelago, RecordsIdsParentsAndCounts) {
  EvolutionConfig c = test::small_gait_config();
  c.run.generations = 4;
  const auto space = make_genome_space(c.genome, c.body, c.physics);
  LocalEvaluator evaluator(*space, c.fitness, {});
  Archipelago a(c, *space, evaluator);
  std::vector<GenerationReport> reports{a.initialize()};
  for (int g = 0; g < 4; ++g) reports.push_back(a.step());
  EXPECT_EQ(a.generation(), 4u);
  // every evaluation is reported once, in id order, with its parents
  std::uint64_t reported = 0;
  for (const GenerationReport& r : reports) {
    for (std::size_t e = 0; e < r.evaluations.size(); ++e) {
      const Individual& ind = r.evaluations[e].individual;
      EXPECT_EQ(split_id(ind.id).generation, r.generation);
      EXPECT_EQ(ind.parents.empty(), r.generation == 0) << id_name(ind.id);
      if (e > 0) {
        EXPECT_LT(r.evaluations[e - 1].individual.id, ind.id);
      }
      EXPECT_GT(r.evaluations[e].cost.steps, 0u);
    }
    reported += r.evaluations.size();
  }
  EXPECT_EQ(reported, a.evaluations());
  EXPECT_EQ(a.evaluations(), 2u * 6 + 4u * 2 * 5);   // elitism 1: 5 offspring per island
  std::set<IndividualId> ids;
  for (const auto& island : a.islands()) {
    EXPECT_EQ(island.population.size(), 6u);
    for (const auto& m : island.population) {
      ids.insert(m.id);
      const IdParts p = split_id(m.id);
      EXPECT_LE(p.generation, 4u);
      if (p.generation > 0) {
        ASSERT_FALSE(m.parents.empty());
        for (auto parent : m.parents) EXPECT_LT(split_id(parent).generation, p.generation);
      }
    }
  }
  // migration every 2 generations on a ring of 2: one migrant each way, at 2 and 4
  std::vector<MigrationRecord> migrations;
  for (const GenerationReport& r : reports) migrations.insert(migrations.end(), r.migrations.begin(), r.migrations.end());
  ASSERT_EQ(migrations.size(), 4u);
  EXPECT_EQ(migrations[0].generation, 2u);
  EXPECT_EQ(migrations[2].generation, 4u);
}

// an evaluator that loses one result: the archipelago refuses to go on
class LossyEvaluator final : public Evaluator {
 public:
  std::vector<Result> evaluate(std::span<const Candidate> batch) override {
    std::vector<Result> out;
    for (std::size_t i = 1; i < batch.size(); ++i) out.push_back({batch[i].id, {}, {}});
    out.push_back({batch[1].id, {}, {}});
    return out;
  }
};

TEST(Archipelago, ResultsMustCoverTheBatchById) {
  const EvolutionConfig c = test::small_gait_config();
  const auto space = make_genome_space(c.genome, c.body, c.physics);
  LossyEvaluator lossy;
  Archipelago a(c, *space, lossy);
  EXPECT_THROW(a.initialize(), std::runtime_error);
}

// The gait space of the config for drawing and varying genomes, but one that
// accepts springs up to 1e9 N/m: so a planted genome of such springs is valid,
// while the genomes the GA makes itself stay tame.
class AcceptsStiffSprings final : public GenomeSpace {
 public:
  explicit AcceptsStiffSprings(const EvolutionConfig& c)
      : tame_(test::cube_body(), c.genome, c.physics), wide_(test::cube_body(), widen(c.genome), c.physics) {}
  std::string_view kind() const override { return "gait"; }
  Genome random(Rng& rng) const override { return tame_.random(rng); }
  std::string check(const Genome& g) const override { return wide_.check(g); }
  void mutate(Genome& g, double rate, Rng& rng) const override { tame_.mutate(g, rate, rng); }
  Genome crossover(const Genome& a, const Genome& b, Rng& rng) const override { return tame_.crossover(a, b, rng); }
  ModelSpec decode(const Genome& g) const override { return wide_.decode(g); }
  double distance(const Genome& a, const Genome& b) const override { return tame_.distance(a, b); }

 private:
  static GenomeConfig widen(GenomeConfig g) {
    g.k.hi = 1e9;
    return g;
  }
  GaitSpace tame_, wide_;
};

TEST(Archipelago, APlantedDivergingGenomeIsInvalidAndTheRunGoesOn) {
  EvolutionConfig c = test::small_gait_config();
  c.run.generations = 2;
  const AcceptsStiffSprings space(c);
  Rng rng({41, 0, 0, 0, Stream::initial});
  auto planted = std::get<GaitGenome>(space.random(rng));
  std::fill(planted.k.begin(), planted.k.end(), 1e9);   // dt * sqrt(k / m) = 10: far past stability
  const std::vector<Genome> seeds{planted};
  LocalEvaluator evaluator(space, c.fitness, {});
  struct FirstReport final : GenerationObserver {
    GenerationReport report;
    void on_generation(const GenerationReport& r, const Archipelago&) override {
      if (r.generation == 0) report = r;
    }
  } first_report;
  const auto r = evolve(c, space, evaluator, &first_report, seeds);

  ASSERT_EQ(r.history.size(), 3u);
  const auto& first = r.history[0];
  ASSERT_FALSE(first_report.report.evaluations.empty());
  const Individual& planted_one = first_report.report.evaluations[0].individual;
  EXPECT_EQ(planted_one.id, make_id(0, 0, 0));
  EXPECT_FALSE(planted_one.fitness.valid);
  EXPECT_NE(planted_one.fitness.cause.find("diverged"), std::string::npos);
  EXPECT_GE(first.islands[0].invalid, 1u);
  std::cout << "[ measured ] planted genome " << id_name(planted_one.id) << ": " << planted_one.fitness.cause
            << "; invalid over the run: " << r.invalid << " of " << r.evaluations << "\n";
  // never ranked above a valid individual
  for (const auto& g : r.history)
    for (const auto& s : g.islands)
      if (s.mean) {
        EXPECT_TRUE(s.best.valid);
      }
  EXPECT_TRUE(r.champion.fitness.valid);
  EXPECT_NE(r.champion.id, make_id(0, 0, 0));
}

TEST(Archipelago, SeedsMustBeValid) {
  const EvolutionConfig c = test::small_gait_config();
  const auto space = make_genome_space(c.genome, c.body, c.physics);
  LocalEvaluator evaluator(*space, c.fitness, {});
  Archipelago a(c, *space, evaluator);
  const std::vector<Genome> bad{GaitGenome{}};
  EXPECT_THROW(a.initialize(bad), std::invalid_argument);
}

// ---------------------------------------------------------------- the toy problem

// A tetrahedron's gait: 6 springs, 18 genes in [0, 1] after normalisation.
struct Toy {
  EvolutionConfig config;
  std::unique_ptr<GaitSpace> space;
};

Toy toy(Algorithm algorithm, std::uint64_t seed) {
  Toy t;
  EvolutionConfig& c = t.config;
  c = default_config();
  c.genome.kind = GenomeKind::gait;
  c.genome.sigma = 0.05;
  c.run.seed = seed;
  c.run.islands = 4;
  c.run.population = 20;
  c.run.generations = 1000;
  c.run.max_evaluations = 10000;
  c.algorithm.name = algorithm;
  c.algorithm.mutation_rate = 1.0 / 18.0;
  c.migration.every = 5;
  ModelSpec body;
  add_tetrahedron(body, {});
  t.space = std::make_unique<GaitSpace>(body, c.genome, c.physics);
  return t;
}

struct ToyOutcome {
  double loss = 0.0;            // the champion's mean loss (0 at the optimum)
  double worst_gene = 0.0;      // its largest |u - 0.7| over the 18 genes
};

ToyOutcome toy_best(Algorithm algorithm, std::uint64_t seed, Survival survival = Survival::generational) {
  Toy t = toy(algorithm, seed);
  t.config.algorithm.survival = survival;
  test::ToyEvaluator evaluator(t.config.genome);
  const auto r = evolve(t.config, *t.space, evaluator);
  EXPECT_LE(r.evaluations, 10000u);
  EXPECT_GE(r.evaluations, 9900u);
  const auto& g = std::get<GaitGenome>(r.champion.genome);
  const GenomeConfig& gc = t.config.genome;
  ToyOutcome out{-r.champion.fitness.value, 0.0};
  for (std::size_t s = 0; s < g.k.size(); ++s)
    for (const double u : {(g.k[s] - gc.k.lo) / gc.k.width(), (g.b[s] - gc.b.lo) / gc.b.width(),
                           (g.c[s] - gc.c.lo) / gc.c.width()})
      out.worst_gene = std::max(out.worst_gene, std::abs(u - 0.7));
  return out;
}

TEST(ToyProblem, GaFindsTheOptimumThatRandomSearchMisses) {
  // The ripple's crests nearest the optimum are at |u - 0.7| = 0.05: a genome
  // with every gene closer than that lies in the optimum's own basin, from
  // which plain descent reaches it; each gene beyond sits behind a crest.
  for (std::uint64_t seed : {1, 2, 3}) {
    const ToyOutcome ga = toy_best(Algorithm::ga, seed);
    const ToyOutcome afpo = toy_best(Algorithm::ga, seed, Survival::afpo);
    const ToyOutcome climber = toy_best(Algorithm::hill_climber, seed);
    const ToyOutcome random = toy_best(Algorithm::random_search, seed);
    std::cout << "[ measured ] seed " << seed << ", 10000 evaluations: champion's mean loss (largest gene offset) GA "
              << ga.loss << " (" << ga.worst_gene << "), GA+AFPO " << afpo.loss << " (" << afpo.worst_gene
              << "), hill climber " << climber.loss << " (" << climber.worst_gene << "), random search "
              << random.loss << " (" << random.worst_gene << ")\n";
    EXPECT_LT(ga.worst_gene, 0.02) << "seed " << seed;
    EXPECT_LT(afpo.worst_gene, 0.02) << "seed " << seed;
    EXPECT_GT(random.worst_gene, 0.05) << "seed " << seed;
    EXPECT_GT(random.loss, 0.1) << "seed " << seed;
  }
}

TEST(ToyProblem, AfpoKeepsThePopulationAndAges) {
  Toy t = toy(Algorithm::ga, 5);
  t.config.algorithm.survival = Survival::afpo;
  t.config.run.max_evaluations = 2000;
  test::ToyEvaluator evaluator(t.config.genome);
  Archipelago a(t.config, *t.space, evaluator);
  a.initialize();
  for (int g = 0; g < 10; ++g) a.step();
  bool young = false, old = false;
  for (const auto& island : a.islands()) {
    EXPECT_EQ(island.population.size(), 20u);
    for (const auto& m : island.population) {
      young = young || m.age < 3;
      old = old || m.age >= 8;
      EXPECT_LE(m.age, 10u);
    }
  }
  EXPECT_TRUE(young);
  EXPECT_TRUE(old);
  EXPECT_EQ(evaluator.calls, 11);   // one batch per generation, all islands together
}

// Hands back one submitted batch at a time, drawn at random, evaluated alone:
// islands whose batches come back early run ahead of the others, as with
// workers of uneven speed.
class OutOfOrderEvaluator final : public Evaluator {
 public:
  OutOfOrderEvaluator(Evaluator& inner, std::uint64_t seed) : inner_(inner), draw_(seed) {}
  std::vector<Result> evaluate(std::span<const Candidate> batch) override { return inner_.evaluate(batch); }
  void submit(std::uint64_t tag, std::vector<Candidate> batch) override {
    kept_.emplace_back(tag, std::move(batch));
    std::uint32_t lowest = ~0u, highest = 0;
    for (const auto& [t, b] : kept_) lowest = std::min(lowest, generation_of(t)), highest = std::max(highest, generation_of(t));
    widest_spread = std::max(widest_spread, highest - lowest);
  }
  DoneBatch next_done() override {
    const std::size_t pick = std::uniform_int_distribution<std::size_t>(0, kept_.size() - 1)(draw_);
    auto [tag, batch] = std::move(kept_[pick]);
    kept_.erase(kept_.begin() + static_cast<std::ptrdiff_t>(pick));
    return {tag, inner_.evaluate(batch)};
  }
  void abandon() override { kept_.clear(); }

  std::uint32_t widest_spread = 0;   // generations between the islands most apart in flight

 private:
  static std::uint32_t generation_of(std::uint64_t tag) { return static_cast<std::uint32_t>(tag >> 32); }
  Evaluator& inner_;
  std::mt19937_64 draw_;
  std::vector<std::pair<std::uint64_t, std::vector<Candidate>>> kept_;
};

TEST(ToyProblem, IslandsRunningAheadMakeTheSameRunAsIslandsInStep) {
  for (const Topology topology : {Topology::ring, Topology::fully_connected, Topology::random}) {
    Toy t = toy(Algorithm::ga, 3);
    t.config.run.max_evaluations = 0;
    t.config.run.generations = 30;
    t.config.migration.every = 3;
    t.config.migration.topology = topology;
    test::ToyEvaluator toy_evaluator(t.config.genome);
    const std::string in_step = test::fingerprint(evolve(t.config, *t.space, toy_evaluator));
    OutOfOrderEvaluator shuffled(toy_evaluator, 11);
    EXPECT_EQ(in_step, test::fingerprint(evolve(t.config, *t.space, shuffled)));
    EXPECT_GE(shuffled.widest_spread, 2u) << "islands did not run ahead: the test shows nothing";
    EXPECT_LE(shuffled.widest_spread, Archipelago::kLookAhead);
  }
}

TEST(ToyProblem, MaxEvaluationsStopsBeforeTheBudgetIsPassed) {
  Toy t = toy(Algorithm::ga, 1);
  t.config.run.max_evaluations = 200;   // 80 at generation 0, then 76 per generation
  test::ToyEvaluator evaluator(t.config.genome);
  const auto r = evolve(t.config, *t.space, evaluator);
  EXPECT_EQ(r.evaluations, 156u);
  EXPECT_EQ(r.history.size(), 2u);
}

}  // namespace
}  // namespace springbok

namespace springbok {
namespace {

TEST(IndividualIds, NamesReadBackAsTheirIds) {
  for (const IndividualId id : {make_id(0, 0, 0), make_id(3, 17, 5), make_id(kMaxIslands, kMaxGenerations, kMaxIndex)})
    EXPECT_EQ(parse_id_name(id_name(id)), id) << id_name(id);
  for (const char* bad : {"", "i0.g1", "i0.g1.n2x", "i-1.g1.n2", "i01.g1.n2", "i65536.g0.n0", "x0.g0.n0", "i0.g0.n 1"})
    EXPECT_FALSE(parse_id_name(bad).has_value()) << bad;
}

}  // namespace
}  // namespace springbok
