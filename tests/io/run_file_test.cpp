// The run file: a checkpoint read back continues the run exactly; a file that
// is not HDF5, not springbok's, of another format version or with a damaged
// checkpoint is refused with a message naming the file and the problem.
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include <gtest/gtest.h>

#include "../evolution/fixtures.hpp"
#include "../root_attribute.hpp"
#include "body/genome_space.hpp"
#include "core/build_info.hpp"
#include "io/hdf5_helpers.hpp"
#include "io/run_file.hpp"
#include "io/run_lock.hpp"
#include "proto/codec.hpp"
#include "toy_run.hpp"

namespace springbok {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("springbok_run_file_" + name); }

// a toy run checkpointed after generation 2 (its history going on to the
// end), its record, and the same run to the end
struct Runs {
  EvolutionConfig config = test::small_gait_config();
  RunRecord record;
  std::string straight;
};

// `name` names its history file: ctest runs the cases side by side, each needs its own
Runs make_runs(const std::string& name) {
  Runs runs;
  runs.config.run.generations = 5;
  auto space = make_genome_space(runs.config.genome, runs.config.body, runs.config.physics);
  test::ToyEvaluator evaluator(runs.config.genome);
  runs.straight = test::fingerprint(evolve(runs.config, *space, evaluator));
  test::RunRecorder recorder;
  recorder.checkpoint_after = 2;
  test::record_toy_run(recorder, runs.config, temp(name + ".history.h5").string());
  runs.record = recorder.record;
  return runs;
}

