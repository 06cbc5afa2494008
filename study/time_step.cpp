#include "study/time_step.hpp"

#include <cmath>
#include <stdexcept>

#include "core/damping.hpp"

namespace springbok::study {

ModelSpec at_time_step(const ModelSpec& spec, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("time step must be positive and finite");
  ModelSpec out = spec;
  out.sim.damping = damping_for_dt(spec.sim.damping, spec.sim.dt, dt);
  out.sim.dt = dt;
  return out;
}

std::vector<Integrator> study_integrators() {
  return {Integrator::explicit_euler, Integrator::symplectic_euler, Integrator::verlet, Integrator::rk4,
          Integrator::implicit_euler};
}

}  // namespace springbok::study
