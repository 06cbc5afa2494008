// Keeps the run file of `springbok evolve --out RUN.h5` up to date: after
// every generation it appends the generation to the run's history, after
// every `every` generations (and at the end) it writes a checkpoint of the
// archipelago, atomically. It stops the run with an error, its files as they
// were, when the disk has no room for the next generation's record.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "evolution/evolve.hpp"
#include "io/run_file.hpp"

namespace springbok {

class RunRecorder final : public GenerationObserver {
 public:
  // `record` holds the config and its source; when resuming, the checkpoint
  // and the history it goes with (record.history, record.history_file).
  RunRecorder(std::string path, RunRecord record, int every);

  void on_generation(const GenerationReport& report, const Archipelago& archipelago) override;

  // Workers found silent and requests copied from them since the last call,
  // recorded with the next checkpoint.
  void add_hung(std::uint64_t workers, std::uint64_t requests_copied);

  // Writes the last generation seen, marked complete or not (a run stopped
  // early, to be resumed).
  void finish(bool complete = true);

  // The earliest generation a resume could start from, once this process has
  // written a checkpoint over an earlier one: the previous checkpoint's
  // (RUN.h5.prev, where a resume goes when RUN.h5 is damaged).
  std::optional<std::uint32_t> resumable_from() const;

 private:
  void write(bool complete);

  std::string path_;
  RunRecord record_;
  HistoryWriter history_;
  int every_;
  double last_record_s_ = std::numeric_limits<double>::quiet_NaN();   // the last generation's recording
  std::vector<std::uint32_t> checkpoints_;   // the generations of the last two checkpoints, oldest first
  std::uintmax_t history_growth_ = 0;        // the most a generation has added to the history [bytes]
};

}  // namespace springbok