// flips one bit in the middle of the checkpoint
void damage_checkpoint(const fs::path& path) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t dataset = H5Dopen2(file, "checkpoint/state", H5P_DEFAULT);
  const hid_t space = H5Dget_space(dataset);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(dataset, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
  bytes[bytes.size() / 2] ^= 0x40;
  H5Dwrite(dataset, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
  H5Sclose(space);
  H5Dclose(dataset);
  H5Fclose(file);
}

std::string error_reading(const fs::path& path) {
  try {
    read_run_file(path.string());
  } catch (const RunFileError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFile, ACheckpointReadBackContinuesTheRunExactly) {
  const Runs runs = make_runs("ACheckpointReadBackContinuesTheRunExactly");
  const fs::path path = temp("resume.h5");
  write_run_file(path.string(), runs.record);
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  const RunRecord back = read_run_file(path.string());
  EXPECT_EQ(back.config_source, "toy.toml");
  EXPECT_EQ(back.config_text, "# toy\n");
  EXPECT_EQ(back.archipelago.generation, 2u);
  EXPECT_EQ(fs::path(back.history_file), fs::path(runs.record.history_file));
  const Checkpoint checkpoint = read_checkpoint(back);
  EXPECT_EQ(checkpoint.history.size(), 3u);
  EXPECT_EQ(test_files::root_text_attribute(path.string(), "springbok_commit"), build_info().commit);
  EXPECT_EQ(test_files::root_text_attribute(path.string(), "springbok_version"), build_info().version);

  auto space = make_genome_space(back.config.genome, back.config.body, back.config.physics);
  test::ToyEvaluator evaluator(back.config.genome);
  const EvolutionResult resumed = evolve(back.config, *space, evaluator, nullptr, {}, &checkpoint);
  EXPECT_EQ(test::fingerprint(resumed), runs.straight);
}

TEST(RunFile, ForeignOrDamagedFilesAreRefusedByName) {
  const Runs runs = make_runs("ForeignOrDamagedFilesAreRefusedByName");

  const fs::path text = temp("text.h5");
  std::ofstream(text) << "not hdf5 at all";
  EXPECT_NE(error_reading(text).find("run file " + text.string() + ": is not an HDF5 file"), std::string::npos);
  EXPECT_NE(error_reading(temp("absent.h5")).find("no such file"), std::string::npos);

  const fs::path foreign = temp("foreign.h5");
  H5Fclose(H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  EXPECT_NE(error_reading(foreign).find("is not a springbok run file (no 'format' attribute)"), std::string::npos);

  const fs::path damaged = temp("damaged.h5");
  write_run_file(damaged.string(), runs.record);
  damage_checkpoint(damaged);
  EXPECT_NE(error_reading(damaged).find("the checkpoint is damaged"), std::string::npos) << error_reading(damaged);

  // another format version
  const fs::path newer = temp("newer.h5");
  write_run_file(newer.string(), runs.record);
  test_files::set_root_int_attribute(newer.string(), "format_version", 99);
  EXPECT_NE(error_reading(newer).find("run-file format version 99"), std::string::npos);
}

TEST(RunFile, AFailedWriteLeavesTheLastCheckpointInPlace) {
  const Runs runs = make_runs("AFailedWriteLeavesTheLastCheckpointInPlace");
  const fs::path dir = temp("dir");
  fs::create_directories(dir);
  const fs::path path = dir / "run.h5";
  write_run_file(path.string(), runs.record);
  // the temporary's name taken by a directory: the next write fails
  fs::create_directories(path.string() + ".tmp");
  EXPECT_THROW(write_run_file(path.string(), runs.record), std::runtime_error);
  EXPECT_EQ(read_run_file(path.string()).archipelago.generation, 2u);
  fs::remove_all(dir);
}

// a fresh folder with run.h5 written twice, at generation 1 then 2; its path
std::string written_twice(const Runs& runs, const std::string& folder) {
  const fs::path dir = temp(folder);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "run.h5").string();
  RunRecord earlier = runs.record;
  earlier.archipelago.generation = 1;
  write_run_file(path, earlier);
  EXPECT_FALSE(fs::exists(previous_run_file(path)));   // the first write replaced nothing
  write_run_file(path, runs.record);
  return path;
}

TEST(RunFile, EachWriteKeepsThePreviousCheckpoint) {
  const Runs runs = make_runs("EachWriteKeepsThePreviousCheckpoint");
  const std::string path = written_twice(runs, "previous");
  EXPECT_EQ(read_run_file(path).archipelago.generation, 2u);
  EXPECT_EQ(read_run_file(previous_run_file(path)).archipelago.generation, 1u);
  const LatestRun latest = read_latest_run_file(path);
  EXPECT_EQ(latest.record.archipelago.generation, 2u);
  EXPECT_EQ(latest.note, "");
  fs::remove_all(fs::path(path).parent_path());
}

TEST(RunFile, ADamagedCheckpointFallsBackToThePreviousOneAndIsKept) {
  const Runs runs = make_runs("ADamagedCheckpointFallsBackToThePreviousOneAndIsKept");
  const std::string path = written_twice(runs, "fallback");
  damage_checkpoint(path);

  const LatestRun latest = read_latest_run_file(path);
  EXPECT_EQ(latest.record.archipelago.generation, 1u);
  EXPECT_NE(latest.note.find("the checkpoint is damaged"), std::string::npos) << latest.note;
  EXPECT_NE(latest.note.find("kept as " + path + ".corrupt; resuming from " + path + ".prev (generation 1)"),
            std::string::npos)
      << latest.note;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(path + ".corrupt"));

  // neither readable: the latest one's problem is the error
  write_run_file(path, runs.record);
  damage_checkpoint(path);
  damage_checkpoint(previous_run_file(path));
  try {
    read_latest_run_file(path);
    ADD_FAILURE() << "read a damaged file";
  } catch (const RunFileError& e) {
    EXPECT_NE(std::string(e.what()).find("run file " + path + ": the checkpoint is damaged"), std::string::npos)
        << e.what();
  }
  fs::remove_all(fs::path(path).parent_path());
}

// A newer build's run file is no damage: it is refused as it is, not set
// aside for the previous checkpoint (which would be just as foreign).
TEST(RunFile, AnotherFormatVersionIsRefusedAndLeftAsItIs) {
  const Runs runs = make_runs("AnotherFormatVersionIsRefusedAndLeftAsItIs");
  const std::string path = written_twice(runs, "version");
  test_files::set_root_int_attribute(path, "format_version", 99);
  try {
    read_latest_run_file(path);
    ADD_FAILURE() << "read a file of format version 99";
  } catch (const ForeignRunFileError& e) {
    EXPECT_NE(std::string(e.what()).find("is of run-file format version 99; this build reads"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".corrupt"));
  fs::remove_all(fs::path(path).parent_path());
}

// the run file's /history, /migrations and /evaluations are the history file's
TEST(RunFile, ItsHistoryTablesAreLinksToTheHistoryFile) {
  const Runs runs = make_runs("ItsHistoryTablesAreLinksToTheHistoryFile");
  const fs::path path = temp("linked.h5");
  write_run_file(path.string(), runs.record);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* table : {"history/best", "migrations/id", "evaluations/genomes"}) {
    const hid_t dataset = H5Dopen2(file, table, H5P_DEFAULT);
    EXPECT_GE(dataset, 0) << table;
    if (dataset >= 0) H5Dclose(dataset);
  }
  // every generation recorded (5 + generation 0), past the checkpoint's 3
  const hid_t generation = H5Dopen2(file, "history/generation", H5P_DEFAULT);
  const hid_t space = H5Dget_space(generation);
  EXPECT_EQ(H5Sget_simple_extent_npoints(space), 6);
  H5Sclose(space);
  H5Dclose(generation);
  H5Fclose(file);
}

TEST(RunFile, AHistoryFileThatIsNoFileNameIsRefusedByName) {
  // found by tests/fuzz/run_file_fuzzer: a run file naming no history file
  // was read, and could not be written again
  const Runs runs = make_runs("history_name");
  const fs::path path = temp("history_name.h5");
  for (const std::string name : {"", "sub/run.history.h5", ".."}) {
    write_run_file(path.string(), runs.record);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Adelete(file, "history_file");
    h5::write_string(file, "history_file", name, path.string());
    H5Fclose(file);
    EXPECT_NE(error_reading(path).find("its history_file '" + name + "' is not the name of a file in its folder"),
              std::string::npos)
        << error_reading(path);
  }
}

TEST(RunHistory, ReopeningCutsItBackToTheCheckpoint) {
  const Runs runs = make_runs("cut");
  const auto hash = runs.record.run_id;
  const IslandRange islands = islands_of(runs.record);
  HistoryWriter::reopen(runs.record.history_file, hash, islands, runs.record.history);
  HistoryLength all = runs.record.history;
  all.generations = 6;
  try {
    read_history(runs.record.history_file, hash, islands, all);
    ADD_FAILURE() << "read rows that were cut";
  } catch (const RunFileError& e) {
    EXPECT_NE(std::string(e.what()).find("run history " + runs.record.history_file + ": history/generation has 3 rows"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_history(runs.record.history_file, hash, islands, runs.record.history).size(), 3u);
}

TEST(RunHistory, ForeignHistoriesAreRefusedByName) {
  const Runs runs = make_runs("foreign");
  const IslandRange islands = islands_of(runs.record);
  try {
    HistoryWriter::reopen(runs.record.history_file, runs.record.run_id + 1, islands, runs.record.history);
    ADD_FAILURE() << "reopened another run's history";
  } catch (const RunFileError& e) {
    EXPECT_NE(std::string(e.what()).find(runs.record.history_file + ": belongs to another run"), std::string::npos)
        << e.what();
  }
  const fs::path text = temp("text.history.h5");
  std::ofstream(text) << "not hdf5";
  EXPECT_THROW(read_history(text.string(), 0, islands, {}), RunFileError);
}

// a history cut short (a disk that filled, a copy that stopped) is refused by name, not misread
TEST(RunHistory, ATornHistoryIsRefusedByName) {
  const Runs runs = make_runs("torn");
  const IslandRange islands = islands_of(runs.record);
  fs::resize_file(runs.record.history_file, fs::file_size(runs.record.history_file) / 2);
  try {
    HistoryWriter::reopen(runs.record.history_file, runs.record.run_id, islands, runs.record.history);
    ADD_FAILURE() << "reopened a torn history";
  } catch (const RunFileError& e) {
    EXPECT_NE(std::string(e.what()).find("run history " + runs.record.history_file + ": "), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_history(runs.record.history_file, runs.record.run_id, islands, runs.record.history), RunFileError);
}

TEST(RunHistory, EveryEvaluationIsRecordedWithItsGenome) {
  const Runs runs = make_runs("evaluations");
  const auto hash = runs.record.run_id;
  // the toy run: 2 islands of 6, then 2 x 5 offspring a generation
  EXPECT_EQ(runs.record.history.evaluations, 12u + 2 * 10u);
  const Individual& champion = runs.record.archipelago.champion;
  const auto found = find_evaluation(runs.record.history_file, hash, champion.id, runs.record.history);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->individual.parents, champion.parents);
  EXPECT_EQ(found->individual.fitness.value, champion.fitness.value);
  EXPECT_EQ(test::genome_bits(found->individual.genome), test::genome_bits(champion.genome));
  EXPECT_FALSE(find_evaluation(runs.record.history_file, hash, make_id(0, 4, 0), runs.record.history).has_value());
}

TEST(RunHistory, TablesOfAnotherNumberOfColumnsAreRefusedByName) {
  // found by tests/fuzz/run_history_fuzzer: the history of two islands read
  // for one wrote its two columns into a buffer of one (a heap overflow)
  const Runs runs = make_runs("columns");
  try {
    read_history(runs.record.history_file, runs.record.run_id, IslandRange{0, 1}, runs.record.history);
    ADD_FAILURE() << "two columns were read as one";
  } catch (const RunFileError& e) {
    EXPECT_NE(std::string(e.what()).find("table best has 2 columns, not 1"), std::string::npos) << e.what();
  }
}

// sets row `row` of the uint32 table `name` of the evaluations group
void set_evaluation_u32(const std::string& path, const char* name, hsize_t row, std::uint32_t value) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t group = H5Gopen2(file, "evaluations", H5P_DEFAULT);
  const hid_t dataset = H5Dopen2(group, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(dataset);
  const hsize_t count = 1;
  H5Sselect_hyperslab(space, H5S_SELECT_SET, &row, nullptr, &count, nullptr);
  const hid_t one = H5Screate_simple(1, &count, nullptr);
  H5Dwrite(dataset, H5T_NATIVE_UINT32, one, space, H5P_DEFAULT, &value);
  H5Sclose(one);
  H5Sclose(space);
  H5Dclose(dataset);
  H5Gclose(group);
  H5Fclose(file);
}

TEST(RunHistory, AGenomeSizePastTheCheckpointsBytesIsRefusedBeforeItIsAllocated) {
  // found by tests/fuzz/run_history_fuzzer: a damaged genome_size of 3 GB was
  // allocated before the genomes table was found shorter
  const Runs runs = make_runs("genome_size");
  const Individual& first = runs.record.archipelago.islands[0].population[0];
  // every row, whichever holds `first`
  for (hsize_t r = 0; r < runs.record.history.evaluations; ++r)
    set_evaluation_u32(runs.record.history_file, "genome_size", r, 3'000'000'000u);
  try {
    find_evaluation(runs.record.history_file, runs.record.run_id, first.id, runs.record.history);
    ADD_FAILURE() << "a genome of 3 GB was read";
  } catch (const RunFileError& e) {
    EXPECT_NE(std::string(e.what()).find("(3000000000 bytes at "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lies past the " + std::to_string(runs.record.history.genome_bytes) +
                                         " bytes of genomes the checkpoint goes with"),
              std::string::npos)
        << e.what();
  }
}

TEST(RunHistory, ATableThatDoesNotStoreItsRowsIsRefusedBeforeItIsRead) {
  // found by tests/fuzz/run_history_fuzzer: a damaged compact table of 14 x 2
  // values claiming a 1-byte buffer made HDF5 read past that buffer. Here
  // parents is written again contiguous and never filled: it stores 0 bytes.
  const Runs runs = make_runs("unstored_table");
  const hid_t file = H5Fopen(runs.record.history_file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t group = H5Gopen2(file, "evaluations", H5P_DEFAULT);
  const hid_t old = H5Dopen2(group, "parents", H5P_DEFAULT);
  const hid_t old_space = H5Dget_space(old);
  hsize_t dims[2];
  H5Sget_simple_extent_dims(old_space, dims, nullptr);
  H5Sclose(old_space);
  H5Dclose(old);
  H5Ldelete(group, "parents", H5P_DEFAULT);
  const hid_t space = H5Screate_simple(2, dims, nullptr);  // of fixed size, as a contiguous dataset must be
  H5Dclose(H5Dcreate2(group, "parents", H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Sclose(space);
  const hsize_t values = dims[0] * dims[1];
  H5Gclose(group);
  H5Fclose(file);
  const Individual& first = runs.record.archipelago.islands[0].population[0];
  try {
    find_evaluation(runs.record.history_file, runs.record.run_id, first.id, runs.record.history);
    ADD_FAILURE() << "a table storing none of its rows was read";
  } catch (const RunFileError& e) {
    EXPECT_NE(std::string(e.what()).find("table parents stores 0 bytes, fewer than its " + std::to_string(values) +
                                         " values of 8 bytes take"),
              std::string::npos)
        << e.what();
  }
}

// A history being written is locked for as long as its writer lives: a second
// writer (another process, or another description in this one) is refused
// before it truncates a byte, and the probe the CLI asks sees it.
TEST(RunHistory, ASecondWriterIsRefusedWhileTheFirstLives) {
  const std::string path = temp("locked.history.h5").string();
  const IslandRange islands{0, 2};
  {
    const HistoryWriter first = HistoryWriter::create(path, 7, islands, "m");
    EXPECT_TRUE(file_in_use(path));
    const auto size = fs::file_size(path);
    for (const bool reopen : {false, true}) {
      try {
        if (reopen)
          HistoryWriter::reopen(path, 7, islands, {});
        else
          HistoryWriter::create(path, 7, islands, "m");
        ADD_FAILURE() << "a second writer was let in (reopen " << reopen << ")";
      } catch (const RunFileError& e) {
        EXPECT_NE(std::string(e.what()).find(path + ": another process is writing this run"), std::string::npos)
            << e.what();
      }
      EXPECT_EQ(fs::file_size(path), size);
    }
  }
  EXPECT_FALSE(file_in_use(path));
  EXPECT_NO_THROW(HistoryWriter::reopen(path, 7, islands, {}));
  fs::remove(path);
}

}  // namespace
}  // namespace springbok
