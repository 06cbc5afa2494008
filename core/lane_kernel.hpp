// The step's two passes, written once over a lane type (core/spring_pass-inl.h,
// core/mass_pass-inl.h, put together in core/lane_kernel-inl.h) and compiled by
// Google Highway for every SIMD target (core/lane_kernel.cpp):
//  - the spring pass: every slot's force on its end a (for width 1, L
//    consecutive slots per register, their ends loaded run by run of
//    consecutive masses; for W robots, one slot of all W robots);
//  - the mass pass: each mass gathers its springs through its CSR lists in
//    spring order, then adds gravity, drag and the ground's penalty and, for
//    symplectic Euler, integrates, applies friction and damping and moves the
//    mass, checking its bounds (for width 1, L consecutive masses per
//    register; for W robots, one mass of all W robots).
// Every lane of every target does the operations of the scalar target in the
// same order: no fused multiply-add, correctly rounded square roots and
// divides. A robot's trajectory is the same bits whatever its lane, its
// neighbours in the register, the width and the CPU.
#pragma once

#include <array>
#include <cstddef>

#include "core/simd_target.hpp"

namespace springbok {

struct LaneView;
struct State;
struct StepScratch;
struct PositionsVelocities;
struct ForceOut;

struct LaneKernels {
  SimdTarget target = SimdTarget::scalar;
  std::size_t max_width = 1;  // the widest view these kernels step: 1, 2, 4 or 8

  // One symplectic Euler step (v += dt a; friction; damping; x += dt v) of a
  // view of width 1 << w (not its time); sets scratch.checked and the lanes
  // that left their bounds. With `ledger` (width 1), also leaves the energy
  // terms of the state it started from in the scratch: its springs' and its
  // masses' (core/ledger.hpp).
  using SymplecticStep = void (*)(const LaneView&, State&, StepScratch&, bool ledger);
  std::array<SymplecticStep, 4> symplectic_euler{};  // by log2 width; null above max_width

  // The forces at (t, positions, velocities) of a view of width 1 << w into
  // out (see core/forces.hpp).
  using ForcePass = void (*)(const LaneView&, double t, const PositionsVelocities&,
                             const ForceOut&, StepScratch&);
  std::array<ForcePass, 4> forces{};

  // The ledger's sums of one model's state on its own (width 1, a scratch
  // made with the ledger): its springs' and/or its masses', as a step's first
  // force evaluation leaves them (core/ledger_blocks.hpp).
  using Measure = void (*)(const LaneView&, const State&, StepScratch&, bool springs, bool masses);
  Measure measure = nullptr;
};

// The kernels of a target this binary holds and the CPU runs
// (simd_target_available); throws std::invalid_argument otherwise.
const LaneKernels& lane_kernels(SimdTarget target);

// log2 of a width of 1, 2, 4 or 8.
std::size_t width_index(std::size_t width);

}  // namespace springbok
