// springbok: evolve soft robots made of masses and springs.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/audit_command.hpp"
#include "cli/bench_command.hpp"
#include "cli/evolve_command.hpp"
#include "cli/inspect_command.hpp"
#include "cli/replay_command.hpp"
#include "cli/report_command.hpp"
#include "cli/simulate_command.hpp"
#include "cli/source_tree.hpp"
#include "cli/study_command.hpp"
#include "cli/tool_commands.hpp"
#include "core/build_info.hpp"
#include "core/error_text.hpp"
#include "core/simd_target.hpp"

int main(int argc, char** argv) {
  CLI::App app{"springbok: spring-mass soft-robot simulation and evolution"};
  app.require_subcommand(1);
  // the build and the SIMD target the steps would run on (SPRINGBOK_SIMD, else the widest)
  // and where it runs from: an install's prefix or a build tree (cli/source_tree.hpp)
  app.set_version_flag("--version",
                       [] {
                         return springbok::version_line(springbok::default_simd_target()) + "\n" +
                                springbok::install_line();
                       },
                       "Print the version, commit, build type, compiler, SIMD target and install, then exit");
  int exit_code = 0;
  springbok::SimulateOptions simulate;
  springbok::add_simulate_command(app, simulate, exit_code);
  springbok::add_bench_command(app, exit_code);
  springbok::add_tool_commands(app, exit_code);
  springbok::add_evolve_command(app, exit_code);
  springbok::add_inspect_command(app, exit_code);
  springbok::add_replay_command(app, exit_code);
  springbok::add_report_command(app, exit_code);
  springbok::add_study_command(app, exit_code);
  springbok::add_audit_command(app, exit_code);
  try {
    springbok::default_simd_target();  // a bad SPRINGBOK_SIMD is bad input, whatever the command
  } catch (const std::exception& e) {
    std::cerr << "springbok: " << springbok::error_text(e) << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return exit_code;
}
