// Cables carry no compression; anchored nodes never move; locked axes stay put.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/forces.hpp"
#include "core/step.hpp"
#include "tests/core/integrators.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

// Keeps the smallest tension any spring had and the extreme coordinates of one node.
class Watch final : public FrameObserver {
 public:
  explicit Watch(std::size_t node) : node_(node) {}
  double min_tension = 0.0, max_tension = 0.0;
  std::vector<double> xs, ys, zs;
  void on_frame(const Model& m, const State& s, const LedgerSample&) override {
    std::vector<double> t(m.n_springs);
    spring_tensions(m, s.t, s.x.data(), s.y.data(), s.z.data(), t.data());
    for (double v : t) {
      min_tension = std::min(min_tension, v);
      max_tension = std::max(max_tension, v);
    }
    xs.push_back(s.x[node_]);
    ys.push_back(s.y[node_]);
    zs.push_back(s.z[node_]);
  }

 private:
  std::size_t node_;
};

RunOptions every_step(Watch& w) {
  RunOptions o;
  o.observer = &w;
  o.frame_every = 1;
  return o;
}

TEST(Cable, PushedTogetherItCarriesNoForce) {
  // two masses on a cable flying towards each other: slack cables exert nothing,
  // so they pass through with unchanged velocities
  ModelSpec spec = testing::two_masses(0.1, 0.1, 1000.0, 0.1, 0.0);
  spec.springs[0].cable = true;
  spec.masses[0].velocity = {0.5, 0.0, 0.0};
  spec.masses[1].velocity = {-0.5, 0.0, 0.0};
  spec.sim.duration = 0.1;  // they cross at t = 0.1 s
  Watch watch(0);
  const auto run = testing::simulate(spec, every_step(watch));
  EXPECT_EQ(watch.min_tension, 0.0);
  EXPECT_EQ(watch.max_tension, 0.0);
  EXPECT_EQ(run.state.vx[0], 0.5);
  EXPECT_EQ(run.state.vx[1], -0.5);
}

TEST(Cable, StretchedItPullsLikeASpring) {
  ModelSpec spec = testing::two_masses(0.1, 0.1, 1000.0, 0.1, 0.01);
  spec.springs[0].cable = true;
  spec.sim.duration = 0.2;
  Watch watch(0);
  testing::simulate(spec, every_step(watch));
  EXPECT_NEAR(watch.max_tension, 1000.0 * 0.01, 1e-4 * 10.0);  // symplectic Euler amplitude error
  EXPECT_EQ(watch.min_tension, 0.0);  // it goes slack when the masses overshoot, never pushes
}

class Anchored : public ::testing::TestWithParam<Integrator> {};

TEST_P(Anchored, NodeNeverMovesAndLockedAxisStays) {
  // a breathing lattice hanging from node 0; node 1 may move in y and z only
  ModelSpec spec;
  spec.sim.duration = 0.5;
  spec.sim.dt = 1e-5;         // explicit Euler is unstable at the usual 1e-4 without damping
  spec.sim.damping = 0.9999;
  spec.sim.integrator = GetParam();
  spec.ground.enabled = true;
  LatticeParams lattice;
  lattice.cells = {2, 1, 1};
  lattice.center = {0.0, 0.0, 0.3};
  lattice.material.amplitude = 0.1;
  add_lattice(spec, lattice);
  spec.masses[0].fixed = true;
  spec.masses[0].velocity = {1.0, 1.0, 1.0};  // ignored: anchored nodes are at rest
  spec.masses[1].locked_axes = {true, false, false};
  const Vec3 anchor = spec.masses[0].position;
  const double locked_x = spec.masses[1].position[0];
  Watch anchor_watch(0), locked_watch(1);
  auto run = testing::simulate(spec, every_step(anchor_watch));
  for (std::size_t f = 0; f < anchor_watch.xs.size(); ++f) {
    ASSERT_EQ(anchor_watch.xs[f], anchor[0]);
    ASSERT_EQ(anchor_watch.ys[f], anchor[1]);
    ASSERT_EQ(anchor_watch.zs[f], anchor[2]);
  }
  run = testing::simulate(spec, every_step(locked_watch));
  double moved = 0.0;
  for (std::size_t f = 0; f < locked_watch.xs.size(); ++f) {
    ASSERT_EQ(locked_watch.xs[f], locked_x);
    moved = std::max(moved, std::abs(locked_watch.zs[f] - spec.masses[1].position[2]));
  }
  EXPECT_GT(moved, 1e-3);  // the locked node still swings in the other axes
}

INSTANTIATE_TEST_SUITE_P(Integrators, Anchored,
                         ::testing::ValuesIn(testing::kAllIntegrators), testing::integrator_case_name);

}  // namespace
}  // namespace springbok
