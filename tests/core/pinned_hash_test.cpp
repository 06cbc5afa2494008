// Pinned trajectories: every integrator on every feature set, hashed every few
// steps and compared with a constant fixed in this file (as Box2D's
// determinism test pins its hash). A build, a flag, a SIMD target or a thread
// count that moves one bit of one trajectory fails here by name.
#include <cstdint>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "core/model.hpp"
#include "core/primitives.hpp"
#include "core/simd_target.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "tests/core/feature_sets.hpp"
#include "tests/core/integrators.hpp"
#include "tests/core/test_models.hpp"

namespace springbok {
namespace {

// FNV-1a over the bytes of the time and of every position and velocity.
class TrajectoryHash : public FrameObserver {
 public:
  void on_frame(const Model&, const State& s, const LedgerSample&) override {
    mix(&s.t, 1);
    for (const auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz}) mix(v->data(), v->size());
  }
  std::uint64_t value() const { return hash_; }

 private:
  void mix(const double* v, std::size_t n) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(v);
    for (std::size_t i = 0; i < n * sizeof(double); ++i) hash_ = (hash_ ^ bytes[i]) * 1099511628211ull;
  }
  std::uint64_t hash_ = 1469598103934665603ull;
};

struct Scene {
  std::string name;
  ModelSpec spec;
  int threads = 1;
};

// The feature sets on a moving robot, "all on" on one at rest, the notes' cube
// (springs that do not pair), and a 10 x 10 x 10 lattice on two threads.
std::vector<Scene> scenes(Integrator integrator) {
  std::vector<Scene> out;
  for (const testing::FeatureSet& f : testing::feature_sets()) {
    ModelSpec spec = testing::robot(1, 0.05);
    f.change(spec, 0);
    out.push_back({f.name, spec});
  }
  out.push_back({"all_on_at_rest", testing::robot(2, 0.05)});
  ModelSpec cube;
  cube.sim.duration = 0.05;
  cube.sim.damping = 0.999;
  cube.ground.enabled = true;
  CubeParams c;
  c.center = {0.0, 0.0, 0.0499};
  c.velocity = {0.2, 0.1, 0.0};
  c.material.amplitude = 0.1;
  c.material.phase = 0.5;
  add_cube(cube, c);
  out.push_back({"notes_cube", cube});
  if (integrator != Integrator::implicit_euler) {
    out.push_back({"lattice_10_two_threads", testing::pressed_lattice({10, 10, 10}, 0.4999, {0.2, 0.0, 0.0}, 0.003), 2});
  }
  for (Scene& s : out) s.spec.sim.integrator = integrator;
  return out;
}

std::uint64_t trajectory_hash(const Scene& scene, SimdTarget target) {
  const Model model = build_model(scene.spec);
  State state = initial_state(scene.spec);
  TrajectoryHash hash;
  RunOptions o;
  o.track_energy = false;
  o.observer = &hash;
  o.frame_every = 10;
  o.threads = scene.threads;
  o.simd = target;
  if (scene.threads > 1) o.parallel_min_springs = 0;
  const RunResult r = run(model, state, o);
  EXPECT_EQ(r.status, RunStatus::ok) << r.cause;
  EXPECT_EQ(r.threads, scene.threads);
  EXPECT_EQ(r.simd, target);
  return hash.value();
}

struct Pinned {
  const char* integrator;
  const char* scene;
  std::uint64_t hash;
};

