// Robots with every feature of the model, one set at a time: the pinned-hash
// test runs each under every integrator, the lane tests step several robots of
// one set side by side.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "core/model_spec.hpp"
#include "core/primitives.hpp"

namespace springbok::testing {

// A small lattice pressed into the ground, breathing, damped, with friction;
// `seed` varies every spring's k, b and c and (odd seeds) the initial
// velocities, so that a moving robot slides and one at rest meets the static cone.
inline ModelSpec robot(std::uint64_t seed, double duration = 0.3) {
  ModelSpec spec;
  spec.sim.dt = 1e-4;
  spec.sim.duration = duration;
  spec.sim.omega = 6.0;
  spec.sim.damping = 0.999;
  spec.ground.enabled = true;
  LatticeParams lattice;
  lattice.cells = {3, 2, 2};
  lattice.center = {0.0, 0.0, 0.0999};
  add_lattice(spec, lattice);
  std::uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  const auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (SpringSpec& s : spec.springs) {
    s.k = uniform(5000.0, 15000.0);
    s.amplitude = uniform(0.0, 0.15);
    s.phase = uniform(0.0, 6.28);
  }
  if (seed % 2 == 1)
    for (MassSpec& m : spec.masses) m.velocity = {uniform(-0.3, 0.3), uniform(-0.3, 0.3), 0.0};
  return spec;
}

// One change from "all on"; `lane` lets robots stepped side by side differ.
struct FeatureSet {
  std::string name;
  std::function<void(ModelSpec&, int lane)> change;
};

inline void PrintTo(const FeatureSet& f, std::ostream* os) { *os << f.name; }

inline std::vector<FeatureSet> feature_sets() {
  return {
      {"all_on", [](ModelSpec&, int) {}},
      {"cables",
       [](ModelSpec& s, int lane) {
         for (std::size_t i = static_cast<std::size_t>(lane % 3); i < s.springs.size(); i += 3)
           s.springs[i].cable = true;
       }},
      {"anchors_and_locked_axes",
       [](ModelSpec& s, int lane) {
         s.masses[static_cast<std::size_t>(lane % 4)].fixed = true;
         s.masses[5].locked_axes = {lane % 2 == 0, lane % 2 == 1, false};
         s.masses[7].mass = 0.1 + 0.05 * lane;
       }},
      {"reaction_normal", [](ModelSpec& s, int) { s.ground.normal = FrictionNormal::reaction; }},
      {"ground_without_friction", [](ModelSpec& s, int) { s.ground.mu_s = s.ground.mu_k = 0.0; }},
      {"free_flight",
       [](ModelSpec& s, int) {
         s.ground.enabled = false;
         s.sim.gravity = {0.0, 0.0, 0.0};
       }},
      {"no_damping_no_breathing",
       [](ModelSpec& s, int) {
         s.sim.damping = 1.0;
         for (SpringSpec& sp : s.springs) sp.amplitude = 0.0;
       }},
      {"breathing_ramp", [](ModelSpec& s, int) { s.sim.breathing_ramp = 0.1; }},
      {"drag", [](ModelSpec& s, int) { s.sim.drag = 0.5; }},
      {"dashpots",
       [](ModelSpec& s, int lane) {
         for (std::size_t i = 0; i < s.springs.size(); ++i) s.springs[i].dashpot = 0.5 + 0.25 * ((i + lane) % 5);
       }},
  };
}

}  // namespace springbok::testing
