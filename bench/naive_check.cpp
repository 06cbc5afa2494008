// Is the naive baseline simulating the same physics as springbok? Steps both on
// the same scenes and prints the largest distance between corresponding nodes
// (over all nodes, up to the given step). Not a test: the two differ by rounding
// (a different summation order, L0 from a per-spring sin instead of the
// precomputed sin/cos expansion) and, once friction acts on a sliding node, by
// the friction rule (the notes' force rule vs springbok's velocity-level Coulomb
// friction, docs/PHYSICS.md).
//
//   build/bench/naive_check     (no arguments) the scenes below, each also without friction
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "bench/naive_baseline.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"
#include "core/step.hpp"

namespace {

using namespace springbok;

double deviation(const State& s, const bench::naive::Simulator& n) {
  double worst = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& p = n.masses[i].p;
    worst = std::max(worst, std::hypot(s.x[i] - p.x, s.y[i] - p.y, s.z[i] - p.z));
  }
  return worst;
}

double lowest(const State& s) { return *std::min_element(s.z.begin(), s.z.end()); }

void compare(const std::string& name, const ModelSpec& spec, const std::vector<int>& report_at) {
  const Model model = build_model(spec);
  State state = initial_state(spec);
  StepScratch scratch = make_scratch(model);
  bench::naive::Simulator naive(spec);
  std::printf("\n%s (%zu masses, %zu springs)\n", name.c_str(), model.n_masses, model.n_springs);
  std::printf("%8s %10s %16s %16s\n", "step", "t [s]", "max |dp| [m]", "lowest z [m]");
  double worst = 0.0;
  std::size_t next = 0;
  for (int k = 1; k <= report_at.back(); ++k) {
    step(model, state, scratch, false);
    naive.step();
    worst = std::max(worst, deviation(state, naive));
    if (k == report_at[next]) {
      std::printf("%8d %10.4f %16.3e %16.6f\n", k, state.t, worst, lowest(state));
      ++next;
    }
  }
}

}  // namespace

int main() {
  std::printf("naive baseline vs springbok: largest node distance so far\n");
  compare("bouncing cube (scenes/bouncing_cube.toml: dropped from 0.3 m, no damping)",
          bench::bouncing_cube(), {100, 200, 300, 500, 1000, 2000, 2500, 3000, 4000, 5000});
  {
    ModelSpec low = bench::bouncing_cube();
    for (auto& m : low.masses) m.position[2] -= 0.3 - 0.005;  // bottom 5 mm above the ground
    compare("bouncing cube dropped from 5 mm (contact within the first 350 steps)", low,
            {100, 200, 300, 400, 500, 1000, 2000, 5000});
  }
  {
    ModelSpec low = bench::bouncing_cube();
    for (auto& m : low.masses) m.position[2] -= 0.3 - 0.005;
    low.ground.mu_s = low.ground.mu_k = 0.0;
    compare("same, frictionless ground (isolates the friction rule)", low,
            {100, 200, 300, 400, 500, 1000, 2000, 5000});
  }
  compare("single cube of the table (resting, breathing, friction, damping 0.999)",
          bench::single_cube(), {100, 200, 300, 500, 1000, 2000, 5000, 10000});
  {
    ModelSpec cube = bench::single_cube();
    cube.ground.mu_s = cube.ground.mu_k = 0.0;
    compare("same, frictionless ground", cube, {100, 200, 300, 500, 1000, 2000, 5000, 10000});
  }
  return 0;
}
