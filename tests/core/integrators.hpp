// Integrators as test parameters: what holds for every integrator is
// instantiated over kAllIntegrators, each case named after its integrator.
#pragma once

#include <array>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/model_spec.hpp"
#include "core/simulation.hpp"
#include "core/step.hpp"

namespace springbok::testing {

inline constexpr std::array<Integrator, 5> kAllIntegrators{
    Integrator::explicit_euler, Integrator::symplectic_euler, Integrator::verlet, Integrator::rk4,
    Integrator::implicit_euler};

// The integrators with a finite stability limit: they blow up when dt is too large.
inline constexpr std::array<Integrator, 4> kConditionallyStable{
    Integrator::explicit_euler, Integrator::symplectic_euler, Integrator::verlet, Integrator::rk4};

// Explicit Euler makes energy at every dt (it has no stability limit to stay
// within), which a run with the ledger calls a divergence past a quarter of
// its work: the tests of other properties (momentum, bits at any thread
// count) run it with that check off.
inline RunOptions run_options_for(Integrator integrator) {
  RunOptions options;
  if (integrator == Integrator::explicit_euler)
    options.max_energy_created = std::numeric_limits<double>::infinity();
  return options;
}

inline std::string integrator_case_name(const ::testing::TestParamInfo<Integrator>& info) {
  return std::string(integrator_name(info.param));
}

}  // namespace springbok::testing
