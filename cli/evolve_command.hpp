// `springbok evolve`: its options, parsed into the run's EvolveOptions
// (run/evolve_run.hpp), which says what the command does.
#pragma once

#include "run/evolve_run.hpp"
#include "worker/worker.hpp"

namespace CLI {
class App;
}

namespace springbok {

// Registers the subcommand; `exit_code` receives run_evolve's result.
void add_evolve_command(CLI::App& app, int& exit_code,
                        worker::BatchFunctionFactory evaluate = worker::simulate_batches());

}  // namespace springbok
