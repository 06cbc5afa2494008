// A run of `springbok evolve --config CONFIG.toml [--seed S] [--generations G]
//  [--summary FILE.json] [--champion-scene FILE.toml] [--algorithm A]
//  [--max-evaluations N] [--threads N] [--out RUN.h5 [--force] [--checkpoint-every N]]
//  [--group G/J --migrants FOLDER [--async-migration]]`
// and `springbok evolve --resume RUN.h5 [--generations G] ...`. Under mpirun
// with several ranks, rank 0 runs the GA and the others evaluate. With
// --group, the job evolves group G of J of the islands, the migrants to and
// from the other jobs going through FOLDER (evolution/migrant_exchange.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "worker/worker.hpp"

namespace springbok {

// sysexits' EX_TEMPFAIL, "try again": what launch/slurm.sbatch requeues on
constexpr int kExitStopped = 75;

struct EvolveOptions {
  std::string config;                    // run config (see docs/EVOLUTION.md)
  std::string resume;                    // a run file to continue, instead of a config
  std::string out;                       // the run file to write, empty for none
  bool force = false;                    // --out may replace a run file
  int checkpoint_every = 1;              // generations between checkpoints in the run file
  std::optional<std::uint64_t> seed;     // overrides run.seed
  std::optional<int> generations;        // overrides run.generations
  std::optional<std::uint64_t> max_evaluations;   // overrides run.max_evaluations
  std::optional<int> threads;            // overrides run.threads
  std::string algorithm;                 // overrides algorithm.name
  std::string summary;                   // JSON summary, empty for none
  std::string champion_scene;            // the champion as a scene file, empty for none
  std::string simd;                      // SIMD target (--simd); empty: the default
  std::string group;                     // "G/J": group G (0 .. J-1) of a run split over J jobs
  std::string migrants;                  // the folder the jobs of a split run share
  bool async_migration = false;          // take what migrants have come, never wait
};

// Exit codes: 0 done, 1 an error while running (e.g. the summary cannot be
// written, a rank failed), 2 bad input (the config, an override, the run file, an output path),
// kExitStopped when a signal stopped the run after a generation, with its run
// file up to date to be resumed.
// Worker ranks evaluate with `evaluate` (the simulator; tests inject faults).
int run_evolve(const EvolveOptions& options,
               const worker::BatchFunctionFactory& evaluate = worker::simulate_batches());

}  // namespace springbok
