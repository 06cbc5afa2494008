// Migrant files and runs split over several jobs: a file reads back as
// written; one of another run, one cut short, and one whose content is not
// what its name says are refused with a message naming the file; a job
// removes only its own files, up to a generation; a run split
// into two groups (two jobs, here two threads) exchanging migrants through a
// folder makes, island by island, the run one job makes, also when one group
// stops halfway and resumes from its checkpoint; asynchronous groups never
// wait.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "../evolution/fixtures.hpp"
#include "body/gait_space.hpp"
#include "io/migrant_files.hpp"

namespace springbok {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::path(SPRINGBOK_BINARY_DIR) / "tests" / "io" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string error_fetching(MigrantFolder& folder, std::uint32_t from, std::uint32_t generation) {
  try {
    folder.fetch(from, generation);
  } catch (const MigrantFileError& e) {
    return e.what();
  }
  return "";
}

std::vector<Individual> two_migrants() {
  Individual a, b;
  a.id = make_id(1, 5, 0);
  a.parents = {make_id(1, 4, 2)};
  a.genome = GaitGenome{{1.0, 2.0}, {0.1, 0.2}, {0.5, 0.6}};
  a.fitness.valid = true;
  a.fitness.value = 0.25;
  b = a;
  b.id = make_id(1, 5, 3);
  b.fitness.value = 0.125;
  return {a, b};
}

TEST(MigrantFiles, ReadBackAsWritten) {
  const fs::path folder = fresh_folder("migrants_round_trip");
  MigrantFolder post(folder.string(), 42, 0, true);
  EXPECT_FALSE(post.fetch(1, 5)) << "not posted yet";
  post.post(1, 5, 1, two_migrants());
  EXPECT_FALSE(post.fetch(1, 5)) << "posted for another group";
  post.post(1, 5, 0, two_migrants());
  const auto back = post.fetch(1, 5);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[1].id, make_id(1, 5, 3));
  EXPECT_EQ((*back)[0].parents, std::vector<IndividualId>{make_id(1, 4, 2)});
  EXPECT_EQ(test::genome_bits((*back)[0].genome), test::genome_bits(two_migrants()[0].genome));
  EXPECT_EQ((*back)[1].fitness.value, 0.125);
  EXPECT_FALSE(fs::exists(folder / (migrant_file_name(1, 5, 0) + ".tmp"))) << "the temporary is renamed into place";
}

TEST(MigrantFiles, AJobForgetsOnlyItsOwnFilesUpToAGeneration) {
  const fs::path folder = fresh_folder("migrants_forgotten");
  MigrantFolder first(folder.string(), 42, 0, true), second(folder.string(), 42, 1, true);
  for (const std::uint32_t g : {2u, 4u, 6u}) {
    second.post(3, g, 0, two_migrants());
    first.post(0, g, 1, two_migrants());
  }
  std::ofstream(folder / "notes.txt") << "not a migrant file";
  EXPECT_EQ(first.forget_through(4), 2u);
  EXPECT_FALSE(fs::exists(folder / migrant_file_name(3, 2, 0)));
  EXPECT_FALSE(fs::exists(folder / migrant_file_name(3, 4, 0)));
  EXPECT_TRUE(first.fetch(3, 6)) << "a later one stays";
  EXPECT_TRUE(second.fetch(0, 2)) << "the other job's stay";
  EXPECT_TRUE(fs::exists(folder / "notes.txt"));
}

TEST(MigrantFiles, ForeignTornAndMisnamedFilesAreRefusedByName) {
  const fs::path folder = fresh_folder("migrants_refused");
  MigrantFolder other_run(folder.string(), 7, 0, true), this_run(folder.string(), 8, 0, true);
  other_run.post(0, 3, 0, two_migrants());
  const std::string file = (folder / migrant_file_name(0, 3, 0)).string();
  std::string e = error_fetching(this_run, 0, 3);
  EXPECT_NE(e.find("migrant file " + file + " is of another run (run id 7; this run's is 8)"), std::string::npos) << e;

  // cut short, as by a copy that did not finish
  this_run.post(0, 6, 0, two_migrants());
  const std::string torn = (folder / migrant_file_name(0, 6, 0)).string();
  fs::resize_file(torn, fs::file_size(torn) / 2);
  e = error_fetching(this_run, 0, 6);
  EXPECT_NE(e.find("migrant file " + torn + ":"), std::string::npos) << e;

  // a file under another island's name
  this_run.post(2, 9, 0, two_migrants());
  fs::rename(folder / migrant_file_name(2, 9, 0), folder / migrant_file_name(1, 9, 0));
  e = error_fetching(this_run, 1, 9);
  EXPECT_NE(e.find("holds the emigrants of island 2 at generation 9 for group 0, not what its name says"),
            std::string::npos)
      << e;

  std::ofstream(folder / migrant_file_name(3, 3, 0)) << "not hdf5";
  e = error_fetching(this_run, 3, 3);
  EXPECT_NE(e.find("is not an HDF5 file"), std::string::npos) << e;
}

