// Stability: omega_max against its analytic value, the measured critical dt of
// the symplectic schemes against 2 / omega_max, and backward Euler bounded (and
// dissipating) far beyond every explicit limit.
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "core/damping.hpp"
#include "core/energy.hpp"
#include "core/model.hpp"
#include "core/primitives.hpp"
#include "core/scratch.hpp"
#include "core/stability.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "tests/core/measured.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

constexpr double kNodeMass = 0.1, kSpringK = 10000.0;

// The notes' cube in the air: every spring at its rest length, no contact.
// With all 28 pairs joined at one k, K = k sum_pairs (e_a - e_b)(e_a - e_b)^T (x) n n^T,
// so u^T K u = k sum_pairs ((u_a - u_b).n_ab)^2 <= k sum_pairs |u_a - u_b|^2
// = k (8 |u|^2 - |sum u_a|^2) <= 8 k |u|^2, and the breathing mode u_a = r_a
// (corner minus centre) attains it: (u_a - u_b).n_ab = L_ab, sum L^2 = 48 s^2 =
// 8 sum |r_a|^2. Hence lambda_max(M^-1 K) = 8 k / m exactly: omega_max = sqrt(8 k / m).
TEST(Stability, CubeOmegaMaxIsAnalytic) {
  const ModelSpec spec = testing::notes_cube(0.1, 1.0);
  ASSERT_EQ(spec.springs.size(), 28u);
  for (const auto& s : spec.springs) ASSERT_EQ(s.k, kSpringK);
  for (const auto& m : spec.masses) ASSERT_EQ(m.mass, kNodeMass);
  const Model model = build_model(spec);
  const State state = initial_state(spec);
  const double analytic = std::sqrt(8.0 * kSpringK / kNodeMass);
  const double omega = max_natural_frequency(model, state);
  testing::report("cube omega_max (dense)", omega, "rad/s");
  testing::report("cube omega_max analytic sqrt(8k/m)", analytic, "rad/s");
  EXPECT_NEAR(omega, analytic, 1e-9 * analytic);
  EXPECT_NEAR(max_natural_frequency(model, state, ContactStiffness::in_contact, EigenMethod::lanczos), analytic,
              1e-9 * analytic);
}

// Contact adds K_G on z: by Weyl's inequality lambda_max(K + K_G P_z) lies in
// [lambda_max(K), lambda_max(K) + K_G], and for a single node on the ground it is K_G / m.
TEST(Stability, GroundStiffnessRaisesOmegaMaxWithinWeylBounds) {
  const ModelSpec spec = testing::notes_cube(0.1, 1.0);
  const Model model = build_model(spec);
  const State state = initial_state(spec);
  const double air = max_natural_frequency(model, state, ContactStiffness::in_contact);
  const double all = max_natural_frequency(model, state, ContactStiffness::all_nodes);
  const double kg = spec.ground.stiffness;
  testing::report("cube omega_max with K_G on every node", all, "rad/s");
  EXPECT_GT(all * all, air * air * (1.0 + 1e-9));
  EXPECT_LE(all * all, (air * air + kg / kNodeMass) * (1.0 + 1e-12));

  ModelSpec single;
  single.ground.enabled = true;
  MassSpec node;
  node.mass = 0.1;
  node.position = {0.0, 0.0, 0.0};
  single.masses = {node};
  const double w = max_natural_frequency(build_model(single), initial_state(single));
  EXPECT_NEAR(w, std::sqrt(kg / 0.1), 1e-9 * w);
}

TEST(Stability, AnchoredNodesAreRemoved) {
  // one 0.1 kg node on a k = 100 spring to an anchor: omega = sqrt(k / m) exactly
  ModelSpec spec = testing::two_masses(1.0, 0.1, 100.0, 0.1, 0.0);
  spec.masses[0].fixed = true;
  const double w = max_natural_frequency(build_model(spec), initial_state(spec));
  EXPECT_NEAR(w, std::sqrt(100.0 / 0.1), 1e-9 * w);
}

