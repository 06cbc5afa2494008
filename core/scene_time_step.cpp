// resolve_time_step (declared in core/scene.hpp): dt = "auto", the stability
// check of an explicit dt, and damping per second.
#include <cmath>
#include <sstream>
#include <string>

#include "core/damping.hpp"
#include "core/model.hpp"
#include "core/scene.hpp"
#include "core/stability.hpp"
#include "core/state.hpp"
#include "core/step.hpp"

namespace springbok {

namespace {

std::string seconds(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

void apply_overrides(Scene& scene, const SceneOverrides& o, std::string_view prefix) {
  const std::string at(prefix);
  ModelSpec& spec = scene.spec;
  if (o.dt) {
    if (!(*o.dt > 0.0)) throw SceneError(at + "dt: must be > 0");
    spec.sim.dt = *o.dt;
    scene.time_step.automatic = false;
    scene.time_step.dt_origin = at + "dt";
  }
  if (o.allow_unstable_dt) scene.time_step.allow_unstable = true;
  if (o.duration) {
    if (!(*o.duration >= 0.0)) throw SceneError(at + "duration: must be >= 0");
    spec.sim.duration = *o.duration;
  }
  if (!o.integrator.empty()) {
    const auto integrator = integrator_from_name(o.integrator);
    if (!integrator)
      throw SceneError(at + "integrator: unknown integrator '" + o.integrator + "' (" + names_in(kIntegratorNames) + ")");
    spec.sim.integrator = *integrator;
  }
}

void resolve_time_step(Scene& scene) {
  ModelSpec& spec = scene.spec;
  TimeStepRule& rule = scene.time_step;
  const Integrator integrator = spec.sim.integrator;
  const std::string name(integrator_name(integrator));

  // K_G on every node and every cable taut: a node in the air at t = 0 may land
  // later, a slack cable may pull
  const Model model = build_model(spec);
  const State start = initial_state(spec);
  const double omega = max_natural_frequency(model, start, ContactStiffness::all_nodes);
  const double gamma = max_damping_rate(model, start, ContactStiffness::all_nodes);
  scene.omega_max = omega;
  scene.stability_limit = stability_limit(integrator, omega, gamma);
  std::string omega_text = "omega_max = " + seconds(omega) + " rad/s at the initial state, with the ground's "
                           "stiffness on every node and every cable taut";
  if (gamma > 0.0) omega_text += ", and the dashpots' fastest damping rate " + seconds(gamma) + " 1/s";

  if (rule.automatic) {
    if (integrator == Integrator::explicit_euler)
      throw SceneError(rule.dt_origin + ": dt = \"auto\" needs a stability limit, and explicit_euler has none "
                       "(without damping it gains energy at every dt); give dt as a number or choose another "
                       "integrator");
    const double limit = integrator == Integrator::implicit_euler
                             ? stability_limit(Integrator::symplectic_euler, omega, gamma)
                             : scene.stability_limit;
    if (!(limit > 0.0) || !std::isfinite(limit))
      throw SceneError(rule.dt_origin + ": dt = \"auto\" needs a finite stability limit, and this model has "
                       "none (" + omega_text + "); give dt as a number");
    spec.sim.dt = rule.fraction * limit;
  } else if (integrator == Integrator::explicit_euler) {
    scene.warnings.push_back(rule.dt_origin + ": dt = " + seconds(spec.sim.dt) +
                             " s is not checked: explicit_euler gains energy at every dt without damping (the "
                             "symplectic schemes' limit here is " +
                             seconds(stability_limit(Integrator::symplectic_euler, omega, gamma)) + " s, " + omega_text +
                             ")");
  } else if (spec.sim.dt > scene.stability_limit && !rule.allow_unstable) {
    throw SceneError(rule.dt_origin + ": dt = " + seconds(spec.sim.dt) + " s is above the stability limit " +
                     seconds(scene.stability_limit) + " s of " + name + " (" + omega_text +
                     "); use a smaller dt or dt = \"auto\", or set simulation.allow_unstable_dt = true "
                     "(springbok simulate --allow-unstable-dt) to run it anyway");
  }

  if (rule.damping_per_second) spec.sim.damping = damping_per_step(*rule.damping_per_second, spec.sim.dt);
}

}  // namespace springbok
