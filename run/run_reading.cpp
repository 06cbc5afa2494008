#include "run/run_reading.hpp"

#include <algorithm>

#include "evolution/merge_groups.hpp"
#include "io/file_text.hpp"
#include "run/evolve_summary.hpp"

namespace springbok {

namespace {

StoredRun read_one(const std::string& path) {
  StoredRun run;
  run.files = {path};
  run.records.push_back(read_run_file(path));
  run.result = result_so_far(read_checkpoint(run.records[0]));
  run.complete = run.records[0].complete;
  run.writers.push_back(run_writer(run.records[0].history_file));
  return run;
}

// The jobs of one split run, one file each, as that run: every group once.
StoredRun merge_jobs(std::vector<StoredRun> parts) {
  std::sort(parts.begin(), parts.end(),
            [](const StoredRun& a, const StoredRun& b) { return a.records[0].group.index < b.records[0].group.index; });
  const std::uint32_t count = parts[0].records[0].group.count;
  for (std::uint32_t g = 0; g < count; ++g) {
    if (g < parts.size() && parts[g].records[0].group.index == g) continue;
    const bool twice = g < parts.size() && parts[g].records[0].group.index < g;
    throw std::invalid_argument(parts[0].files[0] + " is one of " + std::to_string(count) +
                                " jobs of a split run: give the run file of every group (group " +
                                std::to_string(twice ? g - 1 : g) + (twice ? " is given twice)" : " is missing)"));
  }
  StoredRun merged;
  std::vector<EvolutionResult> results;
  for (StoredRun& part : parts) {
    merged.files.push_back(part.files[0]);
    merged.records.push_back(std::move(part.records[0]));
    merged.complete = merged.complete && part.complete;
    merged.writers.push_back(part.writers[0]);
    results.push_back(std::move(part.result));
  }
  merged.result = merge_groups(std::move(results), static_cast<std::uint32_t>(merged.records[0].config.run.islands));
  return merged;
}

// null when no process writes the run, else who does; "checked": whether
// this host saw the process alive
nlohmann::json writer_json(const RunWriter& w) {
  if (w.state == RunWriter::State::none) return nullptr;
  nlohmann::json j = {{"checked", w.state == RunWriter::State::alive}};
  j["pid"] = w.pid ? nlohmann::json(w.pid) : nlohmann::json(nullptr);
  j["host"] = w.pid ? nlohmann::json(json_text(w.host)) : nlohmann::json(nullptr);
  j["since"] = w.pid ? nlohmann::json(json_text(w.since)) : nlohmann::json(nullptr);
  return j;
}

}  // namespace

std::vector<StoredRun> read_runs(const std::vector<std::string>& files) {
  std::vector<std::vector<StoredRun>> runs;   // each run's files
  for (const std::string& path : files) {
    StoredRun one = read_one(path);
    const RunRecord& r = one.records[0];
    const auto same_run = std::find_if(runs.begin(), runs.end(), [&](const std::vector<StoredRun>& x) {
      const RunRecord& first = x[0].records[0];
      return r.group.count > 1 && first.run_id == r.run_id && first.group.count == r.group.count;
    });
    if (same_run != runs.end())
      same_run->push_back(std::move(one));
    else
      runs.emplace_back().push_back(std::move(one));
  }
  std::vector<StoredRun> out;
  for (std::vector<StoredRun>& parts : runs)
    out.push_back(parts.size() == 1 ? std::move(parts[0]) : merge_jobs(std::move(parts)));
  return out;
}

HungCounts hung_counts(const StoredRun& run) {
  HungCounts h;
  for (const RunRecord& r : run.records) h.workers += r.hung_workers, h.requests_copied += r.hung_requests_copied;
  return h;
}

nlohmann::json inspect_json(const StoredRun& run) {
  const RunRecord& r = run.records[0];
  nlohmann::json j = evolve_summary_json(r.config, run.result);
  if (run.files.size() == 1) {
    j["file"] = run.files[0];
    j["written"] = json_text(r.written);
    j["written_by"] = json_text(r.written_by);
    j["running"] = writer_json(run.writers[0]);
  } else {
    j["files"] = run.files;
    j["written"] = nlohmann::json::array();
    j["written_by"] = nlohmann::json::array();
    j["running"] = nlohmann::json::array();
    for (const RunRecord& part : run.records)
      j["written"].push_back(json_text(part.written)), j["written_by"].push_back(json_text(part.written_by));
    for (const RunWriter& w : run.writers) j["running"].push_back(writer_json(w));
  }
  if (run.files.size() == 1 && r.group.count > 1) j["group"] = {{"index", r.group.index}, {"count", r.group.count}};
  j["config_source"] = json_text(r.config_source);
  j["generations_done"] = run.result.history.back().generation;
  j["complete"] = run.complete;
  const HungCounts hung = hung_counts(run);
  j["hung_workers"] = hung.workers;
  j["hung_requests_copied"] = hung.requests_copied;
  return j;
}

}  // namespace springbok
