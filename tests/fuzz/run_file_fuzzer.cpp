// Run files (io/run_file.hpp): any bytes, as a file, give a run record or a
// RunFileError. What is read is written again and reads back the same.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "hdf5_support.hpp"
#include "io/file_format.hpp"
#include "io/run_file.hpp"
#include "proto/codec.hpp"
#include "evolution/serialize.hpp"

using namespace springbok;

namespace {

// every field write_run_file keeps, as bytes
std::string fields(const RunRecord& r) {
  return proto::portable_bytes(r.run_id, r.config, r.config_source, r.config_text, r.champion_scene, r.archipelago,
                               r.history.generations, r.history.migrations, r.history.evaluations,
                               r.history.genome_bytes, r.history.cause_bytes, r.history_file, r.complete,
                               r.group.index, r.group.count, r.migrants, r.migrants_wait);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::NoHdf5ObjectLeftOpen leaves_nothing_open;
  const std::string path = fuzz::write_scratch("run.h5", data, size);
  hdf5_file_format(path);
  RunRecord record;
  try {
    record = read_run_file(path);
  } catch (const RunFileError&) {
    return 0;
  }
  const std::string again = fuzz::scratch_path("again.h5");
  write_run_file(again, record);
  fuzz::require(fields(read_run_file(again)) == fields(record), "a run file read, written and read again is the same");
  return 0;
}
