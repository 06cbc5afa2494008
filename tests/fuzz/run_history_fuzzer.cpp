// Run histories (io/run_history.hpp): any bytes, as a file, with any query
// (history_query.hpp) give the rows asked for or a RunFileError; the rows
// read are as many as asked, and a found evaluation is the one asked for.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "hdf5_support.hpp"
#include "history_query.hpp"
#include "io/run_file_error.hpp"
#include "io/run_history.hpp"

using namespace springbok;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::NoHdf5ObjectLeftOpen leaves_nothing_open;
  if (size < fuzz::kQueryBytes) return 0;
  const std::size_t file_bytes = size - fuzz::kQueryBytes;
  const fuzz::HistoryQuery q = fuzz::read_query(data + file_bytes);
  const std::string path = fuzz::write_scratch("run.history.h5", data, file_bytes);
  try {
    const std::vector<GenerationReport> reports = read_history(path, q.run_id, q.islands, q.length);
    fuzz::require(reports.size() == q.length.generations, "the history has the generations asked for");
    std::uint64_t migrations = 0;
    for (const GenerationReport& r : reports) {
      fuzz::require(r.islands.size() == q.islands.size(), "every generation has the islands asked for");
      migrations += r.migrations.size();
    }
    fuzz::require(migrations == q.length.migrations, "the history has the migrations asked for");
  } catch (const RunFileError&) {
  }
  try {
    last_record_s(path, q.run_id, q.length);
  } catch (const RunFileError&) {
  }
  try {
    if (const auto found = find_evaluation(path, q.run_id, q.id, q.length))
      fuzz::require(found->individual.id == q.id, "the evaluation found is the one asked for");
  } catch (const RunFileError&) {
  }
  return 0;
}
