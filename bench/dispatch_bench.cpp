// The master's cost of handing out work, measured apart from the simulator:
// workers answer every candidate after a fixed time (sleeping, so that many
// more workers than cores can be emulated) and the master dispatches either
// flat batches, one after another, or the GA's islands: each island breeding
// as soon as its evaluations and migrants are in, or (--in-step) all islands
// in step, as with a barrier at every generation. Run under mpirun
// (docs/SCALING.md):
//   mpirun -n R build/bench/springbok_dispatch_bench --evaluation-ms 10 --batch 96 --batches 20
//   mpirun -n R build/bench/springbok_dispatch_bench --evaluation-ms 10 --islands 8 --per-island 30 --batches 20
// Prints one JSON line from rank 0: master CPU per evaluation and per
// message, worker utilisation, wall time.
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "body/genome_space.hpp"
#include "evolution/archipelago.hpp"
#include "evolution/config.hpp"
#include "evolution/evolve.hpp"
#include "master/mpi_evaluator.hpp"
#include "mpi/session.hpp"
#include "worker/worker.hpp"

namespace {

using namespace springbok;

// answers each candidate after `seconds`, with a fitness made from its id; the
// time it reports is the time it slept (a sleep overruns on a loaded machine,
// and that is the worker's time, not the master's)
worker::BatchFunctionFactory sleeping(double seconds) {
  return [seconds](const EvaluationConfig&, int) -> worker::BatchFunction {
    return [seconds](std::span<const Candidate> batch) {
      std::vector<Result> out;
      for (const Candidate& c : batch) {
        const auto start = std::chrono::steady_clock::now();
        if (seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
        const double slept = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        Fitness f;
        f.valid = true;
        f.value = static_cast<double>(c.id % 1000);
        out.push_back({c.id, f, {1, slept}});
      }
      return out;
    };
  };
}

// `batches` flat batches of `batch` candidates, each id evaluated once
void flat_batches(master::MpiEvaluator& evaluator, const GenomeSpace& space, std::size_t batch, int batches) {
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < batch; ++i) {
    Rng rng(RngKey{7, 0, 0, static_cast<std::uint32_t>(i), Stream::initial});
    candidates.push_back({0, space.random(rng)});
  }
  for (int b = 0; b < batches; ++b) {
    for (std::size_t i = 0; i < batch; ++i)
      candidates[i].id = make_id(0, static_cast<std::uint32_t>(b + 1), static_cast<std::uint32_t>(i));
    evaluator.evaluate(candidates);
  }
}

// the GA's islands for `generations` generations after generation 0
void islands(master::MpiEvaluator& evaluator, const EvolutionConfig& config, const GenomeSpace& space,
             bool in_step) {
  Archipelago archipelago(config, space, evaluator);
  archipelago.initialize();
  const std::uint32_t last = last_generation(config);
  while (archipelago.generation() < last)
    if (in_step)
      archipelago.step();
    else
      archipelago.next_generation(last);
}

}  // namespace

int main(int argc, char** argv) {
  double evaluation_ms = 10.0;
  std::size_t batch = 96;
  int batches = 10;
  double target_request_ms = 50.0;
  int n_islands = 0;
  int per_island = 30;
  bool in_step = false;
  CLI::App app{"master dispatch cost with synthetic evaluations"};
  app.add_option("--evaluation-ms", evaluation_ms, "Time a worker takes per candidate");
  app.add_option("--batch", batch, "Candidates per batch (a generation)");
  app.add_option("--batches", batches, "Batches to dispatch");
  app.add_option("--target-request-ms", target_request_ms, "Pack candidates until a request takes this long");
  app.add_option("--islands", n_islands, "Dispatch the GA's islands instead of flat batches (--batches generations)");
  app.add_option("--per-island", per_island, "Evaluations per island and generation");
  app.add_flag("--in-step", in_step, "Islands in step: every generation waits for the slowest island");
  CLI11_PARSE(app, argc, argv);

  mpi::Session session;
  if (session.size() < 2) {
    std::fprintf(stderr, "run under mpirun with at least 2 ranks\n");
    return 2;
  }
  // a gait task on the cube: genomes of 3 x 28 doubles, as the gait runs send
  EvolutionConfig config = default_config();
  config.genome.kind = GenomeKind::gait;
  config.body.cells = {1, 1, 1};
  if (n_islands > 0) {
    config.run.islands = n_islands;
    config.run.population = per_island + config.algorithm.elitism;
    config.run.generations = batches;
  }
  if (session.rank() != 0) {
    worker::Options options;
    options.make_batch_function = sleeping(evaluation_ms / 1000.0);
    options.threads = 1;
    options.simd = "scalar";  // one robot per register: requests are packed by time and balance alone
    return worker::serve(session, options);
  }

  std::vector<int> workers;
  for (int r = 1; r < session.size(); ++r) workers.push_back(r);
  mpi::Endpoint endpoint(session, workers);
  master::DispatchOptions options;
  options.target_request_s = target_request_ms / 1000.0;
  master::MpiEvaluator evaluator(endpoint, workers, config, options);
  auto space = make_genome_space(config.genome, config.body, config.physics);
  evaluator.take_interval();   // from here on
  if (n_islands > 0)
    islands(evaluator, config, *space, in_step);
  else
    flat_batches(evaluator, *space, batch, batches);
  const master::DispatchStats total = evaluator.take_interval();
  evaluator.stop("done");
  const double evaluations = static_cast<double>(total.evaluations);
  nlohmann::json j = {{"ranks", session.size()},
                      {"workers", workers.size()},
                      {"evaluation_ms", evaluation_ms},
                      {"batch", n_islands > 0 ? static_cast<std::size_t>(n_islands * per_island) : batch},
                      {"islands", n_islands},
                      {"in_step", in_step},
                      {"batches", batches},
                      {"requests", total.requests},
                      {"candidates_per_request", evaluations / static_cast<double>(total.requests)},
                      {"master_cpu_us_per_evaluation", 1e6 * total.master_cpu_s / evaluations},
                      {"master_cpu_us_per_message", 1e6 * total.master_cpu_s / static_cast<double>(total.messages)},
                      {"master_cpu_share", total.master_cpu_s / total.wall_s},
                      {"worker_utilisation", total.utilisation()},
                      {"evaluations_per_s", evaluations / total.wall_s},
                      {"wall_s", total.wall_s}};
  std::printf("%s\n", j.dump().c_str());
  return 0;
}
