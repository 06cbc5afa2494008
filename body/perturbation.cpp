#include "body/perturbation.hpp"

#include <bit>
#include <cmath>
#include <stdexcept>

#include "body/distributions.hpp"
#include "body/random.hpp"
#include "core/damping.hpp"

namespace springbok {

ModelSpec at_time_step(const ModelSpec& spec, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("time step must be positive and finite");
  ModelSpec out = spec;
  out.sim.damping = damping_for_dt(spec.sim.damping, spec.sim.dt, dt);
  out.sim.dt = dt;
  return out;
}

ModelSpec with_spring_noise(const ModelSpec& spec, double noise, std::uint64_t seed, std::uint32_t draw) {
  ModelSpec out = spec;
  Rng rng({seed, 0, 0, draw, Stream::mutation});
  for (SpringSpec& s : out.springs) {
    s.k *= 1.0 + noise * normal(rng);
    s.amplitude *= 1.0 + noise * normal(rng);
    s.phase *= 1.0 + noise * normal(rng);
  }
  return out;
}

ModelSpec with_other_friction_normal(const ModelSpec& spec) {
  ModelSpec out = spec;
  out.ground.normal = spec.ground.normal == FrictionNormal::applied ? FrictionNormal::reaction : FrictionNormal::applied;
  return out;
}

Integrator cross_check_integrator(Integrator integrator) {
  return integrator == Integrator::verlet ? Integrator::rk4 : Integrator::verlet;
}

namespace {

// FNV-1a over the springs' numbers: a seed that the same robot always gets
std::uint64_t springs_seed(const ModelSpec& spec) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const auto add = [&h](std::uint64_t word) {
    for (int byte = 0; byte < 8; ++byte) h = (h ^ ((word >> (8 * byte)) & 0xff)) * 0x100000001b3ULL;
  };
  for (const SpringSpec& s : spec.springs) {
    add(s.a), add(s.b);
    for (const double v : {s.k, s.rest, s.amplitude, s.phase}) add(std::bit_cast<std::uint64_t>(v));
  }
  return h;
}

}  // namespace

ModelSpec perturbed(const ModelSpec& spec, Perturbation p, std::uint32_t draw) {
  switch (p) {
    case Perturbation::half_dt: return at_time_step(spec, spec.sim.dt / 2.0);
    case Perturbation::quarter_dt: return at_time_step(spec, spec.sim.dt / 4.0);
    case Perturbation::integrator: {
      ModelSpec out = spec;
      out.sim.integrator = cross_check_integrator(spec.sim.integrator);
      return out;
    }
    case Perturbation::spring_noise: return with_spring_noise(spec, kSpringNoise, springs_seed(spec), draw);
    case Perturbation::friction_normal: return with_other_friction_normal(spec);
  }
  return spec;
}

}  // namespace springbok
