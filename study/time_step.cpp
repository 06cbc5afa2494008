#include "study/time_step.hpp"

namespace springbok::study {

std::vector<Integrator> study_integrators() {
  return {Integrator::explicit_euler, Integrator::symplectic_euler, Integrator::verlet, Integrator::rk4,
          Integrator::implicit_euler};
}

}  // namespace springbok::study
