// The wire types: every message survives encode/decode with every field
// intact, bit for bit; and a message that is truncated, foreign, of another
// protocol or class version, or of an unexpected kind is refused with a
// ProtocolError naming the sending rank and the message kind, never a crash.
#include <bit>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../evolution/fixtures.hpp"
#include "evolution/config_hash.hpp"
#include "evolution/serialize.hpp"
#include "proto/codec.hpp"

namespace springbok::proto {
namespace {

using test::genome_bits;
using test::spec_bits;

Fitness some_fitness() {
  Fitness f;
  f.valid = true;
  f.value = 0.1 + 0.2;   // not a short decimal: bits must survive
  f.distance = 1.0 / 3.0;
  f.body_length = 0.1;
  f.cause = "none";
  return f;
}

std::vector<Genome> one_genome_of_each_kind() {
  GaitGenome gait{{1000.5, 2000.25}, {0.1, 0.2}, {3.0, 6.2}, 7.5};
  MaterialTable table{{1e3, 2e4}, {0.0, 0.25}, {0.0, 3.14159}};
  MaterialGenome materials{table, {0, 1, 1}, 6.1};
  VoxelGenome voxels{table, {0, 1, 2, 0, 0, 1, 2, 2}, 6.2};
  SphereGenome spheres{table, {0.5, 1.5}, {1.0, 2.0}, {0.25, 0.75}, {1.1, 2.2}, {1, 0}, 6.3};
  CppnGenome cppn{table,
                  {5, 6, 7, 0x8000000000000123},
                  {0, 4, 2, 1},
                  {11, 12, 13},
                  {0, 4, 0x8000000000000123},
                  {5, 0x8000000000000123, 7},
                  {-1.5, 0.25, 2.75},
                  {1, 0, 1},
                  6.4};
  return {gait, materials, voxels, spheres, cppn};
}

// every field set away from its default
EvolutionConfig unusual_config() {
  EvolutionConfig c;
  c.run = {7, 11, 1234, 3, 9, 2};
  c.workers = {3.5, 7.25};
  c.algorithm = {Algorithm::hill_climber, 4, 2, 0.3, 0.07, Survival::afpo};
  c.migration = {3, 2, Topology::random, EmigrantPolicy::random, ReplacementPolicy::if_better};
  c.fitness = {0.7, 2.5, true, {Perturbation::spring_noise, Perturbation::half_dt}, 3, RobustRule::symmetric};
  c.physics.sim.dt = 2e-4;
  c.physics.sim.duration = 9.0;
  c.physics.sim.integrator = Integrator::verlet;
  c.physics.sim.gravity = {0.1, 0.2, -9.7};
  c.physics.sim.damping = 0.998;
  c.physics.sim.drag = 0.01;
  c.physics.sim.omega = 5.0;
  c.physics.sim.breathing_ramp = 0.3;
  c.physics.ground = {true, 5e4, 0.9, 0.7, FrictionNormal::reaction};
  c.genome.kind = GenomeKind::materials;
  c.genome.k = {500.0, 9000.0};
  c.genome.b = {0.01, 0.2};
  c.genome.c = {0.5, 6.0};
  c.genome.omega = {3.0, 9.0};
  c.genome.sigma = 0.2;
  c.genome.materials = 5;
  c.genome.evolve_table = false;
  c.genome.encoding = MorphologyEncoding::spheres;
  c.genome.grid = {3, 4, 5};
  c.genome.fill = 0.4;
  c.genome.min_spheres = 2;
  c.genome.max_spheres = 6;
  c.genome.radius = {0.8, 2.0};
  c.genome.weight = {-2.5, 1.5};
  c.genome.hidden_nodes = 9;
  c.body.scene = "body.toml";
  c.body.scene_body = test::cube_body();
  c.body.scene_body.masses[3].fixed = true;
  c.body.scene_body.masses[2].locked_axes = {true, false, true};
  c.body.scene_body.springs[5].cable = true;
  c.body.scene_body.masses[1].velocity = {0.5, -0.25, 1.0};
  c.body.cells = {2, 3, 1};
  c.body.cell_size = 0.05;
  c.body.mass_per_node = 0.2;
  return c;
}

void expect_same(const EvolutionConfig& a, const EvolutionConfig& b) {
  EXPECT_EQ(a.workers.hang_after, b.workers.hang_after);
  EXPECT_EQ(a.workers.hang_floor, b.workers.hang_floor);
  EXPECT_EQ(a.run.seed, b.run.seed);
  EXPECT_EQ(a.run.generations, b.run.generations);
  EXPECT_EQ(a.run.max_evaluations, b.run.max_evaluations);
  EXPECT_EQ(a.run.islands, b.run.islands);
  EXPECT_EQ(a.run.population, b.run.population);
  EXPECT_EQ(a.run.threads, b.run.threads);
  EXPECT_EQ(a.algorithm.name, b.algorithm.name);
  EXPECT_EQ(a.algorithm.tournament, b.algorithm.tournament);
  EXPECT_EQ(a.algorithm.elitism, b.algorithm.elitism);
  EXPECT_EQ(a.algorithm.crossover_rate, b.algorithm.crossover_rate);
  EXPECT_EQ(a.algorithm.mutation_rate, b.algorithm.mutation_rate);
  EXPECT_EQ(a.algorithm.survival, b.algorithm.survival);
  EXPECT_EQ(a.migration.every, b.migration.every);
  EXPECT_EQ(a.migration.migrants, b.migration.migrants);
  EXPECT_EQ(a.migration.topology, b.migration.topology);
  EXPECT_EQ(a.migration.emigrants, b.migration.emigrants);
  EXPECT_EQ(a.migration.replace, b.migration.replace);
  EXPECT_EQ(a.fitness.settle, b.fitness.settle);
  EXPECT_EQ(a.fitness.duration, b.fitness.duration);
  EXPECT_EQ(a.fitness.per_body_length, b.fitness.per_body_length);
  EXPECT_EQ(a.fitness.robust, b.fitness.robust);
  EXPECT_EQ(a.fitness.noise_draws, b.fitness.noise_draws);
  EXPECT_EQ(a.fitness.robust_rule, b.fitness.robust_rule);
  ModelSpec sa, sb;   // the physics, compared through a spec's bits
  sa.sim = a.physics.sim, sa.ground = a.physics.ground;
  sb.sim = b.physics.sim, sb.ground = b.physics.ground;
  EXPECT_EQ(spec_bits(sa), spec_bits(sb));
  EXPECT_EQ(a.physics.sim.duration, b.physics.sim.duration);
  EXPECT_EQ(a.physics.sim.breathing_ramp, b.physics.sim.breathing_ramp);
  EXPECT_EQ(a.physics.ground.normal, b.physics.ground.normal);
  EXPECT_EQ(a.genome.kind, b.genome.kind);
  const auto same_range = [](const Range& x, const Range& y, const char* name) {
    EXPECT_EQ(x.lo, y.lo) << name;
    EXPECT_EQ(x.hi, y.hi) << name;
  };
  same_range(a.genome.k, b.genome.k, "genome.k");
  same_range(a.genome.b, b.genome.b, "genome.b");
  same_range(a.genome.c, b.genome.c, "genome.c");
  same_range(a.genome.omega, b.genome.omega, "genome.omega");
  same_range(a.genome.radius, b.genome.radius, "genome.radius");
  same_range(a.genome.weight, b.genome.weight, "genome.weight");
  EXPECT_EQ(a.genome.sigma, b.genome.sigma);
  EXPECT_EQ(a.genome.materials, b.genome.materials);
  EXPECT_EQ(a.genome.evolve_table, b.genome.evolve_table);
  EXPECT_EQ(a.genome.encoding, b.genome.encoding);
  EXPECT_EQ(a.genome.grid, b.genome.grid);
  EXPECT_EQ(a.genome.fill, b.genome.fill);
  EXPECT_EQ(a.genome.min_spheres, b.genome.min_spheres);
  EXPECT_EQ(a.genome.max_spheres, b.genome.max_spheres);
  EXPECT_EQ(a.genome.hidden_nodes, b.genome.hidden_nodes);
  EXPECT_EQ(a.body.scene, b.body.scene);
  EXPECT_EQ(spec_bits(a.body.scene_body), spec_bits(b.body.scene_body));
  ASSERT_EQ(a.body.scene_body.masses.size(), b.body.scene_body.masses.size());
  for (std::size_t i = 0; i < a.body.scene_body.masses.size(); ++i) {
    EXPECT_EQ(a.body.scene_body.masses[i].fixed, b.body.scene_body.masses[i].fixed);
    EXPECT_EQ(a.body.scene_body.masses[i].locked_axes, b.body.scene_body.masses[i].locked_axes);
    EXPECT_EQ(a.body.scene_body.masses[i].velocity, b.body.scene_body.masses[i].velocity);
  }
  for (std::size_t i = 0; i < a.body.scene_body.springs.size(); ++i)
    EXPECT_EQ(a.body.scene_body.springs[i].cable, b.body.scene_body.springs[i].cable);
  EXPECT_EQ(a.body.cells, b.body.cells);
  EXPECT_EQ(a.body.cell_size, b.body.cell_size);
  EXPECT_EQ(a.body.mass_per_node, b.body.mass_per_node);
}

// the checkpoint's copy of the config (evolution/serialize.hpp), and the run's id made of it
TEST(Messages, ConfigKeepsEveryField) {
  const EvolutionConfig config = unusual_config();
  EvolutionConfig back;
  read_portable_bytes(portable_bytes(config), back);
  expect_same(config, back);
  EXPECT_EQ(config_hash(back), config_hash(config));
  EXPECT_NE(config_hash(config), config_hash(EvolutionConfig{}));
}

TEST(Messages, SetupKeepsEveryEvaluationField) {
  const EvolutionConfig config = unusual_config();
  const proto::Setup back =
      decode<proto::Setup>(encode(proto::Setup{config_hash(config), evaluation_config(config)}), 0);
  EXPECT_EQ(back.config_hash, config_hash(config));
  // the run's config with the setup's evaluation settings in place of its own
  EvolutionConfig rebuilt = config;
  rebuilt.genome = back.evaluation.genome;
  rebuilt.body = back.evaluation.body;
  rebuilt.physics = back.evaluation.physics;
  rebuilt.fitness = back.evaluation.fitness;
  rebuilt.run.threads = back.evaluation.threads;
  expect_same(config, rebuilt);
}

TEST(Messages, RequestKeepsEveryGenomeBitForBit) {
  EvaluationRequest request{0xfeedu, 42, GenomeKind::morphology, {0.25, 1.5, true, {Perturbation::friction_normal}}, {}};
  const auto genomes = one_genome_of_each_kind();
  for (std::size_t i = 0; i < genomes.size(); ++i) request.candidates.push_back({make_id(1, 2, i), genomes[i]});
  const auto back = decode<EvaluationRequest>(encode(request), 0);
  EXPECT_EQ(back.config_hash, request.config_hash);
  EXPECT_EQ(back.request_id, 42u);
  EXPECT_EQ(back.kind, GenomeKind::morphology);
  EXPECT_EQ(back.fitness.settle, 0.25);
  EXPECT_EQ(back.fitness.duration, 1.5);
  EXPECT_TRUE(back.fitness.per_body_length);
  EXPECT_EQ(back.fitness.robust, std::vector<Perturbation>{Perturbation::friction_normal});
  ASSERT_EQ(back.candidates.size(), genomes.size());
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    EXPECT_EQ(back.candidates[i].id, make_id(1, 2, i));
    EXPECT_EQ(genome_bits(back.candidates[i].genome), genome_bits(genomes[i])) << i;
  }
}

TEST(Messages, ResultKeepsStatusCauseAndCosts) {
  EvaluationResult result{9, 3, 0.125, {}};
  result.results.push_back({make_id(0, 1, 2), EvaluationStatus::ok, some_fitness(), "", 35000, 0.0123});
  result.results.push_back({make_id(0, 1, 3), EvaluationStatus::invalid, Fitness::invalid("diverged: at t = 1"),
                            "diverged: at t = 1", 120, 0.001});
  result.results.push_back({make_id(0, 1, 4), EvaluationStatus::error, Fitness::invalid("bad_alloc"), "bad_alloc", 0, 0.0});
  const auto back = decode<EvaluationResult>(encode(result), 3);
  EXPECT_EQ(back.request_id, 9u);
  EXPECT_EQ(back.worker_rank, 3);
  EXPECT_EQ(back.busy_s, 0.125);
  ASSERT_EQ(back.results.size(), 3u);
  EXPECT_EQ(back.results[0].status, EvaluationStatus::ok);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.results[0].fitness.value),
            std::bit_cast<std::uint64_t>(some_fitness().value));
  EXPECT_EQ(back.results[0].fitness.distance, 1.0 / 3.0);
  EXPECT_EQ(back.results[0].fitness.body_length, 0.1);
  EXPECT_EQ(back.results[0].steps, 35000u);
  EXPECT_EQ(back.results[0].thread_s, 0.0123);
  EXPECT_EQ(back.results[1].status, EvaluationStatus::invalid);
  EXPECT_FALSE(back.results[1].fitness.valid);
  EXPECT_EQ(back.results[1].fitness.value, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.results[1].cause, "diverged: at t = 1");
  EXPECT_EQ(back.results[2].status, EvaluationStatus::error);
  EXPECT_EQ(back.results[2].cause, "bad_alloc");
}

