// A written scene reads back to the same spec, bit for bit.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "core/primitives.hpp"
#include "core/scene.hpp"
#include "core/scene_writer.hpp"

namespace springbok {
namespace {

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

void expect_identical(const ModelSpec& a, const ModelSpec& b) {
  EXPECT_TRUE(same_bits(a.sim.dt, b.sim.dt));
  EXPECT_TRUE(same_bits(a.sim.duration, b.sim.duration));
  EXPECT_EQ(a.sim.integrator, b.sim.integrator);
  EXPECT_TRUE(same_bits(a.sim.gravity, b.sim.gravity));
  EXPECT_TRUE(same_bits(a.sim.damping, b.sim.damping));
  EXPECT_TRUE(same_bits(a.sim.drag, b.sim.drag));
  EXPECT_TRUE(same_bits(a.sim.omega, b.sim.omega));
  EXPECT_TRUE(same_bits(a.sim.breathing_ramp, b.sim.breathing_ramp));
  EXPECT_EQ(a.ground.enabled, b.ground.enabled);
  if (a.ground.enabled) {
    EXPECT_TRUE(same_bits(a.ground.stiffness, b.ground.stiffness));
    EXPECT_TRUE(same_bits(a.ground.mu_s, b.ground.mu_s));
    EXPECT_TRUE(same_bits(a.ground.mu_k, b.ground.mu_k));
    EXPECT_EQ(a.ground.normal, b.ground.normal);
  }
  ASSERT_EQ(a.masses.size(), b.masses.size());
  for (std::size_t i = 0; i < a.masses.size(); ++i) {
    EXPECT_TRUE(same_bits(a.masses[i].mass, b.masses[i].mass)) << "mass " << i;
    EXPECT_TRUE(same_bits(a.masses[i].position, b.masses[i].position)) << "mass " << i;
    EXPECT_TRUE(same_bits(a.masses[i].velocity, b.masses[i].velocity)) << "mass " << i;
    EXPECT_EQ(a.masses[i].fixed, b.masses[i].fixed);
    EXPECT_EQ(a.masses[i].locked_axes, b.masses[i].locked_axes);
  }
  ASSERT_EQ(a.springs.size(), b.springs.size());
  for (std::size_t s = 0; s < a.springs.size(); ++s) {
    EXPECT_EQ(a.springs[s].a, b.springs[s].a);
    EXPECT_EQ(a.springs[s].b, b.springs[s].b);
    // every field of core/spring_attributes.hpp, a new one included
#define SPRINGBOK_COMPARE_FIELD(type, member, key, fallback, bound, material, need, what) \
  EXPECT_TRUE(same_bits(a.springs[s].member, b.springs[s].member)) << "spring " << s << ": " #member;
    SPRINGBOK_SPRING_FIELDS(SPRINGBOK_COMPARE_FIELD)
#undef SPRINGBOK_COMPARE_FIELD
  }
}

TEST(SceneWriter, EveryExampleSceneRoundTrips) {
  namespace fs = std::filesystem;
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SPRINGBOK_SOURCE_DIR) / "scenes")) {
    if (entry.path().extension() != ".toml") continue;
    ++scenes;
    std::ifstream in(entry.path());
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    const Scene original = parse_scene(text, entry.path().string());
    const std::string written = write_scene(original.spec, "copy", "written \"back\"\n");
    const Scene back = parse_scene(written, "written");
    SCOPED_TRACE(entry.path().string());
    expect_identical(original.spec, back.spec);
  }
  EXPECT_GE(scenes, 7);
}

TEST(SceneWriter, AwkwardValuesRoundTrip) {
  ModelSpec spec;
  spec.sim.dt = 1.0 / 3.0e4;
  spec.sim.duration = 2.0;  // integral: must still be written as a float
  spec.sim.integrator = Integrator::rk4;
  spec.sim.breathing_ramp = 0.1;
  spec.ground.enabled = true;
  spec.ground.normal = FrictionNormal::reaction;
  CubeParams cube;
  cube.material = {12345.678901234567, 0.123456789, 3.0e-17};
  add_cube(spec, cube);
  spec.masses[0].fixed = true;
  spec.masses[1].locked_axes = {true, false, true};
  spec.masses[2].velocity = {1e-300, -0.1, 7.0};
  spec.springs[3].cable = true;
  const Scene back = parse_scene(write_scene(spec, "awkward", "values"), "written");
  expect_identical(spec, back.spec);
}

}  // namespace
}  // namespace springbok
