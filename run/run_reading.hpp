// Run files read back as the runs they hold, for whoever reads a run without
// running it (`springbok inspect`, the Python module's open_run): a run file
// alone, or the run files of every job of a split run merged into the one
// run they make (evolution/merge_groups.hpp), and the document `inspect
// --json` prints for it. Reading takes no lock and writes nothing: a run
// being written goes on undisturbed (io/run_lock.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evolution/evolve.hpp"
#include "io/run_file.hpp"
#include "io/run_lock.hpp"

namespace springbok {

// One run as read back: its files (one, or one per job of a split run, in
// group order) and what they hold together.
struct StoredRun {
  std::vector<std::string> files;
  std::vector<RunRecord> records;   // one per file, in group order
  EvolutionResult result;           // the run so far, as evolve() would have returned it then
  bool complete = true;             // every file's run reached its last generation
  std::vector<RunWriter> writers;   // who writes each file's run now (its history's lock)
};

// The files in order, each a run, except that those of one split run (the
// same run id, a group count above 1) make one, at the place of its first;
// one job's file alone is that job's islands. Throws RunFileError for a file
// that cannot be read, std::invalid_argument for a split run missing a job
// or given one twice.
std::vector<StoredRun> read_runs(const std::vector<std::string>& files);

// Workers found silent over the run (every job's, for a split run).
struct HungCounts {
  std::uint64_t workers = 0, requests_copied = 0;
};
HungCounts hung_counts(const StoredRun& run);

// What `springbok inspect --json` prints for the run: evolve --summary's
// document with file(s), written, written_by, running, generations_done,
// complete and the hung-worker counts.
nlohmann::json inspect_json(const StoredRun& run);

}  // namespace springbok
