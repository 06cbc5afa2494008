#include "cli/inspect_command.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/fmt/fmt.h>
#include <spdlog/fmt/ranges.h>

#include "cli/run_file_arguments.hpp"
#include "core/error_text.hpp"
#include "evolution/merge_groups.hpp"
#include "io/file_text.hpp"
#include "io/run_file.hpp"
#include "io/run_lock.hpp"
#include "run/evolve_progress.hpp"
#include "run/evolve_summary.hpp"

namespace springbok {

namespace {

struct InspectOptions {
  std::vector<std::string> files;
  bool json = false;
};

// One run as read back: a run file, or the run files of every job of a split
// run, merged (evolution/merge_groups.hpp).
struct Inspected {
  std::vector<std::string> files;
  std::vector<RunRecord> records;   // in group order
  EvolutionResult result;
  bool complete = true;
  std::vector<RunWriter> writers;   // who writes each file's run now (its history's lock)
};

Inspected read_one(const std::string& path) {
  Inspected run;
  run.files = {path};
  run.records.push_back(read_run_file(path));
  run.result = result_so_far(read_checkpoint(run.records[0]));
  run.complete = run.records[0].complete;
  run.writers.push_back(run_writer(run.records[0].history_file));
  return run;
}

// The jobs of one split run, one file each, as that run: every group once.
Inspected merge_jobs(std::vector<Inspected> parts) {
  std::sort(parts.begin(), parts.end(),
            [](const Inspected& a, const Inspected& b) { return a.records[0].group.index < b.records[0].group.index; });
  const std::uint32_t count = parts[0].records[0].group.count;
  for (std::uint32_t g = 0; g < count; ++g) {
    if (g < parts.size() && parts[g].records[0].group.index == g) continue;
    const bool twice = g < parts.size() && parts[g].records[0].group.index < g;
    throw std::invalid_argument(parts[0].files[0] + " is one of " + std::to_string(count) +
                                " jobs of a split run: give the run file of every group (group " +
                                std::to_string(twice ? g - 1 : g) + (twice ? " is given twice)" : " is missing)"));
  }
  Inspected merged;
  std::vector<EvolutionResult> results;
  for (Inspected& part : parts) {
    merged.files.push_back(part.files[0]);
    merged.records.push_back(std::move(part.records[0]));
    merged.complete = merged.complete && part.complete;
    merged.writers.push_back(part.writers[0]);
    results.push_back(std::move(part.result));
  }
  merged.result = merge_groups(std::move(results), static_cast<std::uint32_t>(merged.records[0].config.run.islands));
  return merged;
}

// The files in order, each a run, except that those of one split run (the
// same run id, a group count above 1) make one, at the place of its first;
// one job's file alone is that job's islands.
std::vector<Inspected> read_runs(const std::vector<std::string>& files) {
  std::vector<std::vector<Inspected>> runs;   // each run's files
  for (const std::string& path : files) {
    Inspected one = read_one(path);
    const RunRecord& r = one.records[0];
    const auto same_run = std::find_if(runs.begin(), runs.end(), [&](const std::vector<Inspected>& x) {
      const RunRecord& first = x[0].records[0];
      return r.group.count > 1 && first.run_id == r.run_id && first.group.count == r.group.count;
    });
    if (same_run != runs.end())
      same_run->push_back(std::move(one));
    else
      runs.emplace_back().push_back(std::move(one));
  }
  std::vector<Inspected> out;
  for (std::vector<Inspected>& parts : runs)
    out.push_back(parts.size() == 1 ? std::move(parts[0]) : merge_jobs(std::move(parts)));
  return out;
}

// Workers found silent over the run (every job's, for a split run).
struct HungCounts {
  std::uint64_t workers = 0, requests_copied = 0;
};

HungCounts hung_counts(const Inspected& run) {
  HungCounts h;
  for (const RunRecord& r : run.records) h.workers += r.hung_workers, h.requests_copied += r.hung_requests_copied;
  return h;
}

// "pid P on host H, since T", the record's text escaped
std::string holder_text(const RunWriter& w) {
  return fmt::format("pid {} on host {}, since {}", w.pid, printable(w.host), printable(w.since));
}

// How a run that is not complete stands: written by a live process, or
// stopped, to be resumed.
std::string progress_text(const Inspected& run, const std::string& files) {
  if (run.complete) return "complete";
  std::vector<std::string> running;
  for (std::size_t k = 0; k < run.writers.size(); ++k) {
    const RunWriter& w = run.writers[k];
    const std::string of = run.files.size() > 1 ? run.files[k] + ": " : "";
    if (w.state == RunWriter::State::alive)
      running.push_back(of + (w.pid ? holder_text(w) : "its lock is held by a process that left no record"));
    else if (w.state == RunWriter::State::elsewhere)
      running.push_back(of + "on another host, " + holder_text(w) + ", which cannot be checked from this one");
  }
  if (!running.empty()) return fmt::format("running ({})", fmt::join(running, "; "));
  return "not complete: go on with springbok evolve --resume " + files;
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

nlohmann::json inspect_json(const Inspected& run) {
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

void print_text(const Inspected& run) {
  const RunRecord& r = run.records[0];
  const EvolutionConfig& c = r.config;
  const EvolutionResult& so_far = run.result;
  const char* unit = fitness_unit(c.fitness);
  const std::uint32_t done = so_far.history.back().generation;
  const std::string files = fmt::format("{}", fmt::join(run.files, " "));
  std::cout << fmt::format("{}: {}, {}, {} islands x {}, seed {}, config {}\n", files, kind_name(c.genome),
                           algorithm_name(c.algorithm), c.run.islands, c.run.population, c.run.seed,
                           r.config_source.empty() ? "(none)" : printable(r.config_source));
  if (run.files.size() > 1)
    std::cout << fmt::format("  a run split over {} jobs, migrants through {}\n", run.files.size(),
                             printable(r.migrants));
  else if (r.group.count > 1)
    std::cout << fmt::format("  group {} of {} of a split run: islands {} to {}, migrants through {} (inspect "
                             "every job's run file together for the whole run)\n",
                             r.group.index, r.group.count, islands_of(r).first, islands_of(r).end - 1,
                             printable(r.migrants));
  std::cout << fmt::format("  generation {} of {}, {}\n", done, c.run.generations, progress_text(run, files));
  std::cout << fmt::format("  evaluations {} ({} invalid)\n", so_far.evaluations, so_far.invalid);
  if (const HungCounts hung = hung_counts(run); hung.workers > 0)
    std::cout << fmt::format("  workers silent past their time limit: {} reported, {} of their requests copied to "
                             "other workers (results unchanged)\n",
                             hung.workers, hung.requests_copied);
  std::cout << "  champion " << id_name(so_far.champion.id) << ": " << fitness_text(so_far.champion.fitness, unit)
            << "\n";
  std::cout << fmt::format("  best of each island, generation by generation ({}):\n", unit);
  for (const GenerationReport& g : so_far.history) {
    std::string line = fmt::format("    {:>6}", g.generation);
    for (const IslandStats& s : g.islands)
      line += s.best.valid ? fmt::format("  {:>9.4f}", s.best.value) : fmt::format("  {:>9}", "invalid");
    std::cout << line << "\n";
  }
  for (std::size_t k = 0; k < run.records.size(); ++k) {
    const RunRecord& part = run.records[k];
    const std::string of = run.files.size() > 1 ? " of " + run.files[k] : "";
    try {
      if (const double s = last_record_s(part.history_file, part.run_id, part.history); !std::isnan(s))
        std::cout << fmt::format("  recording generation {}{} (its history rows and checkpoint) took {:.1f} ms\n",
                                 done - 1, of, 1e3 * s);
    } catch (const RunFileError&) {
      // read_checkpoint read this history already: nothing here is new
    }
    std::cout << fmt::format("  checkpoint{} written {} by {}\n", of,
                             part.written.empty() ? "(unknown)" : printable(part.written),
                             part.written_by.empty() ? "(unknown)" : printable(part.written_by));
  }
}

int run_inspect(const InspectOptions& o) {
  std::vector<Inspected> runs;
  try {
    runs = read_runs(run_files_among(o.files));
  } catch (const std::exception& e) {   // RunFileError, or files that do not make a run
    std::cerr << "springbok inspect: " << error_text(e) << "\n";
    return 2;
  }
  nlohmann::json all = nlohmann::json::array();
  for (const Inspected& run : runs)
    if (o.json)
      all.push_back(inspect_json(run));
    else
      print_text(run);
  // every text from a file is valid UTF-8 by now (json_text); should one
  // slip through, it is replaced, not thrown at the user
  if (o.json) std::cout << (all.size() == 1 ? all[0] : all).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  return 0;
}

}  // namespace

void add_inspect_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand("inspect", "What run files (evolve --out) hold: config, progress, "
                                                "best fitness per island and generation, champion");
  cmd->add_option("files", options->files, "Run files (their histories among them are skipped)")->required();
  cmd->add_flag("--json", options->json,
                "Print evolve --summary's document for the run so far, with file, generations_done, complete, "
                "running (null, or the pid, host and since of the process writing it), hung_workers, "
                "hung_requests_copied, written and written_by (an array for several files)");
  cmd->callback([options, &exit_code] { exit_code = run_inspect(*options); });
}

}  // namespace springbok
