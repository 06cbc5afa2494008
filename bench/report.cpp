#include "bench/report.hpp"

#include <cstdio>
#include <sstream>

#include "core/build_info.hpp"

namespace springbok::bench {

namespace {

using nlohmann::json;

json measurement_json(const Measurement& m) {
  json j = {{"name", m.name},       {"springs", m.springs},   {"sim_seconds", m.sim_seconds},
            {"median", m.median},   {"min", m.min},           {"max", m.max},
            {"rates", m.rates},     {"wall_s", m.wall_s},     {"cpu_share", m.cpu_share},
            {"cpu_share_median", m.cpu_share_median},         {"threads", m.threads},
            {"resized", m.resized}, {"ok", m.ok},             {"cause", m.cause}};
  if (m.side_by_side > 0.0) j["side_by_side"] = {{"share", m.side_by_side}, {"fill", m.lane_fill}};
  return j;
}

json bytes_json(const Bytes& b) {
  return {{"mass_bytes", b.mass_bytes},
          {"spring_bytes", b.spring_bytes},
          {"per_mass", b.per_mass},
          {"per_spring", b.per_spring}};
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string rate(double r) { return fmt(r >= 1e7 ? "%.0f M/s" : "%.1f M/s", r / 1e6); }

std::string thousands(std::size_t n) {
  std::string s = std::to_string(n), out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

std::string pad(std::string s, std::size_t width, bool right = false) {
  if (s.size() >= width) return s + " ";
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

std::string name_of(SimdTarget t) { return std::string(simd_target_name(t)); }

std::string springs_of(const TableRow& row) {
  return row.models > 1 ? std::to_string(row.models) + " x " + thousands(row.springs / row.models)
                        : thousands(row.springs);
}

}  // namespace

json to_json(const Report& r) {
  json j;
  j["format"] = "springbok-bench-2";
  j["date"] = r.date;
  j["unit"] = "spring evaluations per second (springs x steps / wall s)";
  j["physics"] =
      "symplectic Euler, dt 1e-4, double; ground (K_G 1e5) with friction (mu_s 1, mu_k 0.8), "
      "breathing (b in [0.05, 0.15], varied phases), damping 0.999, gravity";
  j["simd"] = name_of(r.simd);
  for (const BuildField& f : build_fields(r.simd)) j["build"][std::string(f.name)] = f.value;
  j["options"] = {{"trials", r.options.trials},
                  {"target_trial_s", r.options.target_trial_s},
                  {"statistic", "median of interleaved trials"}};
  const Machine& m = r.machine;
  j["machine"] = {{"cpu", m.cpu},
                  {"logical_cpus", m.logical_cpus},
                  {"omp_max_threads", m.omp_max_threads},
                  {"cpu_flags", m.cpu_flags},
                  {"simd_targets", available_simd_target_names()},
                  {"compiler", m.compiler},
                  {"build_type", m.build_type},
                  {"build_flags", m.build_flags},
                  {"os", m.os},
                  {"load_before", r.load_before},
                  {"load_after", r.load_after}};
  j["total_wall_s"] = r.total_wall_s;
  j["naive"] = json::array();
  for (const Measurement& n : r.naive) j["naive"].push_back(measurement_json(n));
  j["tables"] = json::array();
  for (const TargetTable& t : r.tables) {
    json jt = {{"simd", name_of(t.simd)}, {"lanes", t.lanes}, {"rows", json::array()}};
    for (const TableRow& row : t.rows) {
      json jr = {{"scene", row.scene},
                 {"springs", row.springs},
                 {"masses", row.masses},
                 {"models", row.models},
                 {"one_thread", measurement_json(row.one_thread)}};
      if (row.two_threads) {
        jr["two_threads"] = measurement_json(*row.two_threads);
        jr["speedup"] = row.speedup;
      }
      if (!row.naive_scene.empty()) jr["vs_naive"] = {{"scene", row.naive_scene}, {"ratio", row.vs_naive}};
      jt["rows"].push_back(jr);
    }
    j["tables"].push_back(jt);
  }
  j["lanes"] = json::array();
  for (const LaneRow& l : r.lanes)
    j["lanes"].push_back({{"simd", name_of(l.simd)},
                          {"scene", l.scene},
                          {"lanes", l.lanes},
                          {"one_thread", measurement_json(l.one_thread)}});
  j["ledger"] = json::array();
  for (const LedgerRow& l : r.ledger)
    j["ledger"].push_back({{"scene", l.scene},
                           {"with_ledger", measurement_json(l.with_ledger)},
                           {"without", measurement_json(l.without)},
                           {"cost", l.cost},
                           {"vs_naive", l.vs_naive}});
  j["features"] = json::array();
  for (const auto& f : r.features)
    j["features"].push_back({{"variant", f.variant},
                             {"description", f.description},
                             {"springs", f.springs},
                             {"measurement", measurement_json(f.measurement)},
                             {"rate_vs_all_on", f.rate_vs_all_on},
                             {"time_vs_all_on", f.time_vs_all_on}});
  j["under_load"] = {{"busy_core", r.busy_core}, {"rows", json::array()}};
  for (const LoadRow& l : r.under_load)
    j["under_load"]["rows"].push_back({{"threads", l.threads}, {"measurement", measurement_json(l.measurement)}});
  j["memory"] = json::array();
  for (const auto& mr : r.memory) {
    const Footprint& f = mr.footprint;
    j["memory"].push_back({{"scene", mr.scene},
                           {"masses", f.n_masses},
                           {"springs", f.n_springs},
                           {"model", bytes_json(f.model)},
                           {"scratch", bytes_json(f.scratch)},
                           {"state", bytes_json(f.state)},
                           {"total_bytes", f.total_bytes}});
  }
  j["goals"] = json::array();
  for (const Goal& g : r.goals)
    j["goals"].push_back({{"what", g.what}, {"measured", g.measured}, {"target", g.target}, {"verdict", g.verdict}});
  return j;
}

std::string to_text(const Report& r) {
  std::ostringstream o;
  o << "springbok bench: spring evaluations per second (springs x steps / wall s), median of "
    << r.options.trials << " interleaved trials of ~" << fmt("%.1f", r.options.target_trial_s) << " s each\n"
    << "symplectic Euler, dt 1e-4, double; ground with friction (mu_s 1, mu_k 0.8), breathing "
       "(varied phases), damping 0.999\n";

  for (const TargetTable& t : r.tables) {
    o << "\n" << name_of(t.simd) << " (" << t.lanes << " double" << (t.lanes == 1 ? "" : "s")
      << " per register)\n"
      << pad("scene", 44) << pad("springs", 10, true) << pad("1 thread", 11, true) << pad("2 threads", 11, true)
      << pad("speed-up", 10, true) << pad("vs naive", 10, true) << pad("lanes", 14, true) << pad("  cpu", 12)
      << "\n";
    for (const TableRow& row : t.rows) {
      const Measurement& one = row.one_thread;
      std::string cpu = fmt("%.2f", one.cpu_share_median);
      if (row.two_threads) cpu += "/" + fmt("%.2f", row.two_threads->cpu_share_median);
      std::string lanes = "-";
      if (one.side_by_side > 0.0)
        lanes = fmt("%.0f%%", 100 * one.side_by_side) + " " + fmt("(%.0f%%)", 100 * one.lane_fill);
      o << pad(row.scene, 44) << pad(springs_of(row), 10, true) << pad(rate(one.median), 11, true)
        << pad(row.two_threads ? rate(row.two_threads->median) : "-", 11, true)
        << pad(row.two_threads ? fmt("%.2fx", row.speedup) : "-", 10, true)
        << pad(row.naive_scene.empty() ? "-" : fmt("%.1fx", row.vs_naive), 10, true) << pad(lanes, 14, true)
        << "  " << cpu << (one.ok ? "" : "  DIVERGED") << "\n";
    }
  }
  o << "(lanes: robots stepped side by side (how full their lanes were). cpu: process CPU time /\n"
       " (wall time x threads), 1 thread/2 threads; well below 1 means other processes took the\n"
       " cores and the figures understate this machine)\n";

  if (!r.lanes.empty()) {
    o << "\nthe same-shape batch, 1 thread, with fewer robots per register\n";
    for (const LaneRow& l : r.lanes)
      o << "  " << pad(name_of(l.simd), 8) << pad(std::to_string(l.lanes) + " lane" + (l.lanes == 1 ? "" : "s"), 9)
        << pad(rate(l.one_thread.median), 11, true) << "\n";
  }
  o << "\nnaive object-oriented baseline (the course notes' design, std::sin per spring), 1 thread\n";
  for (const Measurement& n : r.naive) o << "  " << pad(n.name, 20) << pad(rate(n.median), 11, true) << "\n";

  if (!r.ledger.empty()) {
    o << "\nthe energy ledger (springbok simulate), " << name_of(r.simd) << ", 1 thread\n";
    for (const LedgerRow& l : r.ledger)
      o << "  " << pad(l.scene, 20) << pad(rate(l.with_ledger.median), 11, true) << " with, "
        << pad(rate(l.without.median), 11, true) << " without: " << fmt("%.0f%%", 100 * l.cost)
        << " of a step, " << fmt("%.1fx", l.vs_naive) << " naive\n";
  }
  if (!r.features.empty()) {
    o << "\nfeature costs: 10x10x10 lattice, " << name_of(r.simd) << ", 1 thread, relative to all on\n";
    for (const auto& f : r.features)
      o << "  " << pad(f.description, 48) << pad(rate(f.measurement.median), 11, true)
        << pad(fmt("%.2f", f.rate_vs_all_on), 7, true) << pad(fmt("%.2f", f.time_vs_all_on), 7, true)
        << (f.measurement.ok ? "" : "  DIVERGED") << "\n";
  }
  o << "\n10x10x10 lattice beside a process spinning on core 0, " << name_of(r.simd) << "\n";
  if (!r.busy_core) o << "  (the busy process could not be started)\n";
  for (const LoadRow& l : r.under_load)
    o << "  " << pad(l.threads + (l.threads == "default" ? " threads" : " thread" + std::string(l.threads == "1" ? "" : "s")), 18)
      << pad(rate(l.measurement.median), 11, true) << "   cpu " << fmt("%.2f", l.measurement.cpu_share_median)
      << "\n";

  if (!r.memory.empty()) {
    o << "\nmemory, bytes (vector capacity x element size) per mass and per spring\n"
      << pad("scene", 20) << pad("masses", 8, true) << pad("springs", 10, true) << pad("model/mass", 12, true)
      << pad("model/spring", 14, true) << pad("scratch/mass", 14, true) << pad("scratch/spring", 16, true)
      << pad("state/mass", 12, true) << pad("total", 12, true) << "\n";
    for (const auto& mr : r.memory) {
      const Footprint& f = mr.footprint;
      o << pad(mr.scene, 20) << pad(thousands(f.n_masses), 8, true) << pad(thousands(f.n_springs), 10, true)
        << pad(fmt("%.1f", f.model.per_mass), 12, true) << pad(fmt("%.1f", f.model.per_spring), 14, true)
        << pad(fmt("%.1f", f.scratch.per_mass), 14, true) << pad(fmt("%.1f", f.scratch.per_spring), 16, true)
        << pad(fmt("%.1f", f.state.per_mass), 12, true) << pad(thousands(f.total_bytes), 12, true) << "\n";
    }
  }

  o << "\ngoals\n";
  for (const Goal& g : r.goals)
    o << "  " << g.what << ": " << (g.measured.empty() ? "" : g.measured + "; ") << "goal " << g.target << ": "
      << g.verdict << "\n";

  const Machine& m = r.machine;
  o << "\nmachine   " << m.cpu << ", " << m.logical_cpus << " logical CPUs (OpenMP default "
    << m.omp_max_threads << " threads), CPU flags: " << m.cpu_flags << "\n"
    << "simd      " << available_simd_target_names() << " (default " << name_of(r.simd) << ")\n"
    << "os        " << m.os << "\n"
    << "compiler  " << m.compiler << "\n"
    << "build     " << version_line(r.simd) << ": " << m.build_flags << "\n"
    << "load      " << fmt("%.2f", r.load_before) << " before, " << fmt("%.2f", r.load_after)
    << " after (1-minute load average)\n"
    << "date      " << r.date << ", " << fmt("%.1f", r.total_wall_s) << " s\n";
  return o.str();
}

}  // namespace springbok::bench