TEST(Stability, LanczosAgreesWithDenseOnALattice) {
  ModelSpec spec;
  LatticeParams lattice;
  lattice.cells = {5, 4, 3};
  add_lattice(spec, lattice);
  const Model model = build_model(spec);
  State state = initial_state(spec);
  for (std::size_t i = 0; i < state.size(); ++i) state.x[i] *= 1.0 + 0.01 * std::sin(3.0 * i);  // strain it
  const double dense = max_natural_frequency(model, state, ContactStiffness::in_contact, EigenMethod::dense);
  const double lanczos = max_natural_frequency(model, state, ContactStiffness::in_contact, EigenMethod::lanczos);
  testing::report("lattice 5x4x3 omega_max dense", dense, "rad/s");
  testing::report("lattice 5x4x3 omega_max lanczos relative difference", std::abs(lanczos - dense) / dense);
  EXPECT_NEAR(lanczos, dense, 1e-8 * dense);
}

TEST(Stability, LimitPerIntegrator) {
  EXPECT_DOUBLE_EQ(stability_limit(Integrator::symplectic_euler, 1000.0), 2e-3);
  EXPECT_DOUBLE_EQ(stability_limit(Integrator::verlet, 1000.0), 2e-3);
  EXPECT_DOUBLE_EQ(stability_limit(Integrator::rk4, 1000.0), 2.785e-3);
  EXPECT_EQ(stability_limit(Integrator::explicit_euler, 1000.0), 0.0);
  EXPECT_EQ(stability_limit(Integrator::implicit_euler, 1000.0), std::numeric_limits<double>::infinity());
}

// ---------------------------------------------------------------- measured limits

// The smooth scene: the cube in the air, no gravity, no ground, every node given
// a small pseudo-random velocity so that every mode (the fastest included) is
// excited; amplitudes of micrometres keep it linear.
ModelSpec vibrating_cube(Integrator integrator, double dt) {
  ModelSpec spec;
  spec.sim.gravity = {0.0, 0.0, 0.0};
  spec.sim.integrator = integrator;
  spec.sim.dt = dt;
  CubeParams cube;
  cube.center = {0.0, 0.0, 1.0};
  add_cube(spec, cube);
  std::uint64_t seed = 12345;
  for (auto& m : spec.masses)
    for (double& v : m.velocity) {
      seed = seed * 6364136223846793005ull + 1442695040888963407ull;
      v = 1e-3 * (static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5);
    }
  return spec;
}

// The criterion: a dt is unstable when the energy exceeds 1000 E(0) within 5000
// steps. A stable linear oscillation at h = omega dt < 2 under symplectic Euler
// keeps its energy within (1 + h/2) / (1 - h/2) of the start, below 1000 up to
// h = 1.996; above the limit the fastest mode grows by a factor > 1.2 per step
// from h = 2.01.
bool energy_blows_up(Integrator integrator, double dt) {
  const ModelSpec spec = vibrating_cube(integrator, dt);
  const Model model = build_model(spec);
  State state = initial_state(spec);
  StepScratch scratch = make_scratch(model);
  const double e0 = energy_terms(model, state).total();
  for (int k = 0; k < 5000; ++k) {
    step(model, state, scratch, false);
    const double e = energy_terms(model, state).total();
    if (!(e < 1000.0 * e0)) return true;
  }
  return false;
}

double critical_dt(Integrator integrator, double guess) {
  double stable = 0.5 * guess, unstable = 2.0 * guess;
  EXPECT_FALSE(energy_blows_up(integrator, stable));
  EXPECT_TRUE(energy_blows_up(integrator, unstable));
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (stable + unstable);
    (energy_blows_up(integrator, mid) ? unstable : stable) = mid;
  }
  return 0.5 * (stable + unstable);
}

TEST(Stability, MeasuredCriticalDtMatchesTwoOverOmegaMax) {
  const ModelSpec spec = vibrating_cube(Integrator::symplectic_euler, 1e-4);
  const double omega = max_natural_frequency(build_model(spec), initial_state(spec));
  for (Integrator integrator : {Integrator::symplectic_euler, Integrator::verlet}) {
    const double limit = stability_limit(integrator, omega);
    const double measured = critical_dt(integrator, limit);
    testing::report(std::string(integrator_name(integrator)) + " measured critical dt / (2 / omega_max)",
                    measured / limit);
    EXPECT_NEAR(measured, limit, 0.1 * limit) << integrator_name(integrator);
  }
  // RK4: the stated limit 2.785 / omega is safe; undamped springs reach 2 sqrt 2 / omega
  const double measured = critical_dt(Integrator::rk4, 2.785 / omega);
  testing::report("rk4 measured critical dt * omega_max", measured * omega);
  EXPECT_GT(measured, stability_limit(Integrator::rk4, omega));
  EXPECT_NEAR(measured * omega, 2.0 * std::numbers::sqrt2, 0.1 * 2.0 * std::numbers::sqrt2);
}

