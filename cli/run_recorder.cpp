#include "cli/run_recorder.hpp"

#include <chrono>
#include <filesystem>

#include "cli/evolve_summary.hpp"

namespace springbok {

namespace {

// The history a run file at `path` records into: a new one, or, for a resumed
// run, the history it resumes (copied first when the run goes on in another
// file), cut back to its checkpoint.
HistoryWriter open_history(const std::string& path, const RunRecord& record) {
  namespace fs = std::filesystem;
  const std::string target = history_file_of(path);
  const IslandRange islands = islands_of(record);
  if (record.history.generations == 0)
    return HistoryWriter::create(target, record.run_id, islands, fitness_unit(record.config.fitness));
  std::error_code ignored;
  if (!fs::equivalent(record.history_file, target, ignored))
    fs::copy_file(record.history_file, target, fs::copy_options::overwrite_existing);
  return HistoryWriter::reopen(target, record.run_id, islands, record.history);
}

}  // namespace

RunRecorder::RunRecorder(std::string path, RunRecord record, int every)
    : path_(std::move(path)),
      record_(std::move(record)),
      history_(open_history(path_, record_)),
      every_(every < 1 ? 1 : every) {
  record_.history_file = history_.path();
  if (record_.history.generations > 0) checkpoints_.push_back(record_.archipelago.generation);   // resumed from
}

std::optional<std::uint32_t> RunRecorder::resumable_from() const {
  if (checkpoints_.size() < 2) return std::nullopt;
  return checkpoints_.front();
}

void RunRecorder::on_generation(const GenerationReport& report, const Archipelago& archipelago) {
  const auto start = std::chrono::steady_clock::now();
  history_.append(report, last_record_s_);
  record_.archipelago = archipelago.state();
  record_.history = history_.length();
  if (report.generation % static_cast<std::uint32_t>(every_) == 0) write(false);
  last_record_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void RunRecorder::add_hung(std::uint64_t workers, std::uint64_t requests_copied) {
  record_.hung_workers += workers;
  record_.hung_requests_copied += requests_copied;
}

void RunRecorder::finish(bool complete) { write(complete); }

void RunRecorder::write(bool complete) {
  record_.complete = complete;
  record_.champion_genome = genome_json(record_.archipelago.champion.genome).dump();
  write_run_file(path_, record_);
  if (checkpoints_.empty() || checkpoints_.back() != record_.archipelago.generation)
    checkpoints_.push_back(record_.archipelago.generation);
  if (checkpoints_.size() > 2) checkpoints_.erase(checkpoints_.begin());
}

}  // namespace springbok
