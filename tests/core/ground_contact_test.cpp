// Ground contact: penalty depth at rest, Coulomb friction stopping a slide at
// the rigid-block distance, and a symmetric breathing cube that must not walk.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/scene.hpp"
#include "core/step.hpp"
#include "tests/core/integrators.hpp"
#include "tests/core/measured.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

constexpr double g = 9.81, cube_mass = 0.8, ground_k = 1e5;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The notes' cube, settled onto the ground with heavy damping.
testing::Simulated settled_cube(Integrator integrator = Integrator::symplectic_euler) {
  ModelSpec spec = testing::notes_cube(0.0, 1.5);
  spec.sim.damping = 0.995;
  spec.sim.integrator = integrator;
  return testing::simulate(spec);
}

class Settled : public ::testing::TestWithParam<Integrator> {};

TEST_P(Settled, BottomNodesSinkByWeightOverFourGroundStiffnesses) {
  const auto run = settled_cube(GetParam());
  ASSERT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  const double expected = cube_mass * g / (4.0 * ground_k);
  int bottom = 0;
  for (std::size_t i = 0; i < run.model.n_masses; ++i) {
    if (run.state.z[i] > 0.05) continue;
    ++bottom;
    if (bottom == 1)
      testing::report(std::string(integrator_name(GetParam())) + " penetration / (m g / 4 K_G)",
                      -run.state.z[i] / expected);
    EXPECT_NEAR(-run.state.z[i], expected, 0.01 * expected) << "mass " << i;
  }
  EXPECT_EQ(bottom, 4);
}

INSTANTIATE_TEST_SUITE_P(Integrators, Settled,
                         ::testing::Values(Integrator::symplectic_euler, Integrator::verlet,
                                           Integrator::rk4),
                         testing::integrator_case_name);

// Records the centre of mass's x at every frame.
class ComTrack final : public FrameObserver {
 public:
  std::vector<double> x;
  void on_frame(const Model& m, const State& s, const LedgerSample&) override {
    x.push_back(center_of_mass(m, s)[0]);
  }
};

// Slides the settled cube at v0 along x with no damping for 2 s and returns how
// far its centre of mass went. The rigid block would stop at v0/(mu_k g) = 0.13 s;
// over the last second the centre may only rock in place (the cube keeps
// vibrating: nothing damps it), not travel.
double slide_distance(FrictionNormal normal, double v0) {
  auto settled = settled_cube();
  ModelSpec spec = testing::notes_cube(0.0, 2.0);
  spec.ground.normal = normal;
  // the springs keep the rest lengths of the undeformed cube, set by add_cube
  for (std::size_t i = 0; i < spec.masses.size(); ++i) {
    spec.masses[i].position = {settled.state.x[i], settled.state.y[i], settled.state.z[i]};
    spec.masses[i].velocity = {v0, 0.0, settled.state.vz[i]};
  }
  ComTrack track;
  RunOptions options;
  options.observer = &track;
  options.frame_every = 100;
  auto run = testing::simulate(spec, options);
  EXPECT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  const auto last_second = track.x.begin() + static_cast<long>(track.x.size() / 2);
  const auto [lo, hi] = std::minmax_element(last_second, track.x.end());
  EXPECT_LT(*hi - *lo, 1e-3) << "the cube is still sliding";
  return run.result.displacement;
}

TEST(Friction, SlidingCubeStopsAtTheRigidBlockDistance) {
  const double v0 = 1.0, mu_k = 0.8;
  const double rigid = v0 * v0 / (2.0 * mu_k * g);
  const double d = slide_distance(FrictionNormal::applied, v0);
  testing::report("slide distance / rigid-block distance (applied normal)", d / rigid);
  EXPECT_NEAR(d, rigid, 0.05 * rigid);
}

TEST(Friction, ReactionNormalGivesTheSameSlideForARigidishCube) {
  const double v0 = 1.0, mu_k = 0.8;
  const double rigid = v0 * v0 / (2.0 * mu_k * g);
  const double d = slide_distance(FrictionNormal::reaction, v0);
  testing::report("slide distance / rigid-block distance (reaction normal)", d / rigid);
  EXPECT_NEAR(d, rigid, 0.05 * rigid);
}

TEST(Friction, RestingCubeStaysPut) {
  const auto run = settled_cube();
  ModelSpec spec = testing::notes_cube(0.0, 2.0);
  for (std::size_t i = 0; i < spec.masses.size(); ++i)
    spec.masses[i].position = {run.state.x[i], run.state.y[i], run.state.z[i]};
  const auto rest = testing::simulate(spec);
  EXPECT_LT(rest.result.displacement, 1e-12);
}

