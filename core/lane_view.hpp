// W robots of one shape as the step sees them: the shape (masses, spring ends,
// slot order, spring lists, settings) once, and each robot's parameters and
// state side by side, element (i, r) of robot r at [i W + r] of every
// per-mass and per-slot array, so that one register holds mass (or slot) i of
// all W robots. One model is the view of width 1 on its own arrays; robots
// stepped together build a wider one (core/lane_group.hpp).
#pragma once

#include <cstddef>

#include "core/spring_attributes.hpp"

namespace springbok {

struct Model;

struct LaneView {
  // The shared shape and settings: slot ends, spring runs, CSR lists, sim,
  // ground, features. Its own per-mass and per-slot parameters are those of
  // the view only when width is 1.
  const Model* shape = nullptr;
  std::size_t width = 1;  // W, robots side by side: 1, 2, 4 or 8

  // per robot, side by side: masses (n_masses W)
  const double *mass = nullptr, *inv_mass = nullptr;
  const double *free_x = nullptr, *free_y = nullptr, *free_z = nullptr;
  // per robot, side by side: slots (n_springs W)
  SpringParameters<const double*> slot;
};

// The model alone: width 1, its own arrays.
LaneView lanes_of(const Model& model);

// Elements of each per-mass array of the view: n_masses W.
std::size_t mass_elements(const LaneView& view);

}  // namespace springbok
