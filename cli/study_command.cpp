#include "cli/study_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "body/genome_space.hpp"
#include "builtin_scene.hpp"
#include "cli/child_process.hpp"
#include "cli/number_checks.hpp"
#include "cli/source_tree.hpp"
#include "core/error_text.hpp"
#include "core/scene.hpp"
#include "evolution/config_file.hpp"
#include "io/output_paths.hpp"
#include "study/study_plan.hpp"
#include "study/study_report.hpp"


namespace springbok {

namespace {

namespace fs = std::filesystem;
using namespace study;

struct StudyOptions {
  std::string out = "accuracy";
  bool quick = false;
  std::vector<std::string> only;   // empty: every part
  bool plots = true;
  std::string gait_config;         // empty: launch/configs/gait.toml of the source tree
  int gaits = 0;                   // 0: the plan's
  std::uint64_t seed = 1;
  int threads = 0;
};

// Debian's python, whatever python3 comes first on PATH: the charts need
// Debian's python3-matplotlib. Runs it as a child and waits.
int run_plot_script(const fs::path& dir) {
  const std::string script = (source_tree() / "study" / "plot_study.py").string();
  if (run_child({"/usr/bin/python3", script, dir.string()}, "springbok study") != 0) {
    std::cerr << "springbok study: the charts failed (needs Debian's python3-matplotlib: "
                 "apt-get install python3-matplotlib); the CSV files are written\n";
    return 1;
  }
  return 0;
}

int run_study(const StudyOptions& o) {
  const std::set<std::string> parts(o.only.begin(), o.only.end());
  auto wanted = [&](const std::string& part) { return parts.empty() || parts.count(part) > 0; };
  StudyPlan plan;
  std::unique_ptr<GenomeSpace> space;
  try {
    const ModelSpec walker = parse_scene(builtin::walking_cube_text, builtin::walking_cube_source).spec;
    plan = o.quick ? quick_plan(walker) : full_plan(walker);
    plan.fidelity.seed = o.seed;
    plan.fidelity.threads = o.threads;
    if (o.gaits > 0) plan.fidelity.gaits = o.gaits;
    if (wanted("fidelity")) {
      const fs::path config = o.gait_config.empty()
                                  ? source_tree() / "launch" / "configs" / "gait.toml"
                                  : fs::path(o.gait_config);
      const EvolutionConfig evolution = load_config(config);
      if (evolution.genome.kind != GenomeKind::gait)
        throw ConfigError(config.string() + ": genome.kind: the fidelity study needs a gait config");
      space = make_genome_space(evolution.genome, evolution.body, evolution.physics);
      plan.fidelity.fitness = evolution.fitness;
      plan.fidelity.baseline_dt = evolution.physics.sim.dt;
      if (o.quick) plan.fidelity.fitness = quick_fitness();
    }
    make_output_folder("--out", o.out);
  } catch (const std::exception& e) {
    std::cerr << "springbok study: " << error_text(e) << "\n";
    return 2;
  }

  try {
    if (wanted("work")) {
      const WorkPrecisionResult r = run_work_precision(plan.work_scenes, plan.work);
      write_work_precision(r, o.out);
      print_work_precision(r, std::cout);
    }
    if (wanted("stability")) {
      const std::vector<StabilityEntry> rows = run_stability(plan);
      write_stability(rows, o.out);
      print_stability(rows, std::cout);
    }
    if (wanted("fidelity")) {
      const FidelityResult r = run_fitness_fidelity(*space, plan.fidelity);
      write_fidelity(r, o.out);
      print_fidelity(r, plan.fidelity, std::cout);
    }
  } catch (const std::exception& e) {
    std::cerr << "springbok study: " << error_text(e) << "\n";
    return 1;
  }
  std::cout << "tables in " << o.out << "/\n";
  if (o.plots) return run_plot_script(o.out);
  return 0;
}

}  // namespace

void add_study_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "study", "Accuracy study: work-precision, stability limits and fitness fidelity (docs/ACCURACY.md)");
  cmd->add_option("--out", o->out, "Directory for the CSV tables and PNG charts (default: accuracy)");
  cmd->add_flag("--quick", o->quick, "Small sweeps that run in seconds (for tests), not for conclusions");
  cmd->add_option("--only", o->only, "Parts to run: work, stability, fidelity (default: all)")
      ->check(CLI::IsMember({"work", "stability", "fidelity"}))
      ->delimiter(',');
  cmd->add_flag("!--no-plots", o->plots, "Write the CSV tables only, no charts");
  cmd->add_option("--gait-config", o->gait_config,
                  "Evolution config of the fidelity study's gaits (default: launch/configs/gait.toml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--gaits", o->gaits, "Random gaits in the fidelity study (default 100; --quick 6)")
      ->check(positive());
  cmd->add_option("--seed", o->seed, "Seed of the random gaits (default 1)");
  cmd->add_option("--threads", o->threads, "Threads of the fitness batches (default 0: OpenMP's default)")
      ->check(non_negative());
  cmd->callback([o, &exit_code] { exit_code = run_study(*o); });
}

}  // namespace springbok