TEST(Messages, IndividualsAndControlMessagesRoundTrip) {
  // individuals as migrant files carry them (io/migrant_files.hpp)
  const auto genomes = one_genome_of_each_kind();
  std::vector<Individual> sent;
  for (std::uint32_t k = 0; k < genomes.size(); ++k)
    sent.push_back({make_id(1, 4, k), {make_id(1, 3, 0), make_id(0, 3, 2)}, genomes[k], some_fitness(), 6 + k});
  std::vector<Individual> back;
  read_portable_bytes(portable_bytes(sent), back);
  ASSERT_EQ(back.size(), sent.size());
  for (std::size_t k = 0; k < sent.size(); ++k) {
    EXPECT_EQ(back[k].id, sent[k].id);
    EXPECT_EQ(back[k].parents, sent[k].parents);
    EXPECT_EQ(genome_bits(back[k].genome), genome_bits(genomes[k]));
    EXPECT_EQ(back[k].fitness.value, sent[k].fitness.value);
    EXPECT_EQ(back[k].age, sent[k].age);
  }

  const Ready ready = decode<Ready>(encode(Ready{77, 4, "node-12", "avx2", 4242}), 2);
  EXPECT_EQ(ready.config_hash, 77u);
  EXPECT_EQ(ready.threads, 4);
  EXPECT_EQ(ready.host, "node-12");
  EXPECT_EQ(ready.simd, "avx2");
  EXPECT_EQ(ready.pid, 4242);
  EXPECT_EQ(decode<Stop>(encode(Stop{"done"}), 0).reason, "done");
  const Failure f = decode<Failure>(encode(Failure{3, "cannot build the body"}), 3);
  EXPECT_EQ(f.rank, 3);
  EXPECT_EQ(f.what, "cannot build the body");
}

