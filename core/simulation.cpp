#include "core/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <utility>

#include "core/ledger.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"
#include "core/stepper.hpp"

namespace springbok {

namespace {

std::string describe(const std::string& what, std::size_t node, double t) {
  std::ostringstream out;
  out << what << " (mass " << node << ", t = " << t << " s)";
  return out.str();
}

}  // namespace

std::string check_bounds(const Model& m, const State& st, const RunBounds& b) {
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

void set_bounds(StepScratch& s, std::size_t lane, const RunBounds& b) {
  s.bound_x[lane] = b.origin[0];
  s.bound_y[lane] = b.origin[1];
  s.bound_z[lane] = b.origin[2];
  s.bound_radius2[lane] = b.radius2;
  s.bound_speed2[lane] = b.speed2;
}

void finish_result(const Model& m, const State& st, std::uint64_t steps, double wall_s, RunResult& r) {
  r.t_end = st.t;
  r.steps = steps;
  r.com_end = center_of_mass(m, st);
  r.displacement = std::hypot(r.com_end[0] - r.com_start[0], r.com_end[1] - r.com_start[1]);
  r.wall_s = wall_s;
  if (wall_s > 0.0)
    r.spring_evals_per_s = static_cast<double>(steps) * static_cast<double>(m.n_springs) / wall_s;
}

std::uint64_t run_steps(const Model& m) {
  return static_cast<std::uint64_t>(std::llround(m.sim.duration / m.sim.dt));
}

std::string_view run_status_name(RunStatus status) {
  switch (status) {
    case RunStatus::ok: return "ok";
    case RunStatus::diverged: return "diverged";
    case RunStatus::interrupted: return "interrupted";
  }
  return "unknown";
}

RunResult run(const Model& m, State& st, const RunOptions& o) {
  RunResult r;
  r.com_start = center_of_mass(m, st);
  StepLoop loop(m, st, o);
  r.simd = loop.simd();
  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t total_steps = run_steps(m);
  if (o.observer) o.observer->on_frame(m, st, loop.sample());

  for (std::uint64_t k = 1; k <= total_steps; ++k) {
    if (std::string cause = loop.step(); !cause.empty()) {
      r.status = RunStatus::diverged;
      r.cause = std::move(cause);
      break;
    }
    if (o.observer && o.frame_every > 0 && k % o.frame_every == 0) o.observer->on_frame(m, st, loop.sample());
    if (o.progress && k % kProgressSteps == 0) o.progress(st.t);
    if (o.stop && o.stop->load(std::memory_order_relaxed) && k < total_steps) {
      r.status = RunStatus::interrupted;
      std::ostringstream where;
      where << "interrupted at t = " << st.t << " s of " << m.sim.duration << " s";
      r.cause = where.str();
      break;
    }
  }

  r.threads = loop.threads();
  r.force_evaluations = loop.force_evaluations();
  if (const RunLedger* ledger = loop.ledger()) {
    loop.sample();
    r.energy = ledger->report();
    r.momentum_drift = ledger->momentum_drift();
  }
  finish_result(m, st, loop.steps(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(), r);
  return r;
}

}  // namespace springbok
