#include "cli/evolve_command.hpp"

#include <memory>

#include <CLI/CLI.hpp>

#include "cli/number_checks.hpp"
#include "cli/simd_option.hpp"
#include "evolution/algorithm.hpp"

namespace springbok {

void add_evolve_command(CLI::App& app, int& exit_code, worker::BatchFunctionFactory evaluate) {
  auto options = std::make_shared<EvolveOptions>();
  CLI::App* cmd = app.add_subcommand("evolve", "Evolve robots as a run config says (see docs/EVOLUTION.md)");
  cmd->add_option("--config", options->config, "Run config TOML file")->check(CLI::ExistingFile);
  cmd->add_option("--resume", options->resume, "Continue the run of this run file (written by --out)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--seed", options->seed, "Override run.seed")->check(non_negative());
  cmd->add_option("--generations", options->generations, "Override run.generations")->check(non_negative());
  cmd->add_option("--max-evaluations", options->max_evaluations,
                  "Override run.max_evaluations: stop before a generation would pass it (0: no cap)");
  cmd->add_option("--threads", options->threads, "Override run.threads (0: OpenMP's default)")
      ->check(non_negative());
  cmd->add_option("--algorithm", options->algorithm, "Override algorithm.name (" + names_in(kAlgorithmNames) + ")");
  cmd->add_option("--summary", options->summary, "Write a JSON summary of the run (no timings)");
  cmd->add_option("--champion-scene", options->champion_scene,
                  "Write the champion as a scene file, to simulate, view or render (a resumed run "
                  "rewrites the one it wrote before)");
  cmd->add_option("--out", options->out, "Write the run file (history and checkpoint, HDF5)");
  cmd->add_flag("--force", options->force, "Let --out replace a run file (else refused: --resume continues it)");
  add_simd_option(cmd, options->simd);
  cmd->add_option("--group", options->group,
                  "Evolve group G of J (G/J, from 0) of the islands: one job of a run split over J jobs");
  cmd->add_option("--migrants", options->migrants,
                  "With --group: the folder the jobs share for their migrants (created when missing)");
  cmd->add_flag("--async-migration", options->async_migration,
                "With --group: take the migrants that have come and never wait (not reproducible)");
  cmd->add_option("--checkpoint-every", options->checkpoint_every,
                  "Generations between checkpoints in the run file (default 1)")
      ->check(positive());
  cmd->callback([options, &exit_code, evaluate] { exit_code = run_evolve(*options, evaluate); });
}

}  // namespace springbok
