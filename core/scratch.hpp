// Buffers a step works in. Allocated once per model (or per view of robots
// side by side, core/lane_view.hpp); never part of a snapshot. Per-mass and
// per-slot arrays hold every robot of the view side by side (n_masses W,
// n_springs W elements).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/ledger_blocks.hpp"

namespace springbok {

struct Model;
struct LaneView;
struct LaneKernels;
struct ImplicitEulerWorkspace;

struct StepScratch {
  // the SIMD target's kernels the step runs (core/lane_kernel.hpp)
  const LaneKernels* kernels = nullptr;

  // per spring slot (the spring pass's order, core/spring_order.hpp): force on
  // endpoint a (endpoint b gets the opposite) [N] (n_springs W)
  std::vector<double> spring_fx, spring_fy, spring_fz;

  // per mass: total force at the start of the step, without friction [N] (n_masses W)
  std::vector<double> fx, fy, fz;
  // per mass: friction normal load at the start of the step, 0 when not pressed
  // into the ground [N] (n_masses W)
  std::vector<double> normal;
  // per mass: 1 where the horizontal velocity was exactly zero at the start of
  // the step (a node that static friction may hold), else 0 (n_masses W)
  std::vector<double> at_rest;
  // per mass: horizontal position at the start of the step, kept when friction
  // acts and the integrator moves nodes before the impulses [m] (n_masses W)
  std::vector<double> start_x, start_y;
  // per mass: kinetic energy removed by this step's friction and damping [J] (n_masses W)
  std::vector<double> dissipated;

  // The energy ledger's sums of a state, block by block (core/ledger_blocks.hpp),
  // left by a force evaluation with the ledger on (width 1; allocated with the
  // ledger on): the springs' terms of the state at spring_ledger_time, the
  // masses' of the state at mass_ledger_time.
  LedgerBlocks ledger_blocks;
  std::vector<double> ledger_springs;  // kSpringTerms per spring block
  std::vector<double> ledger_masses;   // kMassTerms per mass block
  double spring_ledger_time = -1.0, mass_ledger_time = -1.0;  // [s]; < 0: none

  // integrator stages (n_masses W each): positions, velocities, forces, sums
  std::vector<double> px, py, pz, qx, qy, qz;
  std::vector<double> gx, gy, gz;
  std::vector<double> sx, sy, sz, svx, svy, svz;

  // Verlet keeps the end-of-step forces for the next step when nothing changed
  // them afterwards (no impulse, no velocity-dependent force).
  bool forces_valid = false;
  double forces_time = 0.0;

  // implicit Euler's matrices and factorisation; null for the other integrators
  std::shared_ptr<ImplicitEulerWorkspace> implicit;

  // divergence bounds of each robot (set by the run) and the verdict of a step
  // that checked them itself: a step that leaves `checked` false is checked by
  // the run
  std::array<double, 8> bound_x{}, bound_y{}, bound_z{};  // centre [m]
  std::array<double, 8> bound_radius2{}, bound_speed2{};  // [m^2], [m^2/s^2]
  bool checked = false;
  unsigned insane_lanes = 0;  // bit r: robot r left its bounds (or went NaN)

  // OpenMP threads for the loops over springs and masses of a view of width 1;
  // 1 runs them as plain loops (core/thread_choice.hpp decides).
  int threads = 1;
};

struct ScratchOptions {
  bool ledger = false;  // allocate the energy ledger's terms
};

// Scratch for the model alone on the default SIMD target.
StepScratch make_scratch(const Model& model, const ScratchOptions& options = {});

// Scratch for a view on the kernels of a target (lane_kernels(target)).
StepScratch make_scratch(const LaneView& view, const LaneKernels& kernels,
                         const ScratchOptions& options = {});

}  // namespace springbok