std::string error_of(const std::vector<char>& bytes, int rank) {
  try {
    decode<EvaluationResult>(bytes, rank);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "";
}

EvaluationResult sample_result() {
  EvaluationResult result{9, 3, 0.5, {}};
  for (int i = 0; i < 4; ++i)
    result.results.push_back({make_id(0, 1, i), EvaluationStatus::ok, some_fitness(), "cause", 10, 0.1});
  return result;
}

TEST(Messages, TruncatedAtAnyLengthIsAClearErrorNotACrash) {
  const std::vector<char> bytes = encode(sample_result());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string e = error_of({bytes.begin(), bytes.begin() + n}, 5);
    ASSERT_FALSE(e.empty()) << "a message cut to " << n << " of " << bytes.size() << " bytes was accepted";
    EXPECT_NE(e.find("rank 5"), std::string::npos) << e;
  }
  EXPECT_NE(error_of({bytes.begin(), bytes.begin() + 20}, 5).find("evaluation result message from rank 5"),
            std::string::npos);
}

TEST(Messages, ForeignOtherVersionOrOtherKindIsRefusedByName) {
  std::vector<char> bytes = encode(sample_result());

  std::vector<char> foreign = bytes;
  foreign[0] = 'X';
  EXPECT_NE(error_of(foreign, 2).find("does not start with springbok's magic"), std::string::npos);

  std::vector<char> newer = bytes;
  newer[4] = static_cast<char>(kProtocolVersion + 1);
  const std::string version = error_of(newer, 2);
  EXPECT_NE(version.find("protocol version " + std::to_string(kProtocolVersion + 1)), std::string::npos) << version;
  EXPECT_NE(version.find("evaluation result message from rank 2"), std::string::npos) << version;

  std::vector<char> unknown = bytes;
  unknown[6] = 99;
  EXPECT_NE(error_of(unknown, 2).find("unknown kind 99"), std::string::npos);

  const std::string kind = error_of(encode(Stop{"x"}), 4);
  EXPECT_NE(kind.find("it is a stop message"), std::string::npos) << kind;

  std::vector<char> longer = bytes;
  longer.push_back(0);
  EXPECT_NE(error_of(longer, 2).find("bytes left over"), std::string::npos);
}