// ---------------------------------------------------------------- backward Euler

struct EnergyHistory {
  bool ok = true;
  double e0 = 0.0, e_end = 0.0;
  double largest_rise = 0.0;  // largest step-to-step increase of E, relative to E(0)
};

EnergyHistory implicit_history(ModelSpec spec, double dt, double duration) {
  spec.sim.integrator = Integrator::implicit_euler;
  spec.sim.dt = dt;
  const Model model = build_model(spec);
  State state = initial_state(spec);
  StepScratch scratch = make_scratch(model);
  EnergyHistory h;
  h.e0 = energy_terms(model, state).total();
  double previous = h.e0;
  const auto steps = static_cast<int>(std::llround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    step(model, state, scratch, false);
    const double e = energy_terms(model, state).total();
    if (!std::isfinite(e)) {
      h.ok = false;
      return h;
    }
    h.largest_rise = std::max(h.largest_rise, (e - previous) / std::abs(h.e0));
    previous = e;
  }
  h.e_end = previous;
  return h;
}

TEST(ImplicitEuler, BoundedAndDissipatingAtTenTimesTheExplicitLimit) {
  const ModelSpec spec = vibrating_cube(Integrator::implicit_euler, 1e-4);
  const double omega = max_natural_frequency(build_model(spec), initial_state(spec));
  const double dt = 10.0 * stability_limit(Integrator::symplectic_euler, omega);
  EXPECT_TRUE(energy_blows_up(Integrator::symplectic_euler, dt));  // the explicit schemes cannot
  const EnergyHistory h = implicit_history(spec, dt, 2.0);
  ASSERT_TRUE(h.ok);
  testing::report("implicit_euler vibrating cube at 10x 2/omega_max, 2 s: E(end)/E(0)", h.e_end / h.e0);
  testing::report("implicit_euler vibrating cube: largest step-to-step rise of E / E(0)", h.largest_rise);
  EXPECT_LE(h.largest_rise, 1e-9);  // never grows (beyond roundoff)
  EXPECT_LT(h.e_end, 0.5 * h.e0);    // and visibly damps
}

TEST(ImplicitEuler, DroppedCubeOnTheGroundStaysBoundedAtTenTimesTheLimit) {
  // frictionless, so only the integrator can remove energy
  ModelSpec spec = testing::notes_cube(0.05, 2.0);
  spec.ground.mu_s = spec.ground.mu_k = 0.0;
  const double omega =
      max_natural_frequency(build_model(spec), initial_state(spec), ContactStiffness::all_nodes);
  const double dt = 10.0 * stability_limit(Integrator::symplectic_euler, omega);
  const EnergyHistory h = implicit_history(spec, dt, 2.0);
  ASSERT_TRUE(h.ok);
  testing::report("implicit_euler dropped cube at dt = " + std::to_string(dt) + " s: E(end) - E(0) [J]",
                  h.e_end - h.e0);
  testing::report("implicit_euler dropped cube: largest step-to-step rise of E / |E(0)|", h.largest_rise);
  EXPECT_LE(h.largest_rise, 1e-9);
  EXPECT_LT(h.e_end, h.e0);
}

// ---------------------------------------------------------------- damping per second

TEST(Damping, PerSecondHeldAcrossDt) {
  const double d = 0.999, dt_ref = 1e-4;
  EXPECT_DOUBLE_EQ(damping_for_dt(d, dt_ref, dt_ref), d);
  for (double dt : {1e-5, 5e-5, 2e-4, 1e-3}) {
    // the factor over one second is the same
    const double per_second = std::pow(damping_for_dt(d, dt_ref, dt), 1.0 / dt);
    EXPECT_NEAR(per_second, std::pow(d, 1.0 / dt_ref), 1e-10) << dt;
  }
  EXPECT_NEAR(std::pow(damping_per_step(0.5, 1e-3), 1000.0), 0.5, 1e-12);
}

}  // namespace
}  // namespace springbok
