// `springbok report RUN.h5... --out DIR`: PNG charts and an index.html of one
// or more runs (run/report_runs.py draws them: best and mean fitness
// against evaluations, runs of one algorithm as mean +- standard error and
// algorithms side by side, every evaluation as a dot, diversity per island,
// migrations), and the champion's video when `render` works here.
#pragma once

namespace CLI {
class App;
}

namespace springbok {

// Registers the subcommand; `exit_code` becomes 2 for a file that is not a
// readable run file, 1 when the charts cannot be drawn.
void add_report_command(CLI::App& app, int& exit_code);

}  // namespace springbok
