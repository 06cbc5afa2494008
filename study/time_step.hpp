// Changing a model's time step without changing its physics: velocity damping
// is a factor per step, so a sweep over dt must rescale it to keep the
// damping per second of the scene as written (d^(dt / dt_scene)).
#pragma once

#include <vector>

#include "core/model_spec.hpp"

namespace springbok::study {

// The spec at time step dt, its damping per step rescaled from spec.sim.dt to
// dt so that the velocity lost per second is unchanged.
ModelSpec at_time_step(const ModelSpec& spec, double dt);

// The integrators the study compares, in the order its tables list them.
std::vector<Integrator> study_integrators();

}  // namespace springbok::study
