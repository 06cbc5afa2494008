// Backward (implicit) Euler: v1 = v0 + dt M^-1 F(x0 + dt v1, v1, t + dt),
// x1 = x0 + dt v1, solved per step by Newton's method on the sparse system
// (M + dt^2 K + dt D) dv = -r, with K the stiffness (core/stiffness.hpp) and D
// the drag's velocity Jacobian. Unconditionally stable for the springs and the
// ground, at the price of numerical damping: it removes energy at every step.
#pragma once

#include <memory>

namespace springbok {

struct Model;
struct State;
struct StepScratch;

// What the solver keeps from step to step: the matrix pattern and the symbolic
// factorisation (the pattern is fixed per model), the vectors Newton works on.
struct ImplicitEulerWorkspace;

// Allocated once per model, by make_scratch when the model's integrator is
// implicit Euler.
std::shared_ptr<ImplicitEulerWorkspace> make_implicit_euler_workspace(const Model& model);

// One step; returns the number of force evaluations.
int implicit_euler_step(const Model& model, State& state, StepScratch& scratch, bool track_energy);

// Newton's stopping rule: the step ends at the first iterate v1 whose residual
// r = M (v1 - v0) - dt F(x0 + dt v1, v1, t + dt) satisfies, on every free dof,
// |r_i| / m_i <= kNewtonTolerance * (1 m/s + the largest velocity component at
// the start of the step or at the iterate), or after kNewtonMaxIterations
// updates (the run's divergence checks catch an iterate that went wrong).
inline constexpr double kNewtonTolerance = 1e-12;
inline constexpr int kNewtonMaxIterations = 50;

}  // namespace springbok
