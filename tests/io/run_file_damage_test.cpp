// The readers of run files and histories close every HDF5 identifier they
// open, on every path: each of 200 damaged copies of a run's files (a fixed
// seed: bytes flipped, the file cut short, blocks zeroed), read or refused,
// leaves no file, group, dataset, attribute or datatype open. (HDF5 1.10.8
// itself keeps some memory of an object header that failed its checksum;
// io/hdf5_helpers.hpp's quiet_library says what that means at exit.)
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include <gtest/gtest.h>

#include "io/file_format.hpp"
#include "io/run_file.hpp"
#include "toy_run.hpp"

namespace springbok {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

ssize_t open_count(unsigned types) { return H5Fget_obj_count(H5F_OBJ_ALL, types); }

TEST(RunFileDamage, ReadersLeaveNoHdf5ObjectOpenOnAnyPath) {
  const fs::path dir = fs::temp_directory_path() / "springbok_run_file_damage";
  fs::remove_all(dir);
  fs::create_directories(dir / "clean");
  EvolutionConfig config = test::small_gait_config();
  config.run.generations = 2;
  {
    test::RunRecorder recorder;
    test::record_toy_run(recorder, config, (dir / "clean" / "run.history.h5").string());
    write_run_file((dir / "clean" / "run.h5").string(), recorder.record);
  }
  ASSERT_EQ(open_count(H5F_OBJ_FILE | H5F_OBJ_GROUP | H5F_OBJ_DATASET | H5F_OBJ_ATTR), 0);
  const ssize_t datatypes_at_start = open_count(H5F_OBJ_DATATYPE);   // the library's predefined ones

  std::mt19937_64 random(7);
  const auto below = [&](std::size_t n) { return static_cast<std::size_t>(random() % n); };
  const fs::path work = dir / "work";
  int refused = 0;
  for (int k = 0; k < 200; ++k) {
    fs::remove_all(work);
    fs::create_directories(work);
    for (const char* f : {"run.h5", "run.history.h5"}) fs::copy_file(dir / "clean" / f, work / f);
    const fs::path target = work / (k % 2 ? "run.h5" : "run.history.h5");
    std::string bytes = read_bytes(target);
    const std::size_t kind = below(4), at = below(bytes.size());
    if (kind < 2) bytes[at] = static_cast<char>(bytes[at] ^ static_cast<char>(1 + below(255)));
    else if (kind == 2) bytes.resize(at);
    else {
      const std::size_t n = std::min<std::size_t>(1 + below(512), bytes.size() - at);
      bytes.replace(at, n, n, '\0');
    }
    std::ofstream(target, std::ios::binary | std::ios::trunc) << bytes;

    const std::string run = (work / "run.h5").string();
    hdf5_file_format(run);
    hdf5_file_format((work / "run.history.h5").string());
    try {
      const RunRecord record = read_run_file(run);
      read_checkpoint(record);
      last_record_s(record.history_file, record.run_id, record.history);
      find_evaluation(record.history_file, record.run_id, record.archipelago.champion.id, record.history);
    } catch (const RunFileError&) {
      ++refused;
    }
    EXPECT_EQ(open_count(H5F_OBJ_FILE), 0) << "case " << k;
    EXPECT_EQ(open_count(H5F_OBJ_GROUP | H5F_OBJ_DATASET | H5F_OBJ_ATTR), 0) << "case " << k;
    EXPECT_EQ(open_count(H5F_OBJ_DATATYPE), datatypes_at_start) << "case " << k;
  }
  EXPECT_GT(refused, 50) << "the damage was mostly not damage";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace springbok
