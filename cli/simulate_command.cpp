#include "cli/simulate_command.hpp"

#include <iostream>
#include <memory>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "builtin_scene.hpp"
#include "cli/memory_available.hpp"
#include "cli/number_checks.hpp"
#include "cli/progress_bar.hpp"
#include "cli/run_summary.hpp"
#include "cli/simd_option.hpp"
#include "core/error_text.hpp"
#include "core/model.hpp"
#include "core/scene.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "io/file_format.hpp"
#include "io/output_paths.hpp"
#include "io/trajectory_writer.hpp"
#include "io/xdmf_sidecar.hpp"
#include "run/stop_signal.hpp"

namespace springbok {

namespace {

// the time step is resolved after the overrides: --dt and --integrator change the check
Scene load_scene(const SimulateOptions& o) {
  const SceneOptions deferred{.resolve_time_step = false, .memory_available = memory_available()};
  if (o.scene_path.empty())
    return parse_scene(builtin::walking_cube_text, builtin::walking_cube_source, deferred);
  return load_scene_file(o.scene_path, deferred);
}

}  // namespace

int run_simulate(const SimulateOptions& o) {
  Scene scene;
  Model model;
  try {
    apply_simd_option(o.simd);
    scene = load_scene(o);
    apply_overrides(scene, {.dt = o.dt, .duration = o.duration, .integrator = o.integrator,
                            .allow_unstable_dt = o.allow_unstable_dt}, "--");
    resolve_time_step(scene);
    for (const std::string& warning : scene.warnings) std::cerr << "springbok simulate: warning: " << warning << "\n";
    check_output_path({"--out", o.out, kTrajectoryFormat});
    if (!o.out.empty() && o.xdmf) check_output_path({"--out", xdmf_path_for(o.out)});
    model = build_model(scene.spec);
  } catch (const std::exception& e) {
    std::cerr << "springbok simulate: " << error_text(e) << "\n";
    return 2;
  }

  State state = initial_state(scene.spec);
  RunOptions run_options;
  std::unique_ptr<TrajectoryWriter> writer;
  const StopOnSignal stop;  // Ctrl-C, SIGTERM or SIGUSR1: end the run there, files complete to then
  run_options.stop = &stop.requested();
  try {
    if (!o.out.empty()) {
      writer = std::make_unique<TrajectoryWriter>(o.out, model,
                                                  TrajectoryInfo{scene.text, scene.source, o.every, o.xdmf});
      run_options.observer = writer.get();
      run_options.frame_every = o.every;
    }
    ProgressBar bar("simulate", model.sim.duration, "s");
    run_options.progress = [&bar](double t) { bar.update(t); };
    const RunResult result = run(model, state, run_options);
    bar.finish();
    if (writer) writer->close(result.status);

    const RunContext context{scene.source};
    if (o.json)
      std::cout << summary_json(model, result, context).dump(2) << "\n";
    else
      std::cout << summary_text(model, result, context);
    if (writer && !o.json) std::cout << "trajectory   " << o.out << "\n";
    if (result.status == RunStatus::diverged) {
      std::cerr << "springbok simulate: diverged: " << result.cause << "\n";
      return 3;
    }
    if (result.status == RunStatus::interrupted) {
      std::cerr << "springbok simulate: cut short by " << signal_name(stop.signal()) << ": "
                << result.cause << (!writer ? "" : o.xdmf ? "; the trajectory and its sidecar hold the frames up to then"
                                           : "; the trajectory holds the frames up to then")
                << "\n";
      return stop.exit_code();
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "springbok simulate: " << error_text(e) << "\n";
    return 1;
  }
}

void add_simulate_command(CLI::App& app, SimulateOptions& o, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Simulate a scene file (default: the built-in walking cube) and summarise it");
  cmd->add_option("scene", o.scene_path, "Scene TOML file (see docs/SCENES.md)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o.out, "Write the trajectory to this HDF5 file (plus a .xdmf sidecar)");
  cmd->add_option("--every", o.every, "Keep every N-th step in the trajectory")
      ->check(positive());
  cmd->add_flag("!--no-xdmf", o.xdmf,
                "Write no .xdmf sidecar (nor the per-frame views it reads, about 0.3 ms and 1.4 KB "
                "a frame)");
  cmd->add_flag("--json", o.json, "Print one JSON object instead of the summary");
  cmd->add_option("--dt", o.dt, "Override simulation.dt [s]")->check(positive());
  cmd->add_option("--duration", o.duration, "Override simulation.duration [s]")->check(non_negative());
  cmd->add_option("--integrator", o.integrator,
                  "Override simulation.integrator (" + names_in(kIntegratorNames) + ")");
  cmd->add_flag("--allow-unstable-dt", o.allow_unstable_dt,
                "Run a dt above the integrator's stability limit (simulation.allow_unstable_dt)");
  add_simd_option(cmd, o.simd);
  cmd->callback([&] { exit_code = run_simulate(o); });
}

}  // namespace springbok
