// `springbok bench [--json] [--quick] [--trials N] [--simd NAME]`: the standard
// throughput tables (docs/PERFORMANCE.md) measured on this machine, one per
// SIMD target it runs (or the one --simd names).
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace springbok {

struct BenchOptions {
  bool json = false;   // one JSON object on stdout instead of the table
  bool quick = false;  // 3 trials of ~0.1 s: a smoke test, not figures to quote
  int trials = 0;      // 0: 5 (3 with --quick)
  std::string simd;    // one SIMD target's table; empty: every target this CPU runs
};

// Exit codes: 0 measured (whether or not every goal was met: see the goals'
// verdicts), 1 an error while measuring, 2 a bad --simd.
int run_bench(const BenchOptions& options);

// Registers the subcommand; `exit_code` receives run_bench's result.
void add_bench_command(CLI::App& app, int& exit_code);

}  // namespace springbok
