// Two masses on a spring: the period is 2*pi*sqrt(mu/k) and each integrator's
// error shrinks with dt at the rate of its order.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/step.hpp"
#include "tests/core/measured.hpp"
#include "tests/core/extension_log.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

constexpr double m1 = 0.1, m2 = 0.3, k = 100.0, rest = 0.1, stretch = 0.01;
const double mu = m1 * m2 / (m1 + m2);
const double omega = std::sqrt(k / mu);

using testing::ExtensionLog;

ExtensionLog simulate_log(Integrator integrator, double dt, double duration) {
  ModelSpec spec = testing::two_masses(m1, m2, k, rest, stretch);
  spec.sim.integrator = integrator;
  spec.sim.dt = dt;
  spec.sim.duration = duration;
  ExtensionLog log(rest);
  RunOptions options;
  options.observer = &log;
  options.frame_every = 1;
  options.track_energy = false;
  testing::simulate(spec, options);
  return log;
}

// Mean period from upward zero crossings, located by linear interpolation.
double measured_period(const ExtensionLog& log) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < log.t.size(); ++i)
    if (log.extension[i - 1] < 0.0 && log.extension[i] >= 0.0) {
      const double f = log.extension[i - 1] / (log.extension[i - 1] - log.extension[i]);
      crossings.push_back(log.t[i - 1] + f * (log.t[i] - log.t[i - 1]));
    }
  EXPECT_GE(crossings.size(), 3u);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

// Largest deviation from the analytic extension stretch*cos(omega t).
double max_error(const ExtensionLog& log) {
  double worst = 0.0;
  for (std::size_t i = 0; i < log.t.size(); ++i)
    worst = std::max(worst, std::abs(log.extension[i] - stretch * std::cos(omega * log.t[i])));
  return worst;
}

struct OrderCase {
  Integrator integrator;
  double dt;        // the coarser of the two steps compared
  double order;     // expected order of convergence
};

class Oscillator : public ::testing::TestWithParam<OrderCase> {};

TEST_P(Oscillator, PeriodMatchesAnalytic) {
  const double period = 2.0 * std::numbers::pi * std::sqrt(mu / k);
  const ExtensionLog log = simulate_log(GetParam().integrator, 1e-4, 1.0);
  const double measured = measured_period(log);
  testing::report(std::string(integrator_name(GetParam().integrator)) +
                      " period relative error at dt = 1e-4",
                  std::abs(measured - period) / period);
  EXPECT_NEAR(measured, period, 1e-3 * period)
      << integrator_name(GetParam().integrator);
}

TEST_P(Oscillator, ErrorShrinksAtTheIntegratorsOrder) {
  const auto [integrator, dt, order] = GetParam();
  const double coarse = max_error(simulate_log(integrator, dt, 1.0));
  const double fine = max_error(simulate_log(integrator, dt / 2.0, 1.0));
  const double observed = std::log2(coarse / fine);
  testing::report(std::string(integrator_name(integrator)) + " observed order", observed);
  EXPECT_NEAR(observed, order, 0.3) << integrator_name(integrator) << ": errors " << coarse
                                    << " at dt = " << dt << ", " << fine << " at dt/2";
}

INSTANTIATE_TEST_SUITE_P(
    Integrators, Oscillator,
    ::testing::Values(OrderCase{Integrator::explicit_euler, 2e-5, 1.0},
                      OrderCase{Integrator::symplectic_euler, 2e-4, 1.0},
                      OrderCase{Integrator::verlet, 1e-3, 2.0},
                      OrderCase{Integrator::rk4, 2e-3, 4.0},
                      OrderCase{Integrator::implicit_euler, 2e-5, 1.0}),
    [](const auto& info) { return std::string(integrator_name(info.param.integrator)); });

}  // namespace
}  // namespace springbok
