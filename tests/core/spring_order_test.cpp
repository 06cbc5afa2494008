// The spring pass's order: a permutation of the springs whose runs really have
// consecutive ends, and whose runs, R lanes wide, give bit for bit the forces
// of the one-spring-at-a-time pass.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "core/lane_kernel.hpp"
#include "core/lane_view.hpp"
#include "core/model.hpp"
#include "core/primitives.hpp"
#include "core/scratch.hpp"
#include "core/spring_order.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "tests/core/same_state.hpp"

namespace springbok {
namespace {

ModelSpec breathing_lattice() {
  ModelSpec spec;
  spec.sim.omega = 6.0;
  spec.ground.enabled = true;
  spec.ground.mu_s = 0.5;
  spec.ground.mu_k = 0.4;
  LatticeParams lattice;
  lattice.center = {0.0, 0.0, 0.0999};  // the bottom face just below the ground
  lattice.cells = {9, 3, 2};            // rows of 10 nodes: runs of 8, 4 and 2
  lattice.material.amplitude = 0.1;
  lattice.material.phase = 0.7;
  add_lattice(spec, lattice);
  for (std::size_t s = 0; s < spec.springs.size(); s += 5) spec.springs[s].cable = true;
  for (std::size_t i = 0; i < spec.masses.size(); ++i)
    spec.masses[i].velocity = {0.01 * static_cast<double>(i % 5), -0.02 * static_cast<double>(i % 3), 0.0};
  return spec;
}

TEST(SpringOrder, PermutationWithConsecutiveRuns) {
  const Model m = build_model(breathing_lattice());
  const SpringOrder order = order_springs(m.spring_a, m.spring_b);
  std::vector<std::int32_t> sorted = order.spring_of_slot;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t s = 0; s < sorted.size(); ++s) EXPECT_EQ(sorted[s], static_cast<std::int32_t>(s));
  const SpringRuns& r = order.runs;
  EXPECT_EQ(r.eights, m.spring_runs.eights);
  EXPECT_EQ(r.fours, m.spring_runs.fours);
  EXPECT_EQ(r.pairs, m.spring_runs.pairs);
  EXPECT_GT(r.eights, 0u);
  EXPECT_GT(r.fours, 0u);
  EXPECT_GT(r.pairs, 0u);
  // a lattice is rows of springs with constant offsets: most of them are in runs
  EXPECT_GT(r.singles_begin(), m.n_springs / 2);
  const auto check_runs = [&](std::size_t begin, std::size_t count, std::size_t size) {
    for (std::size_t q = 0; q < count; ++q)
      for (std::size_t i = 1; i < size; ++i) {
        const std::int32_t s = order.spring_of_slot[begin + q * size + i - 1],
                           t = order.spring_of_slot[begin + q * size + i];
        EXPECT_EQ(m.spring_a[t], m.spring_a[s] + 1);
        EXPECT_EQ(m.spring_b[t], m.spring_b[s] + 1);
      }
  };
  check_runs(0, r.eights, 8);
  check_runs(r.fours_begin(), r.fours, 4);
  check_runs(r.pairs_begin(), r.pairs, 2);
  // the slots carry the data of the springs they hold
  for (std::size_t p = 0; p < m.n_springs; ++p) {
    const std::int32_t s = order.spring_of_slot[p];
    EXPECT_EQ(m.slot_a[p], m.spring_a[s]);
    EXPECT_EQ(m.slot_b[p], m.spring_b[s]);
    for_each_parameter([&](const std::vector<double>& slots, const std::vector<double>& springs) {
      EXPECT_EQ(slots[p], springs[s]);
    }, m.slot, m.spring);
  }
}

TEST(SpringOrder, RunsMatchTheSingleSpringPassBitForBit) {
  const ModelSpec spec = breathing_lattice();
  const Model runs = build_model(spec);
  Model single = runs;
  single.spring_runs = {};  // every slot through the one-at-a-time loop
  // the widest target steps runs of 8, 4 and 2 springs in one register
  const LaneKernels& kernels = lane_kernels(available_simd_targets().front());
  State a = initial_state(spec), b = initial_state(spec);
  StepScratch sa = make_scratch(lanes_of(runs), kernels), sb = make_scratch(lanes_of(single), kernels);
  for (int k = 0; k < 300; ++k) {
    step(runs, a, sa, false);
    step(single, b, sb, false);
  }
  testing::expect_same_state(a, b);
  EXPECT_EQ(sa.spring_fx, sb.spring_fx);
  EXPECT_EQ(sa.spring_fz, sb.spring_fz);
}

}  // namespace
}  // namespace springbok
