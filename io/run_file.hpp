// The run file of `springbok evolve --out RUN.h5`: a checkpoint from which
// `springbok evolve --resume RUN.h5` continues exactly as if the run had not
// stopped, the champion, and links to the run's history (io/run_history.hpp),
// so that h5py reads RUN.h5's /history, /migrations and /evaluations as if
// they were in it. Its size does not grow with the run: rewritten whole after
// every checkpointed generation beside the old one, flushed to the disk, then
// renamed over it, the old one kept as RUN.h5.prev: a crash or a power cut
// leaves the previous checkpoint, never half a file. Layout: the comment at
// the top of run_file.cpp.
#pragma once

#include <string>
#include <vector>

#include "evolution/evolve.hpp"
#include "evolution/config.hpp"
#include "io/run_file_error.hpp"
#include "io/run_history.hpp"

namespace springbok {

struct RunRecord {
  // names the run across its resumes (which may change its config's
  // generations): the config hash it started with
  std::uint64_t run_id = 0;
  EvolutionConfig config;       // as run, command-line overrides applied
  std::string config_source;    // the config file it came from
  std::string config_text;      // that file's text
  std::string champion_genome;  // the champion's genome as JSON, for readers
  std::string champion_scene;   // where the run writes its champion's scene, relative to
                                // the run file's folder; "" for none
  ArchipelagoState archipelago; // the checkpoint
  HistoryLength history;        // the rows of the run's history it goes with
  // the history's file: written beside the run file as history_file_of(it);
  // read back as the path the run file names
  std::string history_file;
  bool complete = false;        // the run reached its last generation
  // workers reported silent past their time limit (master/hang_watch.hpp),
  // and their requests whose candidates went to other workers, over the run
  // up to this checkpoint (its resumes included)
  std::uint64_t hung_workers = 0, hung_requests_copied = 0;
  // a split run's job: its group, and the folder of migrant files
  // (io/migrant_files.hpp) it shares with the others, relative to the run
  // file's folder when written, read back as a path; migrants_wait: the
  // jobs wait for the migrants they are owed (deterministic)
  IslandGroup group;
  std::string migrants;
  bool migrants_wait = true;
  // read back only (write_run_file sets them): when the file was written, UTC
  // ISO 8601, and by which build ("springbok VERSION (COMMIT)")
  std::string written, written_by;
};

// The islands a run file's checkpoint and history hold: all, or its group's.
IslandRange islands_of(const RunRecord& record);

void write_run_file(const std::string& path, const RunRecord& record);

// The checkpoint, not the history. Throws RunFileError (a file that is not a
// springbok run file, of another format version, or whose checkpoint does not
// decode; the message names the file and the problem).
RunRecord read_run_file(const std::string& path);

// The checkpoint with the history it goes with, read from the run's history
// file. Throws RunFileError.
Checkpoint read_checkpoint(const RunRecord& record);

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