// One mass resting at its penalty depth, pulled sideways by gravity tilted
// along x: horizontal force m gx, normal load m g, no springs to blur either.
ModelSpec tilted_block(double gx, double duration, Integrator integrator) {
  ModelSpec spec;
  spec.sim.gravity = {gx, 0.0, -g};
  spec.sim.duration = duration;
  spec.sim.integrator = integrator;
  spec.ground.enabled = true;
  MassSpec block;
  block.mass = 0.1;
  block.position = {0.0, 0.0, -block.mass * g / ground_k};  // where the ground carries its weight
  spec.masses = {block};
  return spec;
}

TEST(Friction, ABlockHeldWithinTheStaticConeSlidesBeyondItAtTheKineticRate) {
  // the default coefficients: mu_s = 1 holds a pull of 0.9 m g that mu_k = 0.8
  // alone would not; a pull of 1.1 m g breaks loose and accelerates at
  // gx - mu_k g, as a rigid block does
  const double mu_s = 1.0, mu_k = 0.8, duration = 0.5;
  for (const Integrator integrator : testing::kAllIntegrators) {
    SCOPED_TRACE(integrator_name(integrator));
    const auto held = testing::simulate(tilted_block(0.9 * mu_s * g, duration, integrator));
    ASSERT_EQ(held.result.status, RunStatus::ok) << held.result.cause;
    EXPECT_EQ(held.state.x[0], 0.0);
    EXPECT_EQ(held.state.vx[0], 0.0);
    const double gx = 1.1 * mu_s * g, a = gx - mu_k * g;
    const auto slid = testing::simulate(tilted_block(gx, duration, integrator));
    ASSERT_EQ(slid.result.status, RunStatus::ok) << slid.result.cause;
    EXPECT_NEAR(slid.state.vx[0], a * duration, 2e-3 * a * duration);
    EXPECT_NEAR(slid.state.x[0], 0.5 * a * duration * duration, 2e-3 * 0.5 * a * duration * duration);
  }
}

ModelSpec breathing_cube(double duration, Integrator integrator) {
  ModelSpec spec = testing::notes_cube(0.0, duration);
  spec.sim.damping = 0.999;
  spec.sim.integrator = integrator;
  for (auto& s : spec.springs) {
    s.amplitude = 0.1;
    s.phase = 0.0;
  }
  return spec;
}

class SymmetricBreathing : public ::testing::TestWithParam<Integrator> {};

TEST_P(SymmetricBreathing, HasNoBiasToWalk) {
  // two breaths: the friction rule treats mirror nodes alike, so the centre of
  // mass stays put to rounding
  const auto run = testing::simulate(breathing_cube(2.0, GetParam()));
  ASSERT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  EXPECT_GT(run.result.energy.actuation, 0.0);
  testing::report(std::string(integrator_name(GetParam())) + " symmetric breathing, 2 s",
                  run.result.displacement, "m");
  EXPECT_LT(run.result.displacement, 1e-9);
}

TEST_P(SymmetricBreathing, JittersButDoesNotWalkOverTwentyBreaths) {
  // stick-slip amplifies the rounding-level asymmetry of mirror nodes (their
  // forces are summed in different orders) until the cube jitters by a few mm;
  // the walking cube covers a hundred times more in the same time
  const auto symmetric = testing::simulate(breathing_cube(20.0, GetParam()));
  const Scene walker = parse_scene(read_text(SPRINGBOK_SOURCE_DIR "/scenes/walking_cube.toml"),
                                   "walking_cube.toml");
  ModelSpec walking = walker.spec;
  walking.sim.duration = 20.0;
  walking.sim.integrator = GetParam();
  const auto walked = testing::simulate(walking);
  ASSERT_EQ(walked.result.status, RunStatus::ok) << walked.result.cause;
  testing::report(std::string(integrator_name(GetParam())) + " symmetric breathing, 20 s",
                  symmetric.result.displacement, "m");
  testing::report(std::string(integrator_name(GetParam())) + " walking cube, 20 s",
                  walked.result.displacement, "m");
  EXPECT_LT(symmetric.result.displacement, 0.01 * walked.result.displacement);
}

INSTANTIATE_TEST_SUITE_P(Integrators, SymmetricBreathing,
                         ::testing::Values(Integrator::symplectic_euler, Integrator::verlet,
                                           Integrator::rk4),
                         testing::integrator_case_name);

TEST(Friction, AsymmetricBreathingCubeDoesMove) {
  // the same cube with phases that differ across it: the friction rule lets it
  // push off, so the no-walk result above is not a frozen simulation
  ModelSpec spec = testing::notes_cube(0.0, 5.0);
  spec.sim.damping = 0.999;
  for (auto& s : spec.springs) {
    s.amplitude = 0.15;
    s.phase = spec.masses[s.a].position[0] + spec.masses[s.b].position[0] > 0.0 ? 0.0 : 2.0;
  }
  const auto run = testing::simulate(spec);
  ASSERT_EQ(run.result.status, RunStatus::ok) << run.result.cause;
  EXPECT_GT(run.result.displacement, 1e-3);
}

}  // namespace
}  // namespace springbok
