#include "cli/audit_command.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/number_checks.hpp"
#include "core/error_text.hpp"
#include "core/scene.hpp"
#include "io/output_paths.hpp"
#include "study/audit.hpp"
#include "study/study_report.hpp"

namespace springbok {

namespace {

struct AuditOptions {
  std::string scene;
  std::optional<double> settle;     // default: the scene's breathing ramp (what --champion-scene writes)
  study::AuditConfig config;
  std::string csv;
};

std::string seconds(double x) {
  std::ostringstream out;
  out << x << " s";
  return out.str();
}

int run_audit_command(const AuditOptions& o) {
  ModelSpec robot;
  study::AuditConfig config = o.config;
  try {
    robot = load_scene_file(o.scene).spec;
    // a champion scene holds the settle and the measured phase in one run,
    // with breathing ramped in over the settle
    config.settle = o.settle ? *o.settle : robot.sim.breathing_ramp;
    config.duration = robot.sim.duration - config.settle;
    if (!(config.duration > 0.0))
      throw SceneError(o.scene + ": simulation.duration (" + seconds(robot.sim.duration) +
                       ") must be longer than the settle time (" + seconds(config.settle) + ")");
    check_output_path({"--csv", o.csv});
  } catch (const std::exception& e) {
    std::cerr << "springbok audit: " << error_text(e) << "\n";
    return 2;
  }
  try {
    std::cout << "audit of " << o.scene << ": COM horizontal distance from t = " << config.settle << " s to t = "
              << robot.sim.duration << " s\n";
    const study::AuditReport report = study::run_audit(robot, config);
    study::print_audit(report, std::cout);
    if (!o.csv.empty()) study::write_audit(report, o.csv);
    return report.failed == 0 ? 0 : 4;
  } catch (const std::invalid_argument& e) {
    std::cerr << "springbok audit: " << error_text(e) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "springbok audit: " << error_text(e) << "\n";
    return 1;
  }
}

}  // namespace

void add_audit_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<AuditOptions>();
  CLI::App* cmd = app.add_subcommand(
      "audit", "Re-measure a robot at dt/4, with another integrator, with spring noise and the other friction normal");
  cmd->add_option("scene", o->scene, "Scene TOML file, e.g. from `springbok evolve --champion-scene`")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--settle", o->settle, "Unmeasured start [s] (default: the scene's breathing_ramp)")
      ->check(non_negative());
  cmd->add_option("--draws", o->config.noise_draws, "Draws of the spring noise (default 8)")->check(positive());
  cmd->add_option("--noise", o->config.noise, "Relative noise on k, b, c (default 0.01)")->check(CLI::Range(0.0, 0.5));
  cmd->add_option("--seed", o->config.seed, "Seed of the noise draws (default 1)");
  cmd->add_option("--tolerance", o->config.tolerance, "A check holds within this relative change (default 0.1)")
      ->check(CLI::Range(1e-6, 10.0));
  cmd->add_option("--threads", o->config.threads, "Threads of the batch (default 0: OpenMP's default)")
      ->check(non_negative());
  cmd->add_option("--csv", o->csv, "Also write the checks to this CSV file");
  cmd->callback([o, &exit_code] { exit_code = run_audit_command(*o); });
}

}  // namespace springbok
