// Force evaluation: a pass over springs (each spring's force, independently),
// then a pass over masses that gathers its springs through the CSR list and adds
// gravity, drag and the ground's penalty reaction. Friction is not a force here:
// it acts on velocities at the end of the step (see impulses.hpp).
#pragma once

#include <cstdint>

namespace springbok {

struct Model;
struct StepScratch;

struct PositionsVelocities {
  const double *x, *y, *z;
  const double *vx, *vy, *vz;
};

struct ForceOut {
  double *fx, *fy, *fz;
  // When non-null (the first evaluation of a step), the friction normal load
  // [N] and the at-rest flag of every mass are written here.
  double* normal = nullptr;
  std::uint8_t* at_rest = nullptr;
};

void evaluate_forces(const Model& model, double t, const PositionsVelocities& in,
                     const ForceOut& out, StepScratch& scratch);

// The spring pass alone: each spring's force on its endpoint a, into
// scratch.spring_f{x,y,z} at the spring's slot (core/spring_order.hpp).
void evaluate_spring_forces(const Model& model, double t, const double* x, const double* y,
                            const double* z, StepScratch& scratch);

// Signed axial force k(L - L0(t)) of every spring (0 for a slack cable) [N].
void spring_tensions(const Model& model, double t, const double* x, const double* y,
                     const double* z, double* tension);

}  // namespace springbok