// clang-format off
constexpr Pinned kPinned[] = {
    {"explicit_euler", "all_on", 0x7d334378c502153cull},
    {"explicit_euler", "cables", 0xd3f6bb7934df26fbull},
    {"explicit_euler", "anchors_and_locked_axes", 0xee1cc74535b5a8eaull},
    {"explicit_euler", "reaction_normal", 0x41859f901ff1c642ull},
    {"explicit_euler", "ground_without_friction", 0x4cf7894355578abull},
    {"explicit_euler", "free_flight", 0x9870a049c03049d2ull},
    {"explicit_euler", "no_damping_no_breathing", 0xf8a181beb199a01bull},
    {"explicit_euler", "breathing_ramp", 0x3da8a293083b8c5aull},
    {"explicit_euler", "drag", 0x9328427e3d543397ull},
    {"explicit_euler", "dashpots", 0xc7ae73bc74efd1f6ull},
    {"explicit_euler", "all_on_at_rest", 0xe1740eb849484122ull},
    {"explicit_euler", "notes_cube", 0x6a844be982b6dff9ull},
    {"explicit_euler", "lattice_10_two_threads", 0x55d8a823b8fcec00ull},
    {"symplectic_euler", "all_on", 0x39f4d18a9b31fb1cull},
    {"symplectic_euler", "cables", 0x6073b7a35fa8625bull},
    {"symplectic_euler", "anchors_and_locked_axes", 0xc5ff3491be47096eull},
    {"symplectic_euler", "reaction_normal", 0x194a57816fd39208ull},
    {"symplectic_euler", "ground_without_friction", 0x225d7ce585906da0ull},
    {"symplectic_euler", "free_flight", 0xc68edb31ee939faull},
    {"symplectic_euler", "no_damping_no_breathing", 0xf321f449717089bfull},
    {"symplectic_euler", "breathing_ramp", 0xe1595740fd697cd2ull},
    {"symplectic_euler", "drag", 0xf05a7f19e71d0683ull},
    {"symplectic_euler", "dashpots", 0x48fe9f4fb9c5fd8full},
    {"symplectic_euler", "all_on_at_rest", 0xdbe0efe8fc64755eull},
    {"symplectic_euler", "notes_cube", 0x453c9ac773572b9cull},
    {"symplectic_euler", "lattice_10_two_threads", 0xb8ce91c9f0910436ull},
    {"verlet", "all_on", 0x45538e3c41730db6ull},
    {"verlet", "cables", 0xc19f0c90a9010f94ull},
    {"verlet", "anchors_and_locked_axes", 0x19b98cf6d31c53cull},
    {"verlet", "reaction_normal", 0xf9eb9378a36ab48full},
    {"verlet", "ground_without_friction", 0x45e71324402b31a6ull},
    {"verlet", "free_flight", 0xe3ab9b648752a77ull},
    {"verlet", "no_damping_no_breathing", 0xef5a93bd029acfbbull},
    {"verlet", "breathing_ramp", 0x878d10aaaea6dc2full},
    {"verlet", "drag", 0x889b60c05ce4735aull},
    {"verlet", "dashpots", 0x9901f8f8a560ef6cull},
    {"verlet", "all_on_at_rest", 0xb35546e2921ee335ull},
    {"verlet", "notes_cube", 0x5f086e026b666018ull},
    {"verlet", "lattice_10_two_threads", 0x84b21d4ae4c009f4ull},
    {"rk4", "all_on", 0x98a8561e75a45b4bull},
    {"rk4", "cables", 0x74166c606f09fe35ull},
    {"rk4", "anchors_and_locked_axes", 0x4733988bea90c569ull},
    {"rk4", "reaction_normal", 0xeda8280d6c82d9ebull},
    {"rk4", "ground_without_friction", 0xda390af0742bfef5ull},
    {"rk4", "free_flight", 0x4b225029a8583436ull},
    {"rk4", "no_damping_no_breathing", 0xd6c6e988159b0203ull},
    {"rk4", "breathing_ramp", 0x177275823158364full},
    {"rk4", "drag", 0xaa88b52b20600214ull},
    {"rk4", "dashpots", 0xddb6c513ed3121d2ull},
    {"rk4", "all_on_at_rest", 0xd55194133ffb0f20ull},
    {"rk4", "notes_cube", 0x1758585c8ca07e2dull},
    {"rk4", "lattice_10_two_threads", 0xd6443b46e62994e9ull},
    {"implicit_euler", "all_on", 0x91d7053870c5796full},
    {"implicit_euler", "cables", 0xc4e2472977f35e25ull},
    {"implicit_euler", "anchors_and_locked_axes", 0xab2ce3354529c795ull},
    {"implicit_euler", "reaction_normal", 0x6beacb4d6cc06e11ull},
    {"implicit_euler", "ground_without_friction", 0xebf647f5ab1ccc40ull},
    {"implicit_euler", "free_flight", 0xa16189c498d4a974ull},
    {"implicit_euler", "no_damping_no_breathing", 0x7d06c2e63dd38479ull},
    {"implicit_euler", "breathing_ramp", 0xc26823deb8bf9f9full},
    {"implicit_euler", "drag", 0x91f8e0a09552b736ull},
    {"implicit_euler", "dashpots", 0x365a96c0cbaa0722ull},
    {"implicit_euler", "all_on_at_rest", 0xf800bc5d53305702ull},
    {"implicit_euler", "notes_cube", 0x675858427dd5bbeull},
};
// clang-format on

std::uint64_t pinned(std::string_view integrator, std::string_view scene) {
  for (const Pinned& p : kPinned)
    if (p.integrator == integrator && p.scene == scene) return p.hash;
  return 0;
}

// (integrator, SIMD target): every target compiled in, each skipped, saying
// so, where this CPU cannot run it.
using Case = std::tuple<Integrator, SimdTarget>;

class PinnedHash : public ::testing::TestWithParam<Case> {};

TEST_P(PinnedHash, EveryFeatureSet) {
  const auto [integrator, target] = GetParam();
  if (!simd_target_available(target))
    GTEST_SKIP() << simd_target_name(target) << ": this CPU does not run it (it runs "
                 << available_simd_target_names() << ")";
  const std::string_view name = integrator_name(integrator);
  for (const Scene& scene : scenes(integrator)) {
    SCOPED_TRACE(scene.name);
    const std::uint64_t got = trajectory_hash(scene, target);
    EXPECT_EQ(got, pinned(name, scene.name))
        << "    {\"" << name << "\", \"" << scene.name << "\", 0x" << std::hex << got << "ull},";
  }
}

INSTANTIATE_TEST_SUITE_P(
    IntegratorsAndTargets, PinnedHash,
    ::testing::Combine(::testing::ValuesIn(testing::kAllIntegrators),
                       ::testing::ValuesIn(compiled_simd_targets())),
    [](const ::testing::TestParamInfo<Case>& info) {
      return std::string(integrator_name(std::get<0>(info.param))) + "_" +
             std::string(simd_target_name(std::get<1>(info.param)));
    });

}  // namespace
}  // namespace springbok
