// How large a time step the integrators tolerate: the highest natural frequency
// omega_max of the linearised model, and each integrator's limit dt < c / omega_max.
#pragma once

#include "core/model_spec.hpp"
#include "core/stiffness.hpp"

namespace springbok {

struct Model;
struct State;

// Largest sqrt of an eigenvalue of M^-1 K [rad/s], K the stiffness at the state
// (springs at L0(state.t), slack cables excluded unless contact is all_nodes,
// compressed springs' negative
// transverse stiffness clamped at 0 as in core/stiffness.hpp, the ground's K_G on
// z for the nodes `contact` names; by default those at or below the plane).
// Anchored nodes and locked axes are removed. Models up to kDenseDofs dofs take
// every eigenvalue of M^-1/2 K M^-1/2 (Eigen's dense SelfAdjointEigenSolver);
// larger ones the largest Ritz value of kLanczosSteps steps of Lanczos with full
// reorthogonalisation on the sparse matrix, which approaches omega_max from below
// (fewer steps, down to 20, above some 280,000 dofs, to bound the basis at 256 MB).
enum class EigenMethod { automatic, dense, lanczos };
double max_natural_frequency(const Model& model, const State& state,
                             ContactStiffness contact = ContactStiffness::in_contact,
                             EigenMethod method = EigenMethod::automatic);

// Largest eigenvalue of M^-1 C [1/s], C the springs' dashpots' damping matrix
// at the state (core/stiffness.hpp), by the same method: the fastest rate at
// which a dashpot damps a mode. 0 without dashpots.
double max_damping_rate(const Model& model, const State& state,
                        ContactStiffness contact = ContactStiffness::in_contact,
                        EigenMethod method = EigenMethod::automatic);

inline constexpr int kDenseDofs = 1500;
inline constexpr int kLanczosSteps = 120;

// The largest stable dt for a linear oscillation at omega [s]:
//   symplectic Euler, Verlet   2 / omega
//   RK4                        2.785 / omega: the real-axis limit of its stability
//                              region; on the imaginary axis (undamped springs) it
//                              reaches 2 sqrt 2 / omega = 2.828 / omega, so this is
//                              slightly conservative
//   explicit Euler             0: without damping it grows energy at every dt
//   implicit Euler             +infinity: stable at every dt
// With dashpots damping modes at rates up to gamma_max [1/s] (max_damping_rate):
//   symplectic Euler, Verlet   4 / (gamma + sqrt(gamma^2 + 4 omega^2)): a mode
//                              x'' = -omega^2 x - gamma x' under symplectic Euler
//                              is stable while dt^2 omega^2 + 2 dt gamma < 4;
//                              taking both maxima bounds every mode
//   RK4                        2.62 / max(omega, gamma): every mode's eigenvalue
//                              lies within max(omega, gamma) of 0 in the left
//                              half-plane, where RK4's region reaches 2.62 at least
double stability_limit(Integrator integrator, double omega_max, double gamma_max = 0.0);

}  // namespace springbok
