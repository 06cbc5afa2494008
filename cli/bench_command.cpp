#include "cli/bench_command.hpp"

#include <exception>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "bench/report.hpp"
#include "bench/standard_report.hpp"
#include "cli/number_checks.hpp"
#include "cli/simd_option.hpp"
#include "core/error_text.hpp"
#include "core/simd_target.hpp"

namespace springbok {

int run_bench(const BenchOptions& o) {
  bench::StandardOptions so;
  try {
    apply_simd_option(o.simd);
    if (!o.simd.empty()) so.only = default_simd_target();
  } catch (const std::exception& e) {
    std::cerr << "springbok bench: " << error_text(e) << "\n";
    return 2;
  }
  try {
    so.quick = o.quick;
    so.trials = o.trials;
    so.progress = [](const std::string& line) { std::cerr << "springbok bench: " << line << "\n"; };
    const bench::Report report = bench::standard_report(so);
    if (o.json)
      std::cout << bench::to_json(report).dump(2) << "\n";
    else
      std::cout << bench::to_text(report);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "springbok bench: " << error_text(e) << "\n";
    return 1;
  }
}

void add_bench_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Measure spring evaluations per second on the standard scenes, per SIMD target");
  cmd->add_flag("--json", o->json, "Print one JSON object (for bench/plot_throughput.py)");
  cmd->add_flag("--quick", o->quick, "3 trials of ~0.1 s instead of 5 of ~0.2 s (a smoke test)");
  cmd->add_option("--trials", o->trials, "Trials per measurement (median reported)")
      ->check(positive());
  add_simd_option(cmd, o->simd);
  cmd->callback([o, &exit_code] { exit_code = run_bench(*o); });
}

}  // namespace springbok
