#include "study/study_scenes.hpp"

#include <cmath>
#include <utility>

#include "core/primitives.hpp"

namespace springbok::study {

StudyScene two_masses_scene(double duration) {
  StudyScene s;
  s.name = "two_masses";
  s.description = "two masses on a spring, no contact (analytic reference)";
  ModelSpec& spec = s.spec;
  spec.sim.dt = 1e-4;
  spec.sim.duration = duration;
  spec.sim.gravity = {0.0, 0.0, 0.0};
  MassSpec a, b;
  a.mass = 0.1;
  b.mass = 0.3;
  a.position = {0.0, 0.0, 1.0};
  b.position = {0.1 + 0.01, 0.0, 1.0};
  spec.masses = {a, b};
  SpringSpec spring;
  spring.a = 0;
  spring.b = 1;
  spring.k = 10000.0;
  spring.rest = 0.1;
  spec.springs = {spring};
  s.measure = ErrorMeasure::trajectory;
  s.analytic = true;
  s.scale = 0.01;  // the stretch
  return s;
}

StudyScene dropped_cube_scene(double duration) {
  StudyScene s;
  s.name = "dropped_cube";
  s.description = "the notes' cube dropped from 0.2 m (contact, friction, damping)";
  ModelSpec& spec = s.spec;
  spec.sim.dt = 1e-4;
  spec.sim.duration = duration;
  spec.sim.damping = 0.999;
  spec.ground.enabled = true;
  CubeParams cube;
  cube.center = {0.0, 0.0, 0.25};
  cube.velocity = {0.3, 0.0, 0.0};  // lands sliding, so friction acts
  add_cube(spec, cube);
  s.measure = ErrorMeasure::trajectory;
  s.scale = 0.1;  // the cube's size
  return s;
}

StudyScene walking_scene(const ModelSpec& walker, double duration, std::string name) {
  StudyScene s;
  s.name = std::move(name);
  s.description = "the walking cube; error of the COM horizontal displacement";
  s.spec = walker;
  s.spec.sim.duration = duration;
  s.measure = ErrorMeasure::displacement;
  s.scale = 0.1;  // the body length
  return s;
}

std::array<double, 2> two_masses_exact(const ModelSpec& spec, double t) {
  const double m1 = spec.masses[0].mass, m2 = spec.masses[1].mass, total = m1 + m2;
  const double x1 = spec.masses[0].position[0], x2 = spec.masses[1].position[0];
  const double rest = spec.springs[0].rest, k = spec.springs[0].k;
  const double omega = std::sqrt(k * total / (m1 * m2));
  const double centre = (m1 * x1 + m2 * x2) / total;
  const double r = rest + (x2 - x1 - rest) * std::cos(omega * t);  // starts at rest velocity
  return {centre - m2 / total * r, centre + m1 / total * r};
}

}  // namespace springbok::study
