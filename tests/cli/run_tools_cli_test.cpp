// The commands that read run files back, as a user runs them: `inspect`
// prints a run's summary, `replay` re-simulates an individual to its recorded
// fitness, `report` draws a folder of charts; each refuses a file that is not
// a run file, naming it.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;

using cli_test::Outcome;
using cli_test::config;
using cli_test::read;
using cli_test::springbok;

fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("springbok_run_tools_" + name); }

}  // namespace

// `inspect` reads a run file back: its JSON is the summary of the run with
// where it stands; its text names the run's progress and the champion; a file
// that is not a run file exits 2 naming the file.
TEST(InspectCli, ARunFileReadsBackAsItsSummary) {
  const fs::path run = temp("inspect.h5");
  fs::remove(run);
  const Outcome evolved = springbok("evolve --config " + config("gait.toml") + " --generations 2 --out " +
                                    run.string() + " --summary " + temp("inspect_summary.json").string());
  ASSERT_EQ(evolved.exit_code, 0) << evolved.err;
  const Outcome json = springbok("inspect --json " + run.string());
  ASSERT_EQ(json.exit_code, 0) << json.err;
  nlohmann::json inspected = nlohmann::json::parse(json.out);
  EXPECT_EQ(inspected["file"], run.string());
  EXPECT_EQ(inspected["generations_done"], 2);
  EXPECT_EQ(inspected["complete"], true);
  EXPECT_EQ(inspected["written_by"].get<std::string>().rfind("springbok ", 0), 0u) << inspected["written_by"];
  EXPECT_EQ(inspected["written"].get<std::string>().size(), std::string("2026-01-01T00:00:00Z").size());
  EXPECT_EQ(inspected["hung_workers"], 0) << "no worker went silent in-process";
  EXPECT_EQ(inspected["hung_requests_copied"], 0);
  EXPECT_TRUE(inspected["running"].is_null()) << "no process writes an ended run";
  for (const char* added : {"file", "config_source", "generations_done", "complete", "running", "written",
                            "written_by", "hung_workers", "hung_requests_copied"})
    inspected.erase(added);
  EXPECT_EQ(inspected, nlohmann::json::parse(read(temp("inspect_summary.json"))));

  const Outcome text = springbok("inspect " + run.string());
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("generation 2 of 2, complete"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("champion i"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("checkpoint written 20"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("recording generation 1 (its history rows and checkpoint) took "), std::string::npos)
      << text.out;

  const fs::path not_run = temp("not_a_run.h5");
  std::ofstream(not_run) << "text";
  const Outcome refused = springbok("inspect " + not_run.string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("run file " + not_run.string() + ": is not an HDF5 file"), std::string::npos)
      << refused.err;
}

// `replay` re-simulates an individual from the genome the run recorded and
// finds its fitness bit for bit; a recorded fitness that the simulation does
// not give back is reported as a difference (exit 1); an id the history does
// not hold, or not an id at all, is bad input naming it.
TEST(ReplayCli, AnIndividualReplaysToItsRecordedFitness) {
  const fs::path run = temp("replay.h5");
  fs::remove(run);   // a run file is not replaced without --force
  const Outcome evolved =
      springbok("evolve --config " + config("gait.toml") + " --generations 2 --threads 2 --out " + run.string());
  ASSERT_EQ(evolved.exit_code, 0) << evolved.err;

  const Outcome champion = springbok("replay " + run.string());
  EXPECT_EQ(champion.exit_code, 0) << champion.out << champion.err;
  EXPECT_NE(champion.out.find("the same, bit for bit"), std::string::npos) << champion.out;

  const fs::path trajectory = temp("replay_trajectory.h5");
  fs::remove(trajectory);
  const Outcome early = springbok("replay " + run.string() + " --id i1.g0.n3 --threads 1 --out " + trajectory.string());
  EXPECT_EQ(early.exit_code, 0) << early.out << early.err;
  EXPECT_NE(early.out.find("i1.g0.n3 of " + run.string() + " (generation 0, island 1)"), std::string::npos)
      << early.out;
  EXPECT_TRUE(fs::exists(trajectory));

  const Outcome absent = springbok("replay " + run.string() + " --id i1.g9.n0");
  EXPECT_EQ(absent.exit_code, 2);
  EXPECT_NE(absent.err.find("has no evaluation of i1.g9.n0"), std::string::npos) << absent.err;
  const Outcome junk = springbok("replay " + run.string() + " --id champion");
  EXPECT_EQ(junk.exit_code, 2);
  EXPECT_NE(junk.err.find("--id champion: not an individual's name"), std::string::npos) << junk.err;

  // the recorded fitnesses changed behind the run's back: the replay does not match them
  const fs::path history = temp("replay.history.h5");
  const std::string tamper =
      "/usr/bin/python3 -c \"import h5py; f = h5py.File('" + history.string() +
      "', 'r+'); f['evaluations/fitness'][:] = f['evaluations/fitness'][:] + 1e-12\"";
  ASSERT_EQ(std::system(tamper.c_str()), 0) << "python3-h5py is needed to tamper with the history";
  const Outcome changed = springbok("replay " + run.string());
  EXPECT_EQ(changed.exit_code, 1) << changed.out;
  EXPECT_NE(changed.out.find("DIFFERENT"), std::string::npos) << changed.out;
}

// `report` of several runs (their histories among the arguments, as a glob
// gives them) writes its charts and index.html naming every run; a history
// alone is refused naming its run file.
TEST(ReportCli, ChartsAndAnIndexOfSeveralRuns) {
  const fs::path dir = temp("report");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string files;
  for (const char* algorithm : {"ga", "random_search"})
    for (const char* seed : {"1", "2"}) {
      const fs::path run = dir / (std::string(algorithm) + "-" + seed + ".h5");
      const Outcome evolved = springbok("evolve --config " + config("gait.toml") + " --generations 2 --threads 2 --seed " +
                                        seed + " --algorithm " + algorithm + " --out " + run.string());
      ASSERT_EQ(evolved.exit_code, 0) << evolved.err;
      files += " " + run.string() + " " + (dir / (std::string(algorithm) + "-" + seed + ".history.h5")).string();
    }
  const fs::path out = dir / "report";
  const Outcome report = springbok("report --no-video --out " + out.string() + files);
  ASSERT_EQ(report.exit_code, 0) << report.out << report.err;
  for (const char* chart : {"fitness.png", "evaluations.png", "diversity.png", "migrations.png"}) {
    EXPECT_GT(fs::file_size(out / chart), 5000u) << chart;   // an empty 800 x 500 figure takes about 3 KB
    EXPECT_EQ(read(out / chart).substr(1, 3), "PNG") << chart;
  }
  const std::string index = read(out / "index.html");
  for (const char* run : {"ga-1.h5", "ga-2.h5", "random_search-1.h5", "random_search-2.h5"})
    EXPECT_NE(index.find(run), std::string::npos) << run;
  EXPECT_EQ(index.find("history.h5"), std::string::npos) << "a history was reported as a run";

  const Outcome alone = springbok("report --no-video --out " + out.string() + " " + (dir / "ga-1.history.h5").string());
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.err.find("ga-1.history.h5 is a run's history: give its run file (" + (dir / "ga-1.h5").string() + ")"),
            std::string::npos)
      << alone.err;
  const fs::path not_run = temp("not_a_run.h5");
  std::ofstream(not_run) << "text";
  const Outcome refused = springbok("report --no-video --out " + out.string() + " " + not_run.string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("run file " + not_run.string() + ": is not an HDF5 file"), std::string::npos) << refused.err;
}
