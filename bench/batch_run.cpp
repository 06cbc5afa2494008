// Runs the same-shape batch of `springbok bench` (64 3x3x3 robots) once, on one
// thread, on a given SIMD target and number of robots per register, for a
// given span of simulated time: a fixed amount of work to count instructions
// of under valgrind --tool=callgrind, where wall times are too noisy
// (docs/PERFORMANCE.md, "Robots side by side"). The difference between two
// spans cancels the start-up:
//   valgrind --tool=callgrind build/bench/batch_run avx2 4 0.01
//   valgrind --tool=callgrind build/bench/batch_run avx2 4 0.02
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "core/batch.hpp"
#include "core/model.hpp"
#include "core/simd_target.hpp"
#include "core/state.hpp"

int main(int argc, char** argv) {
  using namespace springbok;
  if (argc != 4) {
    std::fprintf(stderr, "usage: batch_run TARGET LANES SECONDS  (e.g. batch_run avx2 4 0.01)\n");
    return 2;
  }
  try {
    BatchOptions o;
    o.threads = 1;
    o.simd = parse_simd_target(argv[1], "TARGET");
    o.max_lanes = std::strtoul(argv[2], nullptr, 10);
    o.share_lanes = o.max_lanes != 1;
    const double seconds = std::atof(argv[3]);
    std::vector<Model> models;
    std::vector<State> states;
    for (ModelSpec& spec : bench::batch_3(64)) {
      spec.sim.duration = seconds;
      models.push_back(build_model(spec));
      states.push_back(initial_state(spec));
    }
    const std::vector<Evaluation> results = evaluate_batch(models, states, o);
    std::printf("%s, %zu lanes, %g s: robot 0 moved %.17g m\n", argv[1], o.max_lanes, seconds,
                results[0].displacement);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "batch_run: %s\n", e.what());
    return 2;
  }
}
