// A run's history, in a file beside its run file (RUN.h5's is
// RUN.history.h5) that grows by a few rows after every generation and is never
// rewritten: recording generation 10,000 costs what recording generation 10
// did. It holds every generation's island statistics, every migration and
// every evaluation (id, parents, fitness or the cause of its invalidity,
// worker, cost and genome), for plots after the run and for `springbok replay`.
// The run file's checkpoint says how many rows of each table it goes with;
// rows past those (a generation recorded after the last checkpoint) are cut
// when the run resumes. Layout: the comment at the top of run_history.cpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "evolution/archipelago.hpp"
#include "io/run_lock.hpp"

namespace springbok {

// How far a history goes: its rows per table.
struct HistoryLength {
  std::uint64_t generations = 0, migrations = 0, evaluations = 0, genome_bytes = 0, cause_bytes = 0;
};

// RUN.h5 -> RUN.history.h5 (in the same folder).
std::string history_file_of(const std::string& run_file);

class HistoryWriter {
 public:
  // A new, empty history at `path` (replacing any) for the run `run_id`
  // (RunRecord::run_id) of `islands` (all, or a split run's group). Both
  // throw RunFileError, before any write, when another process writes `path`.
  static HistoryWriter create(std::string path, std::uint64_t run_id, IslandRange islands,
                              const char* fitness_units);
  // The history at `path`, cut back to `keep`. Throws RunFileError when it is
  // not this run's history or is shorter than `keep`.
  static HistoryWriter reopen(std::string path, std::uint64_t run_id, IslandRange islands,
                              HistoryLength keep);

  // Appends one generation's rows, then flushes the file to the disk.
  // `previous_record_s`: the seconds recording the generation before took
  // (its rows and its checkpoint), NaN when unknown.
  void append(const GenerationReport& report, double previous_record_s);

  const std::string& path() const { return path_; }
  const HistoryLength& length() const { return length_; }

 private:
  HistoryWriter(std::string path, RunLock lock, IslandRange islands, HistoryLength length)
      : path_(std::move(path)), lock_(std::move(lock)), islands_(islands), length_(length) {}

  std::string path_;
  RunLock lock_;   // held while this writer lives: no other process writes the run

  IslandRange islands_;
  HistoryLength length_;
};

// The first `length` generations of the history at `path`, as reports with
// their migrations but without their evaluations; fitnesses carry their
// values only. Throws RunFileError.
std::vector<GenerationReport> read_history(const std::string& path, std::uint64_t run_id,
                                           IslandRange islands, const HistoryLength& length);

// The seconds recording the last generation but one of the first
// `length.generations` took (its rows and its checkpoint: the last row says
// so); NaN when the history does not say. Throws RunFileError.
double last_record_s(const std::string& path, std::uint64_t run_id, const HistoryLength& length);

// The evaluations table column by column, row i of every column being
// evaluation i (in the order recorded: generation by generation, each in id
// order), its genomes decoded.
inline constexpr IndividualId kNoParent = ~IndividualId{0};   // a parents entry naming none
struct EvaluationColumns {
  std::vector<IndividualId> id;
  std::vector<IndividualId> parents;                 // (rows x 2): kNoParent where none
  std::vector<std::uint32_t> generation, island, age;
  std::vector<std::uint8_t> valid;                   // 1: valid; 0: invalid, `cause` says why
  std::vector<double> fitness;                       // -inf when invalid [m or body lengths]
  std::vector<double> distance, body_length;         // [m]
  std::vector<std::uint32_t> worker;                 // the rank that simulated it; 0: the master's process
  std::vector<double> thread_s;                      // thread-seconds it cost [s]
  std::vector<std::uint64_t> steps;                  // time steps, both phases, perturbed copies included
  std::vector<std::string> cause;                    // "" when valid
  std::vector<Genome> genome;
  std::size_t size() const { return id.size(); }
};

// The first `length.evaluations` rows of the evaluations table, a column
// (not a row) per read. Throws RunFileError.
EvaluationColumns read_evaluations(const std::string& path, std::uint64_t run_id, const HistoryLength& length);

// The evaluation of individual `id` among the first `length.evaluations`;
// nullopt when it is not there. Throws RunFileError.
std::optional<EvaluationRecord> find_evaluation(const std::string& path, std::uint64_t run_id,
                                                IndividualId id, const HistoryLength& length);

}  // namespace springbok
