// Small models the physics tests share.
#pragma once

#include <array>
#include <cstddef>

#include "core/model.hpp"
#include "core/model_spec.hpp"
#include "core/primitives.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"

namespace springbok::testing {

// Two masses on one spring along x, no gravity, no ground; stretched by `stretch`.
inline ModelSpec two_masses(double m1, double m2, double k, double rest, double stretch) {
  ModelSpec spec;
  spec.sim.gravity = {0.0, 0.0, 0.0};
  MassSpec a, b;
  a.mass = m1;
  b.mass = m2;
  a.position = {0.0, 0.0, 1.0};
  b.position = {rest + stretch, 0.0, 1.0};
  spec.masses = {a, b};
  SpringSpec s;
  s.a = 0;
  s.b = 1;
  s.k = k;
  s.rest = rest;
  spec.springs = {s};
  return spec;
}

// The notes' cube: 0.1 m, 0.8 kg, k = 10,000, its bottom face at height `bottom`,
// on the notes' ground (K_G = 1e5, mu_s = 1, mu_k = 0.8).
inline ModelSpec notes_cube(double bottom, double duration, double dt = 1e-4) {
  ModelSpec spec;
  spec.sim.dt = dt;
  spec.sim.duration = duration;
  spec.ground.enabled = true;
  CubeParams cube;
  cube.center = {0.0, 0.0, bottom + 0.05};
  add_cube(spec, cube);
  return spec;
}

// A lattice whose bottom face sits 0.1 mm into the ground (`height`: its
// centre), moving at `velocity`, damped, breathing (b = 0.1, spring s at phase
// 0.01 s): contact, friction and every spring region from the first step.
inline ModelSpec pressed_lattice(std::array<int, 3> cells, double height, Vec3 velocity, double duration) {
  ModelSpec spec;
  spec.sim.duration = duration;
  spec.sim.damping = 0.999;
  spec.ground.enabled = true;
  LatticeParams l;
  l.cells = cells;
  l.center = {0.0, 0.0, height};
  l.velocity = velocity;
  l.material.amplitude = 0.1;
  add_lattice(spec, l);
  for (std::size_t s = 0; s < spec.springs.size(); ++s) spec.springs[s].phase = 0.01 * static_cast<double>(s);
  return spec;
}

struct Simulated {
  Model model;
  State state;
  RunResult result;
};

inline Simulated simulate(const ModelSpec& spec, RunOptions options = {}) {
  Simulated s{build_model(spec), initial_state(spec), {}};
  s.result = run(s.model, s.state, options);
  return s;
}

}  // namespace springbok::testing
