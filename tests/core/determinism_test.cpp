// The same model gives the same bits whatever the number of OpenMP threads,
// under every integrator.
#include <omp.h>

#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

#include "core/step.hpp"
#include "tests/core/integrators.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

// FNV-1a over the bytes of the state.
std::uint64_t hash(const State& s) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&](const std::vector<double>& v) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(v.data());
    for (std::size_t i = 0; i < v.size() * sizeof(double); ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  };
  for (const auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz}) mix(*v);
  return h;
}

ModelSpec breathing_lattice(int n, Integrator integrator) {
  ModelSpec spec;
  spec.sim.duration = 0.02;
  spec.sim.integrator = integrator;
  spec.sim.damping = 0.999;
  spec.sim.drag = 0.1;
  spec.ground.enabled = true;
  LatticeParams lattice;
  lattice.cells = {n, n, n};
  lattice.center = {0.0, 0.0, 0.5 * n * lattice.cell_size - 0.001};  // starts pressed into the ground
  lattice.velocity = {0.2, 0.0, 0.0};
  lattice.material.amplitude = 0.1;
  add_lattice(spec, lattice);
  for (std::size_t s = 0; s < spec.springs.size(); ++s) spec.springs[s].phase = 0.01 * s;
  // a step of implicit Euler solves a system over every spring: a few steps show its bits
  if (integrator == Integrator::implicit_euler) spec.sim.duration = 5 * spec.sim.dt;
  return spec;
}

// The run's final state on exactly `threads` threads: asked for, not left to
// the run's own choice (which may keep to one on a busy machine), and checked.
std::uint64_t hash_with_threads(const ModelSpec& spec, int threads, RunOptions options) {
  omp_set_num_threads(threads);
  options.threads = threads;
  const auto run = testing::simulate(spec, options);
  EXPECT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  const bool parallel = build_model(spec).n_springs >= options.parallel_min_springs;
  EXPECT_EQ(run.result.threads, parallel ? threads : 1);
  return hash(run.state);
}

class Threads : public ::testing::TestWithParam<Integrator> {};

TEST_P(Threads, LargeLatticeIsBitIdenticalOnOneAndTwoThreads) {
  const ModelSpec spec = breathing_lattice(10, GetParam());  // 14,230 springs: runs in parallel
  const RunOptions options = testing::run_options_for(GetParam());
  ASSERT_GE(spec.springs.size(), options.parallel_min_springs);
  EXPECT_EQ(hash_with_threads(spec, 1, options), hash_with_threads(spec, 2, options));
}

TEST_P(Threads, ForcedParallelSmallModelMatchesSerial) {
  const ModelSpec spec = breathing_lattice(3, GetParam());
  RunOptions serial = testing::run_options_for(GetParam()), parallel = serial;
  serial.parallel_min_springs = 1u << 30;
  parallel.parallel_min_springs = 0;
  const std::uint64_t reference = hash_with_threads(spec, 1, serial);
  EXPECT_EQ(hash_with_threads(spec, 2, parallel), reference);
  EXPECT_EQ(hash_with_threads(spec, 3, parallel), reference);
}

INSTANTIATE_TEST_SUITE_P(Integrators, Threads, ::testing::ValuesIn(testing::kAllIntegrators),
                         testing::integrator_case_name);

}  // namespace
}  // namespace springbok
