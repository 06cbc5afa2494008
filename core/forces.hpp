// Force evaluation for the integrators that are not fused with their force
// pass (explicit Euler, Verlet, RK4, implicit Euler): the spring pass, then a
// pass over masses that gathers each mass's springs and adds gravity, drag and
// the ground's penalty reaction (core/lane_kernel.hpp). Friction is not a
// force here: it acts on velocities at the end of the step (impulses.hpp).
#pragma once

#include <cstdint>

namespace springbok {

struct Model;
struct LaneView;
struct StepScratch;

struct PositionsVelocities {
  const double *x, *y, *z;
  const double *vx, *vy, *vz;
};

struct ForceOut {
  double *fx, *fy, *fz;
  // When non-null (the first evaluation of a step), the friction normal load
  // [N] and the at-rest flag (1 or 0) of every mass are written here.
  double* normal = nullptr;
  double* at_rest = nullptr;
  // With the ledger on, the first evaluation of a step also leaves the
  // ledger's sums of its springs at (t, positions) in the scratch (a scratch
  // made with the ledger).
  bool ledger_springs = false;
};

// Forces of a view's robots, on the kernels of scratch.kernels.
void evaluate_forces(const LaneView& view, double t, const PositionsVelocities& in,
                     const ForceOut& out, StepScratch& scratch);

// Signed axial force k(L - L0(t)) of every spring, in spring order (0 for a slack cable) [N].
void spring_tensions(const Model& model, double t, const double* x, const double* y,
                     const double* z, double* tension);

}  // namespace springbok
