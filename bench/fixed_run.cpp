// A fixed amount of stepping, to count instructions of under
// valgrind --tool=callgrind where wall times are too noisy
// (docs/PERFORMANCE.md). Two spans of simulated time and the difference of
// their counts cancel the start-up:
//   fixed_run batch TARGET LANES SECONDS   the same-shape batch of `springbok bench`
//                                          (64 3x3x3 robots), 1 thread, LANES robots per register
//   fixed_run morphologies TARGET LANES SECONDS  its batch of 64 morphologies of one 3x3x3 grid
//   fixed_run morphologies6 TARGET LANES SECONDS its batch of 64 morphologies of one 6x6x6 grid
//   fixed_run ledger TARGET SECONDS on|off the bench's 3x3x3 lattice through run(), with
//                                          the energy ledger on or off
//   fixed_run lattice TARGET THREADS SECONDS the bench's 10x10x10 lattice through run(), without
//                                          the ledger, on THREADS threads
//   fixed_run scenes FOLDER               writes that batch as scene files robot_NN.toml, for
//                                          the Python module's comparison (bench/python_batch.py)
// e.g. valgrind --tool=callgrind build/bench/fixed_run batch avx2 4 0.01
// Each prints its spring evaluations per second too (the wall time of the run
// alone, model building excluded).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "core/batch.hpp"
#include "core/scene_writer.hpp"
#include "core/model.hpp"
#include "core/simd_target.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"

namespace {

using namespace springbok;

double rate = 0.0;  // of the last run: spring evaluations per second

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double shared = 0.0;  // of the last batch: the share of its robots that ran side by side

double batch(std::vector<ModelSpec> specs, SimdTarget target, std::size_t lanes, double seconds) {
  BatchOptions o;
  o.threads = 1;
  o.simd = target;
  o.max_lanes = lanes;
  o.share_lanes = lanes != 1;
  std::vector<Model> models;
  std::vector<State> states;
  for (ModelSpec& spec : specs) {
    spec.sim.duration = seconds;
    models.push_back(build_model(spec));
    states.push_back(initial_state(spec));
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Evaluation> e = evaluate_batch(models, states, o);
  const double wall = seconds_since(start);
  double evaluations = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) evaluations += static_cast<double>(e[i].steps * models[i].n_springs);
  rate = evaluations / wall;
  shared = static_cast<double>(std::count_if(e.begin(), e.end(), [](const Evaluation& r) { return r.lanes > 1; })) /
           static_cast<double>(e.size());
  return e[0].displacement;
}

int write_scenes(const std::string& folder) {
  const std::vector<ModelSpec> specs = bench::batch_3(64);
  for (std::size_t r = 0; r < specs.size(); ++r) {
    const std::string path = folder + "/robot_" + (r < 10 ? "0" : "") + std::to_string(r) + ".toml";
    std::ofstream out(path);
    out << write_scene(specs[r], "bench batch robot", "the same-shape batch of springbok bench");
    if (!out) throw std::runtime_error("cannot write " + path);
  }
  std::printf("wrote %zu scenes to %s\n", specs.size(), folder.c_str());
  return 0;
}

// A lattice through run(), for `seconds` of simulated time.
double lattice(ModelSpec spec, SimdTarget target, int threads, double seconds, bool ledger) {
  spec.sim.duration = seconds;
  const Model model = build_model(spec);
  State state = initial_state(spec);
  RunOptions o;
  o.threads = threads;
  o.simd = target;
  o.track_energy = ledger;
  const RunResult r = run(model, state, o);
  rate = r.spring_evals_per_s;
  return r.displacement;
}

int usage() {
  std::fprintf(stderr,
               "usage: fixed_run batch|morphologies|morphologies6 TARGET LANES SECONDS | fixed_run ledger TARGET SECONDS on|off |"
               " fixed_run lattice TARGET THREADS SECONDS | fixed_run scenes FOLDER\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 3 && std::string(argv[1]) == "scenes") return write_scenes(argv[2]);
    if (argc != 5) return usage();
    const std::string what = argv[1];
    const SimdTarget target = parse_simd_target(argv[2], "TARGET");
    double moved = 0.0;
    const bool batches = what == "batch" || what == "morphologies" || what == "morphologies6";
    if (batches)
      moved = batch(what == "batch" ? bench::batch_3(64) : bench::morphologies(what == "morphologies" ? 3 : 6, 64),
                    target, std::strtoul(argv[3], nullptr, 10), std::atof(argv[4]));
    else if (what == "ledger" && (std::string(argv[4]) == "on" || std::string(argv[4]) == "off"))
      moved = lattice(bench::lattice_3(), target, 1, std::atof(argv[3]), std::string(argv[4]) == "on");
    else if (what == "lattice")
      moved = lattice(bench::lattice_10(), target, std::atoi(argv[3]), std::atof(argv[4]), false);
    else return usage();
    std::printf("%s: robot 0 moved %.17g m; %.6g spring evaluations/s", what.c_str(), moved, rate);
    if (batches) std::printf("; %.0f%% side by side", 100.0 * shared);
    std::printf("\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fixed_run: %s\n", e.what());
    return 2;
  }
}
