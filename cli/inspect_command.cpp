#include "cli/inspect_command.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/fmt/fmt.h>

#include "cli/evolve_progress.hpp"
#include "cli/evolve_summary.hpp"
#include "cli/run_file_arguments.hpp"
#include "io/run_file.hpp"

namespace springbok {

namespace {

struct InspectOptions {
  std::vector<std::string> files;
  bool json = false;
};

nlohmann::json inspect_json(const std::string& path, const RunRecord& r, Checkpoint checkpoint) {
  nlohmann::json j = evolve_summary_json(r.config, result_so_far(std::move(checkpoint)));
  j["file"] = path;
  j["config_source"] = r.config_source;
  j["generations_done"] = r.archipelago.generation;
  j["complete"] = r.complete;
  j["written"] = r.written;
  j["written_by"] = r.written_by;
  return j;
}

void print_text(const std::string& path, const RunRecord& r, Checkpoint checkpoint) {
  const EvolutionConfig& c = r.config;
  const EvolutionResult so_far = result_so_far(std::move(checkpoint));
  const char* unit = fitness_unit(c.fitness);
  const std::uint32_t done = r.archipelago.generation;
  std::cout << fmt::format("{}: {}, {}, {} islands x {}, seed {}, config {}\n", path, kind_name(c.genome),
                           algorithm_name(c.algorithm), c.run.islands, c.run.population, c.run.seed,
                           r.config_source.empty() ? "(none)" : r.config_source);
  std::cout << fmt::format("  generation {} of {}, {}\n", done, c.run.generations,
                           r.complete ? "complete"
                                      : "not complete: go on with springbok evolve --resume " + path);
  std::cout << fmt::format("  evaluations {} ({} invalid)\n", so_far.evaluations, so_far.invalid);
  std::cout << "  champion " << id_name(so_far.champion.id) << ": " << fitness_text(so_far.champion.fitness, unit)
            << "\n";
  std::cout << fmt::format("  best of each island, generation by generation ({}):\n", unit);
  for (const GenerationReport& g : so_far.history) {
    std::string line = fmt::format("    {:>6}", g.generation);
    for (const IslandStats& s : g.islands)
      line += s.best.valid ? fmt::format("  {:>9.4f}", s.best.value) : fmt::format("  {:>9}", "invalid");
    std::cout << line << "\n";
  }
  try {
    if (const double s = last_record_s(r.history_file, r.run_id, r.history); !std::isnan(s))
      std::cout << fmt::format("  recording generation {} (its history rows and checkpoint) took {:.1f} ms\n",
                               done - 1, 1e3 * s);
  } catch (const RunFileError&) {
    // read_checkpoint read this history already: nothing here is new
  }
  std::cout << fmt::format("  checkpoint written {} by {}\n", r.written.empty() ? "(unknown)" : r.written,
                           r.written_by.empty() ? "(unknown)" : r.written_by);
}

int run_inspect(const InspectOptions& o) {
  std::vector<std::string> files;
  try {
    files = run_files_among(o.files);
  } catch (const std::invalid_argument& e) {
    std::cerr << "springbok inspect: " << e.what() << "\n";
    return 2;
  }
  nlohmann::json all = nlohmann::json::array();
  for (const std::string& path : files) {
    RunRecord record;
    Checkpoint checkpoint;
    try {
      record = read_run_file(path);
      checkpoint = read_checkpoint(record);
    } catch (const RunFileError& e) {
      std::cerr << "springbok inspect: " << e.what() << "\n";
      return 2;
    }
    if (o.json)
      all.push_back(inspect_json(path, record, std::move(checkpoint)));
    else
      print_text(path, record, std::move(checkpoint));
  }
  if (o.json) std::cout << (all.size() == 1 ? all[0] : all).dump(2) << "\n";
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
                "written and written_by (an array for several files)");
  cmd->callback([options, &exit_code] { exit_code = run_inspect(*options); });
}

}  // namespace springbok
