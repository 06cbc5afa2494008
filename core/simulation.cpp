#include "core/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <omp.h>
#include <cmath>
#include <cstddef>
#include <sstream>

#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"
#include "core/step.hpp"

namespace springbok {

namespace {

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

std::string describe(const std::string& what, std::size_t node, double t) {
  std::ostringstream out;
  out << what << " (mass " << node << ", t = " << t << " s)";
  return out.str();
}

// Empty when the state is sane; otherwise what went wrong, where and when.
std::string check(const Model& m, const State& st, const RunBounds& b) {
  for (std::size_t i = 0; i < m.n_masses; ++i) {
    const double x = st.x[i], y = st.y[i], z = st.z[i];
    const double v2 = st.vx[i] * st.vx[i] + st.vy[i] * st.vy[i] + st.vz[i] * st.vz[i];
    const double dx = x - b.origin[0], dy = y - b.origin[1], dz = z - b.origin[2];
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (!std::isfinite(r2) || !std::isfinite(v2))
      return describe("non-finite position or velocity", i, st.t);
    if (r2 > b.radius2) return describe("left the region the model could reach", i, st.t);
    if (v2 > b.speed2) return describe("speed above the physical bound", i, st.t);
  }
  return {};
}

Vec3 subtract(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

double absolute_momentum(const Model& m, const State& st) {
  double sum = 0.0;
  for (std::size_t i = 0; i < m.n_masses; ++i)
    sum += m.mass[i] * std::sqrt(st.vx[i] * st.vx[i] + st.vy[i] * st.vy[i] + st.vz[i] * st.vz[i]);
  return sum;
}

}  // namespace

RunBounds run_bounds(const Model& m, const State& st, const RunOptions& o) {
  RunBounds b;
  b.origin = center_of_mass(m, st);
  double extent2 = 0.0;
  for (std::size_t i = 0; i < m.n_masses; ++i) {
    const double dx = st.x[i] - b.origin[0], dy = st.y[i] - b.origin[1], dz = st.z[i] - b.origin[2];
    extent2 = std::max(extent2, dx * dx + dy * dy + dz * dz);
  }
  const double r = std::sqrt(extent2) + o.max_distance;
  b.radius2 = r * r;
  b.speed2 = o.max_speed * o.max_speed;
  return b;
}

RunResult run(const Model& m, State& st, const RunOptions& o) {
  RunResult r;
  StepScratch scratch = make_scratch(m);
  if (m.n_springs >= o.parallel_min_springs)
    scratch.threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  r.threads = scratch.threads;

  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = m.sim.dt;
  const auto total_steps = static_cast<std::uint64_t>(std::llround(m.sim.duration / dt));
  const RunBounds bounds = run_bounds(m, st, o);
  scratch.bound_x = bounds.origin[0];
  scratch.bound_y = bounds.origin[1];
  scratch.bound_z = bounds.origin[2];
  scratch.bound_radius2 = bounds.radius2;
  scratch.bound_speed2 = bounds.speed2;
  r.com_start = center_of_mass(m, st);

  // ledger state
  LedgerSample ledger;
  ledger.t = st.t;
  double e0 = 0.0, drag_p = 0.0, act_p = 0.0;
  Vec3 p0{};
  double momentum_scale = 0.0, momentum_dev = 0.0;
  if (o.track_energy) {
    ledger.terms = energy_terms(m, st);
    e0 = ledger.terms.total();
    drag_p = drag_power(m, st);
    act_p = actuation_power(m, st);
    p0 = linear_momentum(m, st);
    momentum_scale = absolute_momentum(m, st);
  }
  const double e_scale = std::max(std::abs(e0), 1e-300);
  double max_drift = 0.0;

  if (o.observer) o.observer->on_frame(m, st, ledger);

  for (std::uint64_t k = 1; k <= total_steps; ++k) {
    r.force_evaluations += step(m, st, scratch, o.track_energy);
    ++r.steps;

    // a step that checked its own bounds is only looked at closely when it failed
    std::string cause;
    if (!scratch.checked || !scratch.sane) cause = check(m, st, bounds);
    if (o.track_energy && cause.empty()) {
      // trapezoidal rule for the power terms; friction and damping report exactly
      // the kinetic energy they removed
      const double drag_next = drag_power(m, st), act_next = actuation_power(m, st);
      for (std::size_t i = 0; i < m.n_masses; ++i) ledger.dissipated += scratch.dissipated[i];
      ledger.dissipated += 0.5 * dt * (drag_p + drag_next);
      ledger.actuation += 0.5 * dt * (act_p + act_next);
      drag_p = drag_next;
      act_p = act_next;
      ledger.t = st.t;
      ledger.terms = energy_terms(m, st);
      const double deviation = std::abs(ledger.terms.total() + ledger.dissipated -
                                        ledger.actuation - e0);
      max_drift = std::max(max_drift, deviation / e_scale);
      const double allowed = o.max_energy_factor *
          (std::abs(e0) + ledger.dissipated + std::abs(ledger.actuation) + 1e-3);
      if (!std::isfinite(deviation) || deviation > allowed) {
        std::ostringstream out;
        out << "energy off its ledger by " << deviation << " J (t = " << st.t << " s)";
        cause = out.str();
      }
      momentum_scale = std::max(momentum_scale, absolute_momentum(m, st));
      momentum_dev = std::max(momentum_dev, norm(subtract(linear_momentum(m, st), p0)));
    }
    if (!cause.empty()) {
      r.status = RunStatus::diverged;
      r.cause = cause;
      break;
    }
    if (o.observer && o.frame_every > 0 && k % o.frame_every == 0) o.observer->on_frame(m, st, ledger);
  }

  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.t_end = st.t;
  r.com_end = center_of_mass(m, st);
  r.displacement = std::hypot(r.com_end[0] - r.com_start[0], r.com_end[1] - r.com_start[1]);
  if (o.track_energy) {
    r.energy.initial = e0;
    r.energy.final = energy_terms(m, st).total();
    r.energy.max_rel_drift = max_drift;
    r.energy.dissipated = ledger.dissipated;
    r.energy.actuation = ledger.actuation;
    r.momentum_drift = momentum_scale > 0.0 ? momentum_dev / momentum_scale : 0.0;
  }
  if (r.wall_s > 0.0)
    r.spring_evals_per_s = static_cast<double>(r.steps) * static_cast<double>(m.n_springs) / r.wall_s;
  return r;
}

}  // namespace springbok
