#include "cli/inspect_command.hpp"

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
#include "io/file_text.hpp"
#include "io/run_file.hpp"
#include "run/evolve_summary.hpp"
#include "run/run_reading.hpp"

namespace springbok {

namespace {

struct InspectOptions {
  std::vector<std::string> files;
  bool json = false;
};

// "pid P on host H, since T", the record's text escaped
std::string holder_text(const RunWriter& w) {
  return fmt::format("pid {} on host {}, since {}", w.pid, printable(w.host), printable(w.since));
}

// How a run that is not complete stands: written by a live process, or
// stopped, to be resumed.
std::string progress_text(const StoredRun& run, const std::string& files) {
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

void print_text(const StoredRun& run) {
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
  std::vector<StoredRun> runs;
  try {
    runs = read_runs(run_files_among(o.files));
  } catch (const std::exception& e) {   // RunFileError, or files that do not make a run
    std::cerr << "springbok inspect: " << error_text(e) << "\n";
    return 2;
  }
  nlohmann::json all = nlohmann::json::array();
  for (const StoredRun& run : runs)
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
