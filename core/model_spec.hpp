// Plain description of a spring-mass system before it is compiled into a Model.
// Scene files, primitives and (later) genome decoders all produce a ModelSpec.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "core/name_table.hpp"
#include "core/spring_attributes.hpp"

namespace springbok {

using Vec3 = std::array<double, 3>;

enum class Integrator { explicit_euler, symplectic_euler, verlet, rk4, implicit_euler };

// Each integrator's name in scene files, configs, logs and files.
inline constexpr NameTable<Integrator> kIntegratorNames[] = {{"explicit_euler", Integrator::explicit_euler},
                                                              {"symplectic_euler", Integrator::symplectic_euler},
                                                              {"verlet", Integrator::verlet},
                                                              {"rk4", Integrator::rk4},
                                                              {"implicit_euler", Integrator::implicit_euler}};

// Which force presses a node into the ground for Coulomb friction.
//  applied:  the downward component of the node's forces other than the ground's
//            reaction (gravity, springs, drag) — the course notes' reading.
//  reaction: the ground's penalty reaction K_G * depth.
enum class FrictionNormal { applied, reaction };

struct SimulationParams {
  double dt = 1e-4;                                // time step [s]
  double duration = 1.0;                           // simulated time [s]
  Integrator integrator = Integrator::symplectic_euler;
  Vec3 gravity{0.0, 0.0, -9.81};                   // [m/s^2]
  double damping = 1.0;                            // velocity multiplier per step [-]
  double drag = 0.0;                               // c in F = -c|v|v [kg/m]
  double omega = 2.0 * std::numbers::pi;           // breathing frequency [rad/s]
  // breathing amplitudes grow linearly from 0 to full over this time, so that
  // rest lengths do not jump at t = 0 (0: full from the start) [s]
  double breathing_ramp = 0.0;
};

struct GroundParams {
  bool enabled = false;
  double stiffness = 100000.0;                     // K_G [N/m]
  double mu_s = 1.0;                               // static friction coefficient [-]
  double mu_k = 0.8;                               // kinetic friction coefficient [-]
  FrictionNormal normal = FrictionNormal::applied;
};

struct MassSpec {
  double mass = 0.1;                               // [kg]
  Vec3 position{0.0, 0.0, 0.0};                    // [m]
  Vec3 velocity{0.0, 0.0, 0.0};                    // [m/s]
  bool fixed = false;                              // anchored: never moves
  std::array<bool, 3> locked_axes{false, false, false};  // per-axis velocity held at 0
  // Where the mass sits in the site space of its model (ModelSpec::site_space):
  // robots cut from one grid name its corners, so that they can share lanes on
  // the grid's topology (core/lane_group.hpp); -1: its own index.
  std::int64_t site = -1;
};

struct ModelSpec {
  SimulationParams sim;
  GroundParams ground;
  std::vector<MassSpec> masses;
  std::vector<SpringSpec> springs;
  // What MassSpec::site numbers: 0, the masses' own indices; any other value,
  // the corners of one grid (the genome space that cut the robot says which).
  // Robots share lanes only within one site space.
  std::uint64_t site_space = 0;
};

// More steps than this in one run is a mistake (a dt in the wrong unit, say),
// not a simulation: 10^11 steps of the 8-mass walking cube take days.
inline constexpr double kMaxSteps = 1e11;

// "" when `duration` [s] in steps of `dt` [s] is at most kMaxSteps, else why not.
std::string step_count_problem(double duration, double dt);

// Returns a description of the first problem found, or an empty string when the
// spec can be built (indices in range, m > 0, dt > 0, non-zero spring lengths, ...).
std::string validate(const ModelSpec& spec);

}  // namespace springbok
