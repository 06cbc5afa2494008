// A worker rank: waits for the master's Setup, builds the run's genome space,
// then evaluates requests as they come (the next one is already queued while
// the current one runs) and answers each with its results, until told to stop.
// An evaluation that throws is answered as an error result for its
// candidates and the worker keeps serving; a message it cannot read, or a
// setup it cannot build, is reported to the master as a Failure.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "body/evaluation_config.hpp"
#include "body/evaluator.hpp"

namespace springbok::mpi {
class Session;
}

namespace springbok::worker {

// Evaluates a batch of candidates, one result each; may throw.
using BatchFunction = std::function<std::vector<Result>(std::span<const Candidate>)>;

// Makes a worker's batch function from the run's evaluation settings. The default decodes
// each genome and simulates the batch with OpenMP (LocalEvaluator).
using BatchFunctionFactory = std::function<BatchFunction(const EvaluationConfig& config, int rank)>;

BatchFunctionFactory simulate_batches();

struct Options {
  BatchFunctionFactory make_batch_function = simulate_batches();
  int threads = 0;   // OpenMP threads for the simulations; 0: the setup's, else OpenMP's default
  std::string simd;  // SIMD target (a --simd value); empty: the default (core/simd_target.hpp)
};

// Serves the master (rank 0 of the session's world) until it sends Stop.
// Returns 0 after a clean stop, 1 after reporting a Failure (the master then
// ends the job).
int serve(const mpi::Session& session, const Options& options);

}  // namespace springbok::worker