struct Toy {
  EvolutionConfig config;
  std::unique_ptr<GaitSpace> space;
};

Toy toy_run() {
  Toy t;
  EvolutionConfig& c = t.config;
  c = default_config();
  c.genome.kind = GenomeKind::gait;
  c.run.seed = 4;
  c.run.islands = 5;
  c.run.population = 8;
  c.run.generations = 24;
  c.migration.every = 3;
  c.migration.topology = Topology::random;
  t.space = std::make_unique<GaitSpace>(test::cube_body(), c.genome, c.physics);
  return t;
}

// what a run made on islands [first, end): their statistics and arrivals at
// every generation, their final populations
std::string islands_fingerprint(const EvolutionResult& r, IslandRange range) {
  std::ostringstream out;
  for (const auto& g : r.history) {
    out << "g" << g.generation << "\n";
    for (const auto& s : g.islands)
      if (range.contains(s.island))
        out << " i" << s.island << " " << s.best_id << " " << test::hex(s.best.value) << " "
            << (s.mean ? test::hex(*s.mean) : "-") << " " << test::hex(s.diversity) << " " << s.evaluations << "\n";
    for (const auto& m : g.migrations)
      if (range.contains(m.to)) out << " m " << m.from << ">" << m.to << " " << m.id << " " << m.replaced << "\n";
  }
  for (const Island& island : r.islands)
    if (range.contains(island.index))
      for (const Individual& m : island.population) out << " " << m.id << ":" << test::hex(m.fitness.value);
  return out.str();
}

// group `index` of 2, through `folder`; stopping after `stop_after` reports
// and resuming from there when it is given
EvolutionResult group_run(const Toy& t, std::uint32_t index, const fs::path& folder, bool waits,
                          int stop_after = -1) {
  test::ToyEvaluator evaluator(t.config.genome);
  MigrantFolder exchange(folder.string(), 99, index, waits);
  const SplitRun split{{index, 2}, &exchange};
  if (stop_after < 0) return evolve(t.config, *t.space, evaluator, nullptr, {}, nullptr, {}, split);
  int reports = 0;
  const EvolutionResult stopped =
      evolve(t.config, *t.space, evaluator, nullptr, {}, nullptr, [&] { return ++reports > stop_after; }, split);
  EXPECT_TRUE(stopped.stopped);
  // the checkpoint the run file would hold: the state at its last report
  Checkpoint at;
  at.history = stopped.history;
  at.archipelago.islands = stopped.islands;
  at.archipelago.champion = stopped.champion;
  at.archipelago.has_champion = true;
  at.archipelago.generation = stopped.history.back().generation;
  at.archipelago.evaluations = stopped.evaluations;
  at.archipelago.invalid = stopped.invalid;
  return evolve(t.config, *t.space, evaluator, nullptr, {}, &at, {}, split);
}

TEST(SplitRun, TwoGroupsMakeTheRunOfOneJobIslandByIsland) {
  const Toy t = toy_run();
  test::ToyEvaluator evaluator(t.config.genome);
  const EvolutionResult whole = evolve(t.config, *t.space, evaluator);
  for (const int stop_after : {-1, 7}) {
    const fs::path folder = fresh_folder("migrants_split_" + std::to_string(stop_after + 1));
    EvolutionResult first, second;
    std::thread other([&] { second = group_run(t, 1, folder, true, stop_after); });
    first = group_run(t, 0, folder, true);
    other.join();
    const IslandRange a = islands_of({0, 2}, 5), b = islands_of({1, 2}, 5);
    EXPECT_EQ(a.size() + b.size(), 5u);
    ASSERT_EQ(first.islands.size(), a.size());
    EXPECT_EQ(islands_fingerprint(first, a), islands_fingerprint(whole, a)) << "stopped after " << stop_after;
    EXPECT_EQ(islands_fingerprint(second, b), islands_fingerprint(whole, b)) << "stopped after " << stop_after;
    EXPECT_FALSE(fs::is_empty(folder)) << "no migrant went through the folder: the test shows nothing";
  }
}

TEST(SplitRun, AsynchronousGroupsNeverWait) {
  const Toy t = toy_run();
  const fs::path folder = fresh_folder("migrants_async");
  // one after the other: the first finds nothing from the second, and goes on
  const EvolutionResult first = group_run(t, 0, folder, false);
  const EvolutionResult second = group_run(t, 1, folder, false);
  EXPECT_EQ(first.history.back().generation, 24u);
  EXPECT_EQ(second.history.back().generation, 24u);
  EXPECT_EQ(second.islands.size(), 3u);
}

}  // namespace
}  // namespace springbok
