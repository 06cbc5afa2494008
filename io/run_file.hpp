// The run file of `springbok evolve --out RUN.h5`: the run's history in plain
// HDF5 tables (for h5py, pandas, plots) and a checkpoint from which
// `springbok evolve --resume RUN.h5` continues exactly as if the run had not
// stopped. Rewritten whole after every checkpointed generation beside the old
// one, flushed to the disk, then renamed over it, the old one kept as
// RUN.h5.prev: a crash or a power cut leaves the previous checkpoint, never
// half a file. Layout: the comment at the top of run_file.cpp.
#pragma once

#include <stdexcept>
#include <string>

#include "evolution/archipelago.hpp"
#include "evolution/config.hpp"

namespace springbok {

struct RunRecord {
  EvolutionConfig config;       // as run, command-line overrides applied
  std::string config_source;    // the config file it came from
  std::string config_text;      // that file's text
  std::string champion_genome;  // the champion's genome as JSON, for readers
  std::string champion_scene;   // where the run writes its champion's scene, relative to
                                // the run file's folder; "" for none
  Checkpoint checkpoint;
  bool complete = false;        // the run reached its last generation
  // read back only (write_run_file sets them): when the file was written, UTC
  // ISO 8601, and by which build ("springbok VERSION (COMMIT)")
  std::string written, written_by;
};

// A file that is not a springbok run file, of another format version, or
// whose checkpoint does not decode; the message names the file and the problem.
class RunFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void write_run_file(const std::string& path, const RunRecord& record);

// Throws RunFileError.
RunRecord read_run_file(const std::string& path);

// The file a previous write_run_file(path) replaced.
std::string previous_run_file(const std::string& path);

// The checkpoint to resume from: `path`'s, or, when `path` cannot be read and
// its previous file can, that one's, `path` then being renamed to
// PATH.corrupt (kept, not lost) and `note` saying so. Throws RunFileError
// naming `path`'s problem when neither can be read.
struct LatestRun {
  RunRecord record;
  std::string note;   // empty when `path` itself was read
};
LatestRun read_latest_run_file(const std::string& path);

}  // namespace springbok
