// `springbok bench [--json] [--quick] [--trials N]`: the standard throughput table
// (docs/PERFORMANCE.md) measured on this machine.
#pragma once

namespace CLI {
class App;
}

namespace springbok {

struct BenchOptions {
  bool json = false;   // one JSON object on stdout instead of the table
  bool quick = false;  // 3 trials of ~0.1 s: a smoke test, not figures to quote
  int trials = 0;      // 0: 5 (3 with --quick)
};

// Exit codes: 0 measured (whether or not every target was met: see the table's
// pass/FAIL marks, or "all_pass" in the JSON), 1 an error while measuring.
int run_bench(const BenchOptions& options);

// Registers the subcommand; `exit_code` receives run_bench's result.
void add_bench_command(CLI::App& app, int& exit_code);

}  // namespace springbok