TEST(Messages, AnotherClassVersionIsRefusedByName) {
  // the portable archive starts with a byte for its byte order, then cereal
  // writes a class's version before its first instance: the EvaluationResult's
  // is the 4 bytes after that (little-endian)
  std::vector<char> bytes = encode(sample_result());
  const char version[4] = {2, 0, 0, 0};
  std::memcpy(bytes.data() + kEnvelopeBytes + 1, version, 4);
  const std::string e = error_of(bytes, 1);
  EXPECT_NE(e.find("EvaluationResult is of class version 2"), std::string::npos) << e;
  EXPECT_NE(e.find("rank 1"), std::string::npos) << e;
}

// Offsets into encode(sample_result()): the envelope, the byte order, the
// EvaluationResult's version, request_id, worker_rank, busy_s, then the
// results' length; the first CandidateResult's version, id, status, then its
// fitness, valid first.
constexpr std::size_t kResultsLength = kEnvelopeBytes + 1 + 4 + 8 + 4 + 8;
constexpr std::size_t kFirstValid = kResultsLength + 8 + 4 + 8 + 1;

TEST(Messages, ALengthBeyondTheBytesLeftIsRefusedBeforeAnythingIsAllocated) {
  // found by tests/fuzz/message_fuzzer: cereal resized the vector to the
  // length it read, 2^40 results here, before finding the bytes missing
  std::vector<char> bytes = encode(sample_result());
  const std::uint64_t huge = std::uint64_t{1} << 40;
  std::memcpy(bytes.data() + kResultsLength, &huge, 8);
  const std::string e = error_of(bytes, 6);
  EXPECT_NE(e.find("a length of 1099511627776 elements"), std::string::npos) << e;
  EXPECT_NE(e.find("rank 6"), std::string::npos) << e;
}

