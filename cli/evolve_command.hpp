// `springbok evolve --config CONFIG.toml [--seed S] [--generations G]
//  [--summary FILE.json] [--champion-scene FILE.toml] [--algorithm A]
//  [--max-evaluations N] [--threads N]`
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace springbok {

struct EvolveOptions {
  std::string config;                    // run config (see docs/EVOLUTION.md)
  std::optional<std::uint64_t> seed;     // overrides run.seed
  std::optional<int> generations;        // overrides run.generations
  std::optional<std::uint64_t> max_evaluations;   // overrides run.max_evaluations
  std::optional<int> threads;            // overrides run.threads
  std::string algorithm;                 // overrides algorithm.name
  std::string summary;                   // JSON summary, empty for none
  std::string champion_scene;            // the champion as a scene file, empty for none
};

// Exit codes: 0 done, 1 an error while running (e.g. the summary cannot be
// written), 2 bad input (the config, an override).
int run_evolve(const EvolveOptions& options);

// Registers the subcommand; `exit_code` receives run_evolve's result.
void add_evolve_command(CLI::App& app, int& exit_code);

}  // namespace springbok
