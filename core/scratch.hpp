// Buffers a step works in. Allocated once per model; never part of a snapshot.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace springbok {

struct Model;
struct ImplicitEulerWorkspace;

struct StepScratch {
  // per spring slot (the spring pass's order, core/spring_order.hpp): force on
  // endpoint a (endpoint b gets the opposite) [N] (n_springs)
  std::vector<double> spring_fx, spring_fy, spring_fz;

  // per mass: total force at the start of the step, without friction [N] (n_masses)
  std::vector<double> fx, fy, fz;
  // per mass: friction normal load at the start of the step, 0 when not pressed
  // into the ground [N] (n_masses)
  std::vector<double> normal;
  // per mass: 1 where the horizontal velocity was exactly zero at the start of
  // the step (a node that static friction may hold) (n_masses)
  std::vector<std::uint8_t> at_rest;
  // per mass: horizontal position at the start of the step, kept when friction
  // acts and the integrator moves nodes before the impulses [m] (n_masses)
  std::vector<double> start_x, start_y;
  // per mass: kinetic energy removed by this step's friction and damping [J] (n_masses)
  std::vector<double> dissipated;

  // integrator stages (n_masses each): positions, velocities, forces, sums
  std::vector<double> px, py, pz, qx, qy, qz;
  std::vector<double> gx, gy, gz;
  std::vector<double> sx, sy, sz, svx, svy, svz;

  // Verlet keeps the end-of-step forces for the next step when nothing changed
  // them afterwards (no impulse, no velocity-dependent force).
  bool forces_valid = false;
  double forces_time = 0.0;

  // implicit Euler's matrices and factorisation; null for the other integrators
  std::shared_ptr<ImplicitEulerWorkspace> implicit;

  // divergence bounds (set by the run) and the verdict of a step that checked
  // them itself: a step that leaves `checked` false is checked by the run
  double bound_x = 0.0, bound_y = 0.0, bound_z = 0.0;  // centre [m]
  double bound_radius2 = 1e300;                        // [m^2]
  double bound_speed2 = 1e300;                         // [m^2/s^2]
  bool checked = false;
  bool sane = true;

  // OpenMP threads for the loops over springs and masses; 1 runs them as plain
  // loops (decided once per run from the model's size).
  int threads = 1;
};

StepScratch make_scratch(const Model& model);

}  // namespace springbok
