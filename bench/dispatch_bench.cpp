// The master's cost of handing out work, measured apart from the simulator:
// workers answer every candidate after a fixed time (sleeping, so that many
// more workers than cores can be emulated) and the master dispatches batches
// as it does for a generation. Run under mpirun (docs/SCALING.md):
//   launch/local.sh 4 ... is for springbok; this one:
//   mpirun -n R build/bench/springbok_dispatch_bench --evaluation-ms 10 --batch 96 --batches 20
// Prints one JSON line from rank 0: master CPU per evaluation and per
// message, worker utilisation, wall time.
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "evolution/config.hpp"
#include "evolution/genome_space.hpp"
#include "master/mpi_evaluator.hpp"
#include "mpi/session.hpp"
#include "worker/worker.hpp"

namespace {

using namespace springbok;

// answers each candidate after `seconds`, with a fitness made from its id
worker::BatchFunctionFactory sleeping(double seconds) {
  return [seconds](const EvolutionConfig&, int) -> worker::BatchFunction {
    return [seconds](std::span<const Candidate> batch) {
      std::vector<Result> out;
      for (const Candidate& c : batch) {
        if (seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
        Fitness f;
        f.valid = true;
        f.value = static_cast<double>(c.id % 1000);
        out.push_back({c.id, f, {1, seconds}});
      }
      return out;
    };
  };
}

}  // namespace

int main(int argc, char** argv) {
  double evaluation_ms = 10.0;
  std::size_t batch = 96;
  int batches = 10;
  double target_request_ms = 50.0;
  CLI::App app{"master dispatch cost with synthetic evaluations"};
  app.add_option("--evaluation-ms", evaluation_ms, "Time a worker takes per candidate");
  app.add_option("--batch", batch, "Candidates per batch (a generation)");
  app.add_option("--batches", batches, "Batches to dispatch");
  app.add_option("--target-request-ms", target_request_ms, "Pack candidates until a request takes this long");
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
  if (session.rank() != 0) {
    worker::Options options;
    options.make_batch_function = sleeping(evaluation_ms / 1000.0);
    options.threads = 1;
    options.simd = "scalar";  // one robot per register: requests are packed by time and balance alone
    return worker::serve(MPI_COMM_WORLD, session.rank(), session.host(), options);
  }

  std::vector<int> workers;
  for (int r = 1; r < session.size(); ++r) workers.push_back(r);
  mpi::Endpoint endpoint(MPI_COMM_WORLD, workers);
  master::DispatchOptions options;
  options.target_request_s = target_request_ms / 1000.0;
  master::MpiEvaluator evaluator(endpoint, workers, config, options);
  auto space = make_genome_space(config.genome, config.body, config.physics);
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < batch; ++i) {
    Rng rng(RngKey{7, 0, 0, static_cast<std::uint32_t>(i), Stream::initial});
    candidates.push_back({make_id(0, 1, static_cast<std::uint32_t>(i)), space->random(rng)});
  }
  master::DispatchStats total;
  for (int b = 0; b < batches; ++b) {
    evaluator.evaluate(candidates);
    total.add(evaluator.last());
  }
  evaluator.stop("done");
  const double evaluations = static_cast<double>(total.evaluations);
  nlohmann::json j = {{"ranks", session.size()},
                      {"workers", workers.size()},
                      {"evaluation_ms", evaluation_ms},
                      {"batch", batch},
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