TEST(Messages, ABooleanStoredAsOtherThanZeroOrOneIsRefused) {
  // cereal copied the byte into a bool, a value a bool cannot hold
  std::vector<char> bytes = encode(sample_result());
  ASSERT_EQ(bytes[kFirstValid], 1) << "the first result's fitness is valid";
  bytes[kFirstValid] = 2;
  const std::string e = error_of(bytes, 1);
  EXPECT_NE(e.find("a boolean stored as 2"), std::string::npos) << e;
}

TEST(Messages, TheEnvelopesReservedByteMustBeZero) {
  // any value was accepted, so such a message did not re-encode to its bytes
  // (tests/fuzz/message_fuzzer's invariant)
  std::vector<char> bytes = encode(sample_result());
  bytes[7] = 1;
  const std::string e = error_of(bytes, 3);
  EXPECT_NE(e.find("reserved byte"), std::string::npos) << e;
  EXPECT_NE(e.find("rank 3"), std::string::npos) << e;
}

TEST(PortableBytes, BytesLeftOverAreRefused) {
  // a checkpoint, migrants or a genome with bytes after them was read as if
  // they were not there (and did not re-encode to its bytes:
  // tests/fuzz/message_fuzzer's invariant)
  double back = 0.0;
  EXPECT_NO_THROW(read_portable_bytes(portable_bytes(2.5), back));
  EXPECT_EQ(back, 2.5);
  try {
    read_portable_bytes(portable_bytes(2.5) + "xy", back);
    ADD_FAILURE() << "bytes left over were accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("2 bytes left over"), std::string::npos) << e.what();
  }
}

TEST(PortableBytes, AByteOrderOtherThanZeroOrOneIsRefused) {
  // found by tests/fuzz/message_fuzzer: cereal took 0xfc for big-endian
  std::string bytes = portable_bytes(2.5);
  bytes[0] = static_cast<char>(0xfc);
  double back = 0.0;
  try {
    read_portable_bytes(bytes, back);
    ADD_FAILURE() << "a byte order of 0xfc was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("a byte order of 252"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace springbok::proto
