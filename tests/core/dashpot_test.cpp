// The Kelvin-Voigt dashpot beside a spring, F_a = c ((v_b - v_a) . u) u:
// two masses on one damped spring follow the analytic damped oscillator
// (decay rate and frequency), the ledger books what the dashpot takes, a
// rigid motion is not slowed, and the stability limit and dt = "auto" count
// the damping.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/model.hpp"
#include "core/scene.hpp"
#include "core/stability.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "tests/core/integrators.hpp"
#include "tests/core/extension_log.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

constexpr double m1 = 0.1, m2 = 0.3, k = 100.0, rest = 0.1, stretch = 0.01;
const double mu = m1 * m2 / (m1 + m2);

ModelSpec damped_pair(double c, Integrator integrator, double dt, double duration) {
  ModelSpec spec = testing::two_masses(m1, m2, k, rest, stretch);
  spec.springs[0].dashpot = c;
  spec.sim.integrator = integrator;
  spec.sim.dt = dt;
  spec.sim.duration = duration;
  return spec;
}

// mu x'' = -k x - c x' from x(0) = stretch, x'(0) = 0 (underdamped).
double analytic_extension(double c, double t) {
  const double gamma = c / mu, omega0 = std::sqrt(k / mu);
  const double omega_d = std::sqrt(omega0 * omega0 - 0.25 * gamma * gamma);
  return stretch * std::exp(-0.5 * gamma * t) *
         (std::cos(omega_d * t) + 0.5 * gamma / omega_d * std::sin(omega_d * t));
}

using testing::ExtensionLog;

ExtensionLog extension_log(const ModelSpec& spec, RunOptions options = {}) {
  ExtensionLog log(rest);
  options.observer = &log;
  options.frame_every = 1;
  const auto run = testing::simulate(spec, options);
  EXPECT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  return log;
}

// First order in dt for a velocity-dependent force: the Euler schemes, and
// Verlet, whose kick sees the half-step velocity (as with drag).
bool is_first_order(Integrator integrator) { return integrator != Integrator::rk4; }

class Dashpot : public ::testing::TestWithParam<Integrator> {};

// Damping ratio 0.1: every integrator at a small dt follows the analytic
// curve, amplitude (the decay rate) and phase (the damped frequency) both.
TEST_P(Dashpot, TwoMassesFollowTheAnalyticDampedOscillator) {
  const double c = 0.2 * std::sqrt(k * mu);  // zeta = c / (2 sqrt(k mu)) = 0.1
  const ExtensionLog log = extension_log(damped_pair(c, GetParam(), 1e-5, 0.5), testing::run_options_for(GetParam()));
  const bool first_order = is_first_order(GetParam());
  double worst = 0.0;
  for (std::size_t i = 0; i < log.t.size(); ++i)
    worst = std::max(worst, std::abs(log.extension[i] - analytic_extension(c, log.t[i])));
  EXPECT_LT(worst, (first_order ? 2e-3 : 1e-6) * stretch) << "worst deviation " << worst << " m";
  // and the damping is real: by t = 0.5 s the envelope fell to e^(-gamma t / 2)
  const double envelope = stretch * std::exp(-0.5 * (c / mu) * 0.5);
  EXPECT_LT(envelope, 0.2 * stretch);
}

// E + dissipated stays E(0), and over many periods the dashpot takes what
// the spring held: the ledger books its power c (dL/dt)^2.
TEST_P(Dashpot, TheLedgerBooksWhatTheDashpotTakes) {
  const double c = 0.2 * std::sqrt(k * mu);
  RunOptions options = testing::run_options_for(GetParam());
  options.track_energy = true;
  const auto run = testing::simulate(damped_pair(c, GetParam(), 1e-5, 1.0), options);
  ASSERT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  const EnergyReport& e = run.result.energy;
  const double stored = 0.5 * k * stretch * stretch;
  EXPECT_NEAR(e.initial, stored, 1e-12);
  EXPECT_GT(e.dissipated, 0.99 * stored);  // the envelope is e^-10 of its start by t = 1 s
  const bool first_order = is_first_order(GetParam());
  EXPECT_LT(e.max_rel_drift, first_order ? 5e-3 : 1e-6);
  EXPECT_NEAR(e.final + e.dissipated, e.initial, (first_order ? 5e-3 : 1e-6) * stored);
}

