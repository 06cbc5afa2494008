// A toy run recorded as `springbok evolve` records one: every generation into
// a history, and its checkpoint after each generation up to
// `checkpoint_after`. For the tests of the run file and its readers, and for
// the fuzz targets' seeds.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "../evolution/fixtures.hpp"
#include "body/genome_space.hpp"
#include "evolution/config_hash.hpp"
#include "io/run_file.hpp"
#include "proto/codec.hpp"

namespace springbok::test {

struct RunRecorder final : GenerationObserver {
  RunRecord record;
  std::optional<HistoryWriter> history;
  std::vector<GenerationReport> reports;
  std::uint32_t checkpoint_after = std::numeric_limits<std::uint32_t>::max();
  double generation_seconds = 0.0;   // the wall time each history row records [s]
  void on_generation(const GenerationReport& r, const Archipelago& a) override {
    history->append(r, generation_seconds);
    reports.push_back(r);
    if (r.generation > checkpoint_after) return;
    record.archipelago = a.state();
    record.history = history->length();
  }
};

// Evolves `config` with the toy evaluator into `recorder`, its history written
// to `history_file`.
inline void record_toy_run(RunRecorder& recorder, const EvolutionConfig& config, const std::string& history_file) {
  auto space = make_genome_space(config.genome, config.body, config.physics);
  ToyEvaluator evaluator(config.genome);
  recorder.record.config = config;
  recorder.record.config_source = "toy.toml";
  recorder.record.config_text = "# toy\n";
  recorder.record.history_file = history_file;
  recorder.record.run_id = config_hash(config);
  recorder.history = HistoryWriter::create(history_file, recorder.record.run_id, islands_of(recorder.record), "m");
  evolve(config, *space, evaluator, &recorder);
}

}  // namespace springbok::test
