#include "cli/run_recorder.hpp"

#include "cli/evolve_summary.hpp"

namespace springbok {

RunRecorder::RunRecorder(std::string path, RunRecord record, int every)
    : path_(std::move(path)), record_(std::move(record)), every_(every < 1 ? 1 : every) {}

void RunRecorder::on_generation(const GenerationReport& report, const Archipelago& archipelago) {
  record_.checkpoint.history.push_back(report);
  record_.checkpoint.archipelago = archipelago.state();
  if (report.generation % static_cast<std::uint32_t>(every_) == 0) write(false);
}

void RunRecorder::finish(bool complete) { write(complete); }

void RunRecorder::write(bool complete) {
  record_.complete = complete;
  record_.champion_genome = genome_json(record_.checkpoint.archipelago.champion.genome).dump();
  write_run_file(path_, record_);
}

}  // namespace springbok
