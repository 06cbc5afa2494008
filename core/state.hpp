// Everything that evolves during a run, and nothing else: this is what a
// snapshot or checkpoint stores. Scratch buffers live in StepScratch.
#pragma once

#include <cstddef>
#include <vector>

#include "core/model_spec.hpp"

namespace springbok {

struct Model;

struct State {
  double t = 0.0;                          // simulated time [s]
  std::vector<double> x, y, z;             // positions [m] (n_masses)
  std::vector<double> vx, vy, vz;          // velocities [m/s] (n_masses)

  std::size_t size() const { return x.size(); }
};

// Initial state of a spec: positions and velocities as given, anchored nodes and
// locked axes at rest.
State initial_state(const ModelSpec& spec);

// Centre of mass [m].
Vec3 center_of_mass(const Model& model, const State& state);

// Linear momentum [kg m/s].
Vec3 linear_momentum(const Model& model, const State& state);

}  // namespace springbok
