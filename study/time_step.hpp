// The study's sweeps over time steps and integrators. Changing a model's time
// step without changing its physics (its damping per second held) is
// at_time_step, in body/perturbation.hpp.
#pragma once

#include <vector>

#include "body/perturbation.hpp"
#include "core/model_spec.hpp"

namespace springbok::study {

// The integrators the study compares, in the order its tables list them.
std::vector<Integrator> study_integrators();

}  // namespace springbok::study
