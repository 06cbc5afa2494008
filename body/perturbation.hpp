// A robot under changes that should not matter to a real walker: a finer
// time step, another integrator, noise on its springs, the other reading of
// the friction normal force. The champion audit (study/audit.hpp) measures a
// robot under each; a robust fitness (body/fitness.hpp) takes the least
// of its distances under some.
#pragma once

#include <cstdint>
#include <string_view>

#include "core/model_spec.hpp"
#include "core/name_table.hpp"

namespace springbok {

// The relative noise on k, b and c that a real build's springs might have.
constexpr double kSpringNoise = 0.01;

// A change a robust fitness measures a robot under.
enum class Perturbation {
  half_dt,           // dt / 2, the damping per second held
  integrator,        // cross_check_integrator
  spring_noise,      // kSpringNoise on every spring, draws seeded by the robot's own springs
  friction_normal,   // the other reading of the friction normal force
  quarter_dt,        // dt / 4, the damping per second held: the audit's finer step
};

inline constexpr NameTable<Perturbation> kPerturbationNames[] = {{"dt/2", Perturbation::half_dt},
                                                                 {"dt/4", Perturbation::quarter_dt},
                                                                 {"integrator", Perturbation::integrator},
                                                                 {"spring_noise", Perturbation::spring_noise},
                                                                 {"friction_normal", Perturbation::friction_normal}};

constexpr std::string_view name_of(Perturbation p) { return name_in(kPerturbationNames, p); }

// The robot under p; `draw` numbers the spring-noise draws (the others have
// one). Pure: a noise draw is a function of the spec's springs and `draw`.
ModelSpec perturbed(const ModelSpec& spec, Perturbation p, std::uint32_t draw = 0);

// The spec at time step dt, its damping per step rescaled from spec.sim.dt to
// dt so that the velocity lost per second is unchanged.
ModelSpec at_time_step(const ModelSpec& spec, double dt);

// The same spec with every spring's k, b and c multiplied by (1 + noise z),
// z standard normal from the project's RNG, draw `draw` of seed `seed`.
ModelSpec with_spring_noise(const ModelSpec& spec, double noise, std::uint64_t seed, std::uint32_t draw);

// The friction rule's other reading of the normal force (applied <-> reaction).
ModelSpec with_other_friction_normal(const ModelSpec& spec);

// The integrator a robot is cross-checked with: Verlet, or RK4 for a robot
// that runs under Verlet.
Integrator cross_check_integrator(Integrator integrator);

}  // namespace springbok
