// `springbok evolve` as a user runs it: every example config starts, the
// same config and seed write the same summary byte for byte at one and two
// threads, the summary has the documented fields, and bad input exits 2
// naming the key and line; a resumed run rewrites its champion's scene; a run
// killed at its last checkpoint resumes to its end.
#include <hdf5.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../root_attribute.hpp"
#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;

using cli_test::expect_refused;
using cli_test::Outcome;
using cli_test::config;
using cli_test::read;
using cli_test::springbok;

fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("springbok_evolve_" + name); }

TEST(EvolveCli, SameConfigAndSeedWriteTheSameSummaryAtAnyThreadCount) {
  const std::string base = "evolve --config " + config("gait.toml") + " --generations 3";
  const std::string args = base + " --seed 5";
  const Outcome a = springbok(args + " --threads 1 --summary " + temp("a.json").string());
  const Outcome b = springbok(args + " --threads 2 --summary " + temp("b.json").string());
  const Outcome c = springbok(args + " --threads 2 --summary " + temp("c.json").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const std::string sa = read(temp("a.json"));
  EXPECT_FALSE(sa.empty());
  EXPECT_EQ(sa, read(temp("b.json")));
  EXPECT_EQ(sa, read(temp("c.json")));
  const Outcome other = springbok(base + " --seed 6 --summary " + temp("d.json").string());
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_NE(sa, read(temp("d.json")));
}

// Every SIMD target this CPU runs, chosen with --simd or SPRINGBOK_SIMD, writes
// the scalar target's summary byte for byte; a target it cannot run is bad input.
TEST(EvolveCli, EverySimdTargetWritesTheSameSummary) {
  for (const char* name : {"gait.toml", "morphology_small_fast.toml"}) {
    SCOPED_TRACE(name);
    const std::string args = "evolve --config " + config(name) + " --generations 2 --threads 2 --summary ";
    const Outcome scalar = springbok(args + temp("scalar.json").string() + " --simd scalar");
    ASSERT_EQ(scalar.exit_code, 0) << scalar.err;
    const std::string reference = read(temp("scalar.json"));
    int ran = 0;
    for (const std::string target : {"sse4", "avx2", "avx512", "neon"}) {
      const Outcome o = springbok(args + temp(target + ".json").string() + " --simd " + target);
      if (o.exit_code == 2 && o.err.find("cannot run it") != std::string::npos) continue;
      ASSERT_EQ(o.exit_code, 0) << target << ": " << o.err;
      EXPECT_NE(o.out.find("SIMD " + target), std::string::npos) << o.out;
      EXPECT_EQ(read(temp(target + ".json")), reference) << target;
      setenv("SPRINGBOK_SIMD", target.c_str(), 1);  // the command inherits it
      const Outcome env = springbok(args + temp(target + "_env.json").string());
      unsetenv("SPRINGBOK_SIMD");
      ASSERT_EQ(env.exit_code, 0) << env.err;
      EXPECT_EQ(read(temp(target + "_env.json")), reference) << "SPRINGBOK_SIMD=" << target;
      ++ran;
    }
    EXPECT_GT(ran, 0) << "no SIMD target besides scalar ran";
  }
  const Outcome bad = springbok("evolve --config " + config("gait.toml") + " --generations 0 --simd avx1024");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--simd=avx1024: no such SIMD target"), std::string::npos) << bad.err;
}

TEST(EvolveCli, SummaryHasTheDocumentedFields) {
  const Outcome o = springbok("evolve --config " + config("gait.toml") + " --generations 2 --summary " +
                              temp("fields.json").string());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto j = nlohmann::json::parse(read(temp("fields.json")));
  EXPECT_EQ(j["run"]["kind"], "gait");
  EXPECT_EQ(j["run"]["seed"], 1);
  ASSERT_EQ(j["generations"].size(), 3u);   // generation 0, then 2
  const auto& island = j["generations"][2]["islands"][1];
  for (const auto* key : {"island", "best", "best_id", "mean", "diversity", "evaluations", "invalid"})
    EXPECT_TRUE(island.contains(key)) << key;
  EXPECT_EQ(j["generations"][0]["islands"][0]["evaluations"], 16);
  EXPECT_EQ(j["generations"][2]["evaluations_total"], 32 + 2 * 30);
  const auto& champion = j["champion"];
  EXPECT_TRUE(champion["valid"].get<bool>());
  EXPECT_GT(champion["fitness"].get<double>(), 0.0);
  EXPECT_EQ(champion["genome"]["kind"], "gait");
  EXPECT_EQ(champion["genome"]["k"].size(), 28u);
  EXPECT_EQ(j.dump().find("wall"), std::string::npos);   // no timings
  // the log: a line per generation per island
  EXPECT_NE(o.out.find("gen 2/2  island 1  best"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find(" busy  side by side"), std::string::npos) << o.out;  // threads N% busy
  EXPECT_NE(o.out.find("% busy  side by side 100% (100% full)  eval p50"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find(", SIMD "), std::string::npos) << o.out;  // the target it simulates on
  EXPECT_NE(o.out.find("ETA"), std::string::npos);
}

// The id in the description of a champion scene ("champion i0.g3.n1 of seed 1: ...").
std::string champion_in_scene(const fs::path& scene) {
  const std::string text = read(scene);
  const auto at = text.find("champion ");
  return at == std::string::npos ? "" : text.substr(at + 9, text.find(' ', at + 9) - at - 9);
}

TEST(EvolveCli, AResumedRunRewritesTheChampionSceneItWroteBefore) {
  const fs::path dir = temp("resume"), moved = temp("resume_moved");
  fs::remove_all(dir);
  fs::remove_all(moved);
  fs::create_directories(dir);
  const std::string start = "evolve --config " + config("gait.toml") + " --threads 2 --generations 1 --out " +
                            (dir / "run.h5").string() + " --champion-scene " + (dir / "champion.toml").string();
  const Outcome first = springbok(start);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_FALSE(champion_in_scene(dir / "champion.toml").empty());
  fs::remove(dir / "champion.toml");

  const Outcome resumed = springbok("evolve --resume " + (dir / "run.h5").string() + " --threads 2 --generations 3");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const std::string champion = champion_in_scene(dir / "champion.toml");
  ASSERT_FALSE(champion.empty()) << "no champion scene after the resumed run";
  EXPECT_NE((resumed.out + resumed.err).find("champion " + champion + ":"), std::string::npos)
      << "the scene is not the resumed run's champion " << champion;

  // the run moved with its folder writes the scene in the folder's new place
  fs::rename(dir, moved);
  const Outcome again = springbok("evolve --resume " + (moved / "run.h5").string() + " --threads 2 --generations 4");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_FALSE(champion_in_scene(moved / "champion.toml").empty());
  EXPECT_NE((again.out + again.err).find("champion scene " + (moved / "champion.toml").string()), std::string::npos)
      << again.out << again.err;
  fs::remove_all(moved);
}

// what a kill between the last generation's checkpoint and the run's end leaves
void mark_not_complete(const fs::path& run) { test_files::set_root_int_attribute(run.string(), "complete", 0); }

TEST(EvolveCli, ARunKilledAtItsLastCheckpointResumesToItsEnd) {
  const fs::path run = temp("end.h5"), summary = temp("end.json");
  fs::remove(run);
  fs::remove(summary);
  const Outcome first = springbok("evolve --config " + config("gait.toml") + " --generations 2 --out " + run.string());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  mark_not_complete(run);
  const Outcome resumed = springbok("evolve --resume " + run.string() + " --summary " + summary.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(fs::exists(summary)) << "the run did not end";
  // complete now: there is nothing to resume
  const Outcome done = springbok("evolve --resume " + run.string());
  EXPECT_EQ(done.exit_code, 2);
  EXPECT_NE(done.err.find("the run has done its 2 generations"), std::string::npos) << done.err;
}

TEST(EvolveCli, EveryExampleConfigStarts) {
  for (const auto* name : {"gait.toml", "materials.toml", "morphology.toml"}) {
    const Outcome o = springbok("evolve --config " + config(name) + " --generations 0");
    EXPECT_EQ(o.exit_code, 0) << name << "\n" << o.err;
    EXPECT_NE(o.out.find("champion"), std::string::npos) << name;
  }
}

TEST(EvolveCli, BadInputExitsTwoNamingKeyAndLine) {
  const fs::path bad = temp("bad.toml");
  std::ofstream(bad) << "[genome]\nkind = \"gait\"\n\n[run]\npopulation = 8\nislnds = 2\n";
  const Outcome o = springbok("evolve --config " + bad.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find(bad.string() + ":6:1: run.islnds: unknown key"), std::string::npos) << o.err;

  const Outcome algorithm = springbok("evolve --config " + config("gait.toml") + " --algorithm annealing");
  EXPECT_EQ(algorithm.exit_code, 2);
  EXPECT_NE(algorithm.err.find("--algorithm"), std::string::npos);
  EXPECT_EQ(springbok("evolve").exit_code, 2);   // --config is required

  // numbers out of range: one line saying so, not a wrapped value or a 309-digit range
  expect_refused("evolve --config " + config("gait.toml"),
                 {{"--seed -1", "--seed: must be 0 or more, got -1"},
                  {"--generations -1", "--generations: must be 0 or more, got -1"},
                  {"--checkpoint-every 0", "--checkpoint-every: must be more than 0, got 0"},
                  {"--threads nan", "--threads: must be a number, got nan"}});
  const Outcome budget = springbok("evolve --config " + config("gait.toml") + " --max-evaluations 10");
  EXPECT_EQ(budget.exit_code, 2);
  EXPECT_NE(budget.err.find("run.max_evaluations: must be 0 (no cap) or at least generation 0's 32 evaluations"),
            std::string::npos)
      << budget.err;
}

}  // namespace
