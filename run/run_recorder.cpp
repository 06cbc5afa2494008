#include "run/run_recorder.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "run/evolve_summary.hpp"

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

// Stops the run, with its files as they were, when its folder has less room
// than writing `bytes` more takes (with a margin): a write that runs out of
// space midway leaves a file HDF5 cannot even close.
void check_room(const std::string& run_file, std::uintmax_t bytes, const std::vector<std::uint32_t>& checkpoints) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(run_file).parent_path();
  std::error_code error;
  const fs::space_info space = fs::space(folder, error);
  const std::uintmax_t needed = 2 * bytes + (std::uintmax_t{1} << 16);
  if (error || space.available >= needed) return;
  throw std::runtime_error(run_file + ": the disk is full (" + std::to_string(space.available / 1024) + " KiB free in " +
                           folder.string() + ", recording a generation takes about " +
                           std::to_string(bytes / 1024 + 1) + " KiB): the run stops " +
                           (checkpoints.empty() ? std::string("before its first checkpoint")
                                                : "with its checkpoint of generation " +
                                                      std::to_string(checkpoints.back()) + " intact") +
                           "; free some space, then springbok evolve --resume " + run_file);
}

std::uintmax_t size_of(const std::string& path) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  return error ? 0 : size;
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
  const bool checkpoint = report.generation % static_cast<std::uint32_t>(every_) == 0;
  const std::uintmax_t history_before = size_of(history_.path());
  check_room(path_, history_growth_ + (checkpoint ? size_of(path_) : 0), checkpoints_);
  history_.append(report, last_record_s_);
  const std::uintmax_t history_after = size_of(history_.path());
  history_growth_ = std::max(history_growth_, history_after - std::min(history_before, history_after));
  record_.archipelago = archipelago.state();
  record_.history = history_.length();
  if (checkpoint) write(false);
  last_record_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void RunRecorder::add_hung(std::uint64_t workers, std::uint64_t requests_copied) {
  record_.hung_workers += workers;
  record_.hung_requests_copied += requests_copied;
}

void RunRecorder::finish(bool complete) {
  check_room(path_, size_of(path_), checkpoints_);
  write(complete);
}

void RunRecorder::write(bool complete) {
  record_.complete = complete;
  record_.champion_genome = genome_json(record_.archipelago.champion.genome).dump();
  write_run_file(path_, record_);
  if (checkpoints_.empty() || checkpoints_.back() != record_.archipelago.generation)
    checkpoints_.push_back(record_.archipelago.generation);
  if (checkpoints_.size() > 2) checkpoints_.erase(checkpoints_.begin());
}

}  // namespace springbok
