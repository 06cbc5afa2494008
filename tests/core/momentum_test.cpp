// Without gravity or ground, internal spring forces cancel in pairs: linear
// momentum is conserved to rounding, for every integrator.
#include <cmath>

#include <gtest/gtest.h>

#include "core/step.hpp"
#include "tests/core/integrators.hpp"
#include "tests/core/measured.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

class Momentum : public ::testing::TestWithParam<Integrator> {};

TEST_P(Momentum, ConservedInFreeFlight) {
  ModelSpec spec;
  spec.sim.gravity = {0.0, 0.0, 0.0};
  spec.sim.duration = 0.2;
  spec.sim.dt = 1e-5;  // within explicit Euler's reach for 0.2 s
  spec.sim.integrator = GetParam();
  LatticeParams lattice;
  lattice.cells = {3, 2, 2};
  lattice.material.amplitude = 0.15;
  add_lattice(spec, lattice);
  // an uneven initial velocity field: drift, spin and shear
  for (std::size_t i = 0; i < spec.masses.size(); ++i) {
    auto& m = spec.masses[i];
    m.mass = 0.05 + 0.01 * static_cast<double>(i % 7);
    m.velocity = {0.3 + 0.1 * std::sin(1.0 * i), -0.2 * std::cos(2.0 * i), 0.05 * (i % 3)};
  }
  for (std::size_t s = 0; s < spec.springs.size(); ++s) spec.springs[s].phase = 0.7 * s;
  const auto run = testing::simulate(spec, testing::run_options_for(GetParam()));
  ASSERT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  testing::report(std::string(integrator_name(GetParam())) + " momentum drift",
                  run.result.momentum_drift);
  EXPECT_LT(run.result.momentum_drift, 1e-12);
  EXPECT_GT(std::abs(run.result.energy.actuation), 1e-4);  // the breathing really worked on it
}

INSTANTIATE_TEST_SUITE_P(Integrators, Momentum,
                         ::testing::ValuesIn(testing::kAllIntegrators), testing::integrator_case_name);

}  // namespace
}  // namespace springbok
