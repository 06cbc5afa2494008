#include "cli/run_summary.hpp"

#include <cstdio>
#include <string>

#include "core/build_info.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"
#include "core/step.hpp"

namespace springbok {

namespace {

nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({v[0], v[1], v[2]}); }

std::string format(const char* fmt, auto... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

}  // namespace

nlohmann::json summary_json(const Model& m, const RunResult& r, const RunContext& c) {
  nlohmann::json j;
  j["status"] = std::string(run_status_name(r.status));
  if (r.status != RunStatus::ok) j["cause"] = r.cause;
  j["scene"] = c.scene_source;
  j["t_end"] = r.t_end;
  j["steps"] = r.steps;
  j["dt"] = m.sim.dt;
  j["integrator"] = std::string(integrator_name(m.sim.integrator));
  j["masses"] = m.n_masses;
  j["springs"] = m.n_springs;
  // a diverged run has no result: where it ended is no distance travelled
  const bool result = r.status != RunStatus::diverged;
  j["com_start"] = vec(r.com_start);
  j["com_end"] = result ? vec(r.com_end) : nlohmann::json();
  j["displacement"] = result ? nlohmann::json(r.displacement) : nlohmann::json();
  j["energy"] = {{"initial", r.energy.initial},
                 {"final", r.energy.final},
                 {"max_rel_drift", r.energy.max_rel_drift},
                 {"max_created", r.energy.max_created},
                 {"dissipated", r.energy.dissipated},
                 {"actuation", r.energy.actuation}};
  j["momentum_drift"] = r.momentum_drift;
  j["force_evaluations"] = r.force_evaluations;
  j["wall_s"] = r.wall_s;
  j["spring_evals_per_s"] = r.spring_evals_per_s;
  j["threads"] = r.threads;
  j["simd"] = std::string(simd_target_name(r.simd));
  for (const BuildField& f : build_fields(r.simd)) j["build"][std::string(f.name)] = f.value;
  return j;
}

std::string summary_text(const Model& m, const RunResult& r, const RunContext& c) {
  std::string out;
  out += format("scene        %s\n", c.scene_source.c_str());
  out += format("model        %zu masses, %zu springs; %s, dt = %g s\n", m.n_masses, m.n_springs,
                std::string(integrator_name(m.sim.integrator)).c_str(), m.sim.dt);
  if (r.status == RunStatus::ok)
    out += format("status       ok: %llu steps to t = %.6g s\n",
                  static_cast<unsigned long long>(r.steps), r.t_end);
  else
    out += format("status       %s after %llu steps: %s\n", r.status == RunStatus::diverged ? "DIVERGED" : "CUT SHORT",
                  static_cast<unsigned long long>(r.steps), r.cause.c_str());
  if (r.status == RunStatus::diverged) {
    out += "displacement none: a diverged run has no result\n";
  } else {
    out += format("centre mass  (%.4f, %.4f, %.4f) -> (%.4f, %.4f, %.4f) m\n", r.com_start[0],
                  r.com_start[1], r.com_start[2], r.com_end[0], r.com_end[1], r.com_end[2]);
    out += format("displacement %.6f m horizontally (%.4f m/s)\n", r.displacement,
                  r.t_end > 0 ? r.displacement / r.t_end : 0.0);
  }
  out += format("energy       %.6g J -> %.6g J; dissipated %.6g J, actuation %.6g J, "
                "ledger drift %.3g (relative)\n",
                r.energy.initial, r.energy.final, r.energy.dissipated, r.energy.actuation,
                r.energy.max_rel_drift);
  out += format("speed        %.3g s wall, %.3g M spring evaluations/s on %d thread%s, %s\n",
                r.wall_s, r.spring_evals_per_s / 1e6, r.threads, r.threads == 1 ? "" : "s",
                std::string(simd_target_name(r.simd)).c_str());
  return out;
}

}  // namespace springbok
