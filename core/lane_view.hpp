// W robots of one shape as the step sees them: the shape (masses, spring ends,
// slot order, spring lists, settings) once, and each robot's parameters and
// state side by side, element (i, r) of robot r at [i W + r] of every
// per-mass and per-slot array, so that one register holds mass (or slot) i of
// all W robots. One model is the view of width 1 on its own arrays; robots
// stepped together build a wider one (core/lane_group.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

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

  // Set when the robots' spring orders cannot be merged into the shape's
  // lists at some masses (core/lane_group.hpp): each lane then sums those
  // masses' springs in its own robot's order. Mass i adds entries
  // [own_start[i], own_split[i]) and subtracts [own_split[i], own_start[i + 1]);
  // a mass without entries takes the shape's list. Entry j reads rows
  // [own_row_start[j], own_row_start[j + 1]): row q is slot own_row[q], for
  // the lanes whose bits are set in own_lanes[q] (the first row: every lane
  // the later ones leave).
  const std::int32_t *own_start = nullptr, *own_split = nullptr;
  const std::int32_t *own_row_start = nullptr, *own_row = nullptr;
  const std::uint8_t* own_lanes = nullptr;
};

// The model alone: width 1, its own arrays.
LaneView lanes_of(const Model& model);

// Elements of each per-mass array of the view: n_masses W.
std::size_t mass_elements(const LaneView& view);

}  // namespace springbok
