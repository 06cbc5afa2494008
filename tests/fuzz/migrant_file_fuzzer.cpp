// Migrant files (io/migrant_files.hpp): any bytes, as a file, give the
// migrants it holds or a MigrantFileError. What is read is written again and
// reads back the same.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "hdf5_support.hpp"
#include "io/migrant_files.hpp"
#include "proto/codec.hpp"
#include "evolution/serialize.hpp"

using namespace springbok;

namespace {

std::string fields(const MigrantFile& m) {
  return proto::portable_bytes(m.run_id, m.from, m.generation, m.to_group, m.migrants);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::NoHdf5ObjectLeftOpen leaves_nothing_open;
  const std::string path = fuzz::write_scratch("i0.g1.to0.migrants.h5", data, size);
  MigrantFile file;
  try {
    file = read_migrant_file(path);
  } catch (const MigrantFileError&) {
    return 0;
  }
  const std::string again = fuzz::scratch_path("again.migrants.h5");
  write_migrant_file(again, file);
  fuzz::require(fields(read_migrant_file(again)) == fields(file), "a migrant file read, written and read again is the same");
  return 0;
}