// Both masses moving alike: the dashpot sees no stretching and leaves the
// motion alone, as the global velocity damping would not.
TEST_P(Dashpot, DoesNotSlowARigidMotion) {
  ModelSpec spec = damped_pair(50.0, GetParam(), 1e-4, 0.2);
  spec.masses[1].position[0] = rest;  // at rest length: no spring force either
  for (MassSpec& m : spec.masses) m.velocity = {0.3, -0.2, 0.1};
  const auto run = testing::simulate(spec, testing::run_options_for(GetParam()));
  ASSERT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(run.state.vx[i], 0.3, 1e-12);
    EXPECT_NEAR(run.state.vy[i], -0.2, 1e-12);
    EXPECT_NEAR(run.state.vz[i], 0.1, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, Dashpot, ::testing::ValuesIn(testing::kAllIntegrators),
                         testing::integrator_case_name);

// The pair's one mode: omega^2 = k / mu and gamma = c / mu, which the
// eigenvalue routines find.
TEST(DashpotStability, TheDampingRateIsCOverTheReducedMass) {
  const ModelSpec spec = damped_pair(3.0, Integrator::symplectic_euler, 1e-4, 0.1);
  const Model model = build_model(spec);
  EXPECT_NEAR(max_damping_rate(model, initial_state(spec)), 3.0 / mu, 1e-9 * 3.0 / mu);
  ModelSpec plain = spec;
  plain.springs[0].dashpot = 0.0;
  EXPECT_EQ(max_damping_rate(build_model(plain), initial_state(plain)), 0.0);
}

// Symplectic Euler on a heavily damped pair (gamma = omega): stable just
// under the limit 4 / (gamma + sqrt(gamma^2 + 4 omega^2)), which is well below
// the undamped 2 / omega, and diverging just over it.
TEST(DashpotStability, SymplecticEulerFailsJustPastTheDampedLimit) {
  const double omega = std::sqrt(k / mu), c = omega * mu;  // gamma = omega
  const ModelSpec probe = damped_pair(c, Integrator::symplectic_euler, 1e-4, 0.1);
  const Model model = build_model(probe);
  const State start = initial_state(probe);
  const double limit = stability_limit(Integrator::symplectic_euler, max_natural_frequency(model, start),
                                       max_damping_rate(model, start));
  EXPECT_NEAR(limit, 4.0 / (omega + std::sqrt(5.0) * omega), 1e-9 * limit);
  EXPECT_LT(limit, 0.65 * 2.0 / omega);
  const auto grows = [&](double dt) {
    ModelSpec spec = damped_pair(c, Integrator::symplectic_euler, dt, 400 * dt);
    RunOptions options;
    options.track_energy = false;
    options.max_speed = 1e6;
    const auto run = testing::simulate(spec, options);
    const double x = std::hypot(run.state.x[1] - run.state.x[0], run.state.z[1] - run.state.z[0]) - rest;
    return run.result.status != RunStatus::ok || !(std::abs(x) < stretch);
  };
  EXPECT_FALSE(grows(0.98 * limit));
  EXPECT_TRUE(grows(1.02 * limit));
}

// A scene's dashpots: per spring and per primitive, checked, and counted by
// dt = "auto".
TEST(DashpotScene, KeysReadAndDtAutoCountsTheDamping) {
  const std::string base = R"(
[simulation]
dt = "auto"
duration = 0.1
gravity = [0.0, 0.0, 0.0]
[[mass]]
position = [0.0, 0.0, 1.0]
mass = 0.1
[[mass]]
position = [0.11, 0.0, 1.0]
mass = 0.3
[[spring]]
ends = [0, 1]
k = 100.0
rest = 0.1
)";
  const Scene plain = parse_scene(base, "plain");
  const Scene damped = parse_scene(base + "dashpot = 2.0\n", "damped");
  EXPECT_EQ(damped.spec.springs[0].dashpot, 2.0);
  EXPECT_LT(damped.spec.sim.dt, plain.spec.sim.dt);
  try {
    parse_scene(base + "dashpot = -1.0\n", "negative");
    FAIL() << "a negative dashpot was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("dashpot"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(">= 0"), std::string::npos) << e.what();
  }
  const Scene cube = parse_scene("[simulation]\ndt = 1e-4\nduration = 0.01\n[[cube]]\ncenter = [0.0, 0.0, 1.0]\n"
                                 "dashpot = 0.7\n",
                                 "cube");
  ASSERT_FALSE(cube.spec.springs.empty());
  for (const SpringSpec& s : cube.spec.springs) EXPECT_EQ(s.dashpot, 0.7);
}

}  // namespace
}  // namespace springbok
