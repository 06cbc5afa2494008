#include "bench/naive_baseline.hpp"

#include <cmath>
#include <stdexcept>

namespace springbok::bench::naive {

namespace {

Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(Vec a, double s) { return {a.x * s, a.y * s, a.z * s}; }
Vec operator/(Vec a, double s) { return {a.x / s, a.y / s, a.z / s}; }
Vec& operator+=(Vec& a, Vec b) { return a = a + b; }
Vec& operator-=(Vec& a, Vec b) { return a = a - b; }
Vec& operator*=(Vec& a, double s) { return a = a * s; }
double length(Vec a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

}  // namespace

Simulator::Simulator(const ModelSpec& spec) {
  if (spec.sim.integrator != Integrator::symplectic_euler)
    throw std::invalid_argument("naive baseline: symplectic Euler only");
  if (spec.ground.enabled && spec.ground.normal != FrictionNormal::applied)
    throw std::invalid_argument("naive baseline: the notes' (applied) friction normal only");
  for (const auto& m : spec.masses) {
    if (m.fixed || m.locked_axes[0] || m.locked_axes[1] || m.locked_axes[2])
      throw std::invalid_argument("naive baseline: no anchors or locked axes");
    masses.push_back(Mass{m.mass, {m.position[0], m.position[1], m.position[2]},
                          {m.velocity[0], m.velocity[1], m.velocity[2]}, {}, {}});
  }
  for (const auto& s : spec.springs) {
    if (s.cable) throw std::invalid_argument("naive baseline: no cables");
    springs.push_back(Spring{s.a, s.b, s.k, s.rest, s.amplitude, s.phase});
  }
  dt_ = spec.sim.dt;
  damping_ = spec.sim.damping;
  drag_ = spec.sim.drag;
  omega_ = spec.sim.omega;
  gravity_ = {spec.sim.gravity[0], spec.sim.gravity[1], spec.sim.gravity[2]};
  ground_ = spec.ground.enabled;
  kg_ = spec.ground.stiffness;
  mu_s_ = spec.ground.mu_s;
  mu_k_ = spec.ground.mu_k;
}

void Simulator::step() {
  for (Mass& m : masses) m.F = {0.0, 0.0, 0.0};

  for (const Spring& s : springs) {
    Mass& m1 = masses[s.m1];
    Mass& m2 = masses[s.m2];
    const double L0 = s.L0 * (1.0 + s.b * std::sin(omega_ * t + s.c));
    const Vec d = m2.p - m1.p;
    const double L = length(d);
    const double F = s.k * (L - L0);  // tension > 0 pulls the ends together
    const Vec f = d / L * F;
    m1.F += f;
    m2.F -= f;
  }

  for (Mass& m : masses) {
    m.F += gravity_ * m.m;
    if (drag_ > 0.0) m.F -= m.v * (drag_ * length(m.v));
    if (ground_ && m.p.z <= 0.0) {
      // the notes' friction rule, on the forces other than the ground's reaction
      const double FH = std::sqrt(m.F.x * m.F.x + m.F.y * m.F.y);
      const double Fn = m.F.z;
      if (Fn < 0.0 && FH < -Fn * mu_s_) {
        m.F.x = 0.0;
        m.F.y = 0.0;
      } else if (Fn < 0.0 && FH > 0.0) {
        const double scale = 1.0 - mu_k_ * (-Fn) / FH;  // reduce |F_H| by mu_k |F_n|
        m.F.x *= scale;
        m.F.y *= scale;
      }
      if (m.p.z < 0.0) m.F.z += -kg_ * m.p.z;
    }
    m.a = m.F / m.m;
    m.v += m.a * dt_;
    m.v *= damping_;
    m.p += m.v * dt_;
  }
  t += dt_;
}

void Simulator::run_steps(std::uint64_t steps) {
  for (std::uint64_t i = 0; i < steps; ++i) step();
}

}  // namespace springbok::bench::naive
