// Keeps the run file of `springbok evolve --out RUN.h5` up to date: after
// every `every` generations (and at the end) it writes the history so far and
// a checkpoint of the archipelago, atomically.
#pragma once

#include <string>
#include <vector>

#include "evolution/archipelago.hpp"
#include "io/run_file.hpp"

namespace springbok {

class RunRecorder final : public GenerationObserver {
 public:
  // `record` holds the config and its source; its checkpoint, when resuming,
  // the history so far.
  RunRecorder(std::string path, RunRecord record, int every);

  void on_generation(const GenerationReport& report, const Archipelago& archipelago) override;

  // Writes the last generation seen, marked complete or not (a run stopped
  // early, to be resumed).
  void finish(bool complete = true);

 private:
  void write(bool complete);

  std::string path_;
  RunRecord record_;
  int every_;
};

}  // namespace springbok
