#include "core/energy.hpp"

#include <cmath>
#include <cstddef>

#include "core/model.hpp"
#include "core/state.hpp"

namespace springbok {

namespace {

double spring_length(const Model& m, const State& st, std::size_t s) {
  const auto a = m.spring_a[s], b = m.spring_b[s];
  const double dx = st.x[b] - st.x[a], dy = st.y[b] - st.y[a], dz = st.z[b] - st.z[a];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

// Sums run serially in index order so that the ledger is identical whatever the
// number of threads.
EnergyTerms energy_terms(const Model& m, const State& st) {
  EnergyTerms e;
  const auto& g = m.sim.gravity;
  for (std::size_t i = 0; i < m.n_masses; ++i) {
    const double mi = m.mass[i];
    e.kinetic += 0.5 * mi * (st.vx[i] * st.vx[i] + st.vy[i] * st.vy[i] + st.vz[i] * st.vz[i]);
    e.gravity -= mi * (g[0] * st.x[i] + g[1] * st.y[i] + g[2] * st.z[i]);
    if (m.features.ground && st.z[i] < 0.0)
      e.ground += 0.5 * m.ground.stiffness * st.z[i] * st.z[i];
  }
  const Model::BreathingPhase phase = m.breathing_phase(st.t);
  for (std::size_t s = 0; s < m.n_springs; ++s) {
    const double stretch = spring_length(m, st, s) - m.rest_length(s, phase);
    if (m.spring_cable[s] && stretch <= 0.0) continue;
    e.spring += 0.5 * m.spring_k[s] * stretch * stretch;
  }
  return e;
}

double actuation_power(const Model& m, const State& st) {
  if (!m.features.breathing) return 0.0;
  const double w = m.sim.omega, wt = w * st.t;
  const double c = std::cos(wt), s = std::sin(wt);
  // L0 = rest + ramp(t) (rs sin wt + rc cos wt), so dL0/dt has the ramp's rate too
  const double ramp = m.breathing_scale(st.t);
  const double ramp_rate = st.t < m.sim.breathing_ramp ? 1.0 / m.sim.breathing_ramp : 0.0;
  const Model::BreathingPhase phase = m.breathing_phase(st.t);
  double power = 0.0;
  for (std::size_t i = 0; i < m.n_springs; ++i) {
    const double rate = ramp * w * (m.rest_sin[i] * c - m.rest_cos[i] * s) +
                        ramp_rate * (m.rest_sin[i] * s + m.rest_cos[i] * c);  // dL0/dt
    if (rate == 0.0) continue;
    const double stretch = spring_length(m, st, i) - m.rest_length(i, phase);
    if (m.spring_cable[i] && stretch <= 0.0) continue;
    power -= m.spring_k[i] * stretch * rate;
  }
  return power;
}

double drag_power(const Model& m, const State& st) {
  if (!m.features.drag) return 0.0;
  double power = 0.0;
  for (std::size_t i = 0; i < m.n_masses; ++i) {
    const double v2 = st.vx[i] * st.vx[i] + st.vy[i] * st.vy[i] + st.vz[i] * st.vz[i];
    power += v2 * std::sqrt(v2);
  }
  return m.sim.drag * power;
}

}  // namespace springbok
