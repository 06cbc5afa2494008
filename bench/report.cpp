#include "bench/report.hpp"

#include <cstdio>
#include <sstream>

namespace springbok::bench {

namespace {

using nlohmann::json;

json measurement_json(const Measurement& m) {
  return {{"name", m.name},       {"springs", m.springs}, {"sim_seconds", m.sim_seconds},
          {"median", m.median},   {"min", m.min},         {"max", m.max},
          {"rates", m.rates},     {"wall_s", m.wall_s},   {"cpu_share", m.cpu_share},
          {"cpu_share_median", m.cpu_share_median},       {"threads", m.threads},
          {"resized", m.resized},
          {"ok", m.ok},           {"cause", m.cause}};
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

std::string rate(double r) { return fmt("%.1f M/s", r / 1e6); }

std::string thousands(std::size_t n) {
  std::string s = std::to_string(n), out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

std::string pad(std::string s, std::size_t width, bool right = false) {
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

// (max - min) / median of the trials, in percent
std::string spread(const Measurement& m) {
  return m.median > 0.0 ? fmt("%.0f%%", 100.0 * (m.max - m.min) / m.median) : "-";
}

}  // namespace

json to_json(const Report& r) {
  json j;
  j["format"] = "springbok-bench-1";
  j["date"] = r.date;
  j["unit"] = "spring evaluations per second (springs x steps / wall s)";
  j["physics"] =
      "symplectic Euler, dt 1e-4, double; ground (K_G 1e5) with friction (mu_s 1, mu_k 0.8), "
      "breathing (b in [0.05, 0.15], varied phases), damping 0.999, gravity";
  j["options"] = {{"trials", r.options.trials},
                  {"target_trial_s", r.options.target_trial_s},
                  {"statistic", "median of interleaved trials"}};
  const Machine& m = r.machine;
  j["machine"] = {{"cpu", m.cpu},
                  {"logical_cpus", m.logical_cpus},
                  {"omp_max_threads", m.omp_max_threads},
                  {"simd", m.cpu_flags},
                  {"compiler", m.compiler},
                  {"build_type", m.build_type},
                  {"build_flags", m.build_flags},
                  {"os", m.os},
                  {"load_before", r.load_before},
                  {"load_after", r.load_after}};
  j["total_wall_s"] = r.total_wall_s;
  j["rows"] = json::array();
  for (const auto& row : r.rows) {
    json jr = {{"scene", row.scene},
               {"springs", row.springs},
               {"masses", row.masses},
               {"models", row.models},
               {"one_thread", measurement_json(row.one_thread)},
               {"target", {{"min_rate_1t", row.target.min_rate_1t}}},
               {"pass_rate", row.pass_rate},
               {"pass", row.pass()}};
    if (row.has_two_threads) {
      jr["two_threads"] = measurement_json(row.two_threads);
      jr["speedup"] = row.speedup;
      jr["target"]["min_speedup"] = row.target.min_speedup;
      jr["pass_speedup"] = row.pass_speedup;
    }
    j["rows"].push_back(jr);
  }
  j["features"] = json::array();
  for (const auto& f : r.features)
    j["features"].push_back({{"variant", f.variant},
                             {"description", f.description},
                             {"springs", f.springs},
                             {"measurement", measurement_json(f.measurement)},
                             {"rate_vs_all_on", f.rate_vs_all_on},
                             {"time_vs_all_on", f.time_vs_all_on}});
  j["baseline"] = json::array();
  for (const auto& b : r.baseline)
    j["baseline"].push_back({{"scene", b.scene},
                             {"springs", b.springs},
                             {"springbok", measurement_json(b.springbok)},
                             {"naive", measurement_json(b.naive)},
                             {"ratio", b.ratio},
                             {"target_ratio", b.target_ratio},
                             {"pass", b.pass}});
  j["memory"] = json::array();
  for (const auto& mr : r.memory) {
    const Footprint& f = mr.footprint;
    json jm = {{"scene", mr.scene},
               {"masses", f.n_masses},
               {"springs", f.n_springs},
               {"model", bytes_json(f.model)},
               {"scratch", bytes_json(f.scratch)},
               {"state", bytes_json(f.state)},
               {"total_bytes", f.total_bytes}};
    j["memory"].push_back(jm);
  }
  j["all_pass"] = r.all_pass();
  return j;
}

std::string to_text(const Report& r) {
  std::ostringstream o;
  o << "springbok bench: spring evaluations per second (springs x steps / wall s), median of "
    << r.options.trials << " interleaved trials of ~" << fmt("%.1f", r.options.target_trial_s)
    << " s each\n"
    << "symplectic Euler, dt 1e-4, double; ground with friction (mu_s 1, mu_k 0.8), breathing "
       "(varied phases), damping 0.999\n\n";

  o << pad("scene", 36) << pad("springs", 10, true) << pad("1 thread", 12, true)
    << pad("2 threads", 12, true) << pad("speed-up", 10, true) << "  " << pad("target", 22)
    << pad("spread", 9) << pad("cpu", 11) << "\n";
  for (const auto& row : r.rows) {
    const std::string springs = row.models > 1
                                    ? std::to_string(row.models) + " x " +
                                          thousands(row.springs / row.models)
                                    : thousands(row.springs);
    std::string target = ">= " + fmt("%.0f", row.target.min_rate_1t / 1e6) + " M/s";
    if (row.has_two_threads) target += ", >= " + fmt("%.1f", row.target.min_speedup) + "x";
    std::string mark = "pass";
    if (!row.pass()) {
      mark = "FAIL";
      if (!row.pass_rate) mark += " (1 thread)";
      if (!row.pass_speedup) mark += row.pass_rate ? " (speed-up)" : " (and speed-up)";
    }
    if (!row.one_thread.ok || (row.has_two_threads && !row.two_threads.ok)) mark += " DIVERGED";
    std::string sp = spread(row.one_thread);
    if (row.has_two_threads) sp += "/" + spread(row.two_threads);
    std::string cpu = fmt("%.2f", row.one_thread.cpu_share_median);
    if (row.has_two_threads) cpu += "/" + fmt("%.2f", row.two_threads.cpu_share_median);
    o << pad(row.scene, 36) << pad(springs, 10, true) << pad(rate(row.one_thread.median), 12, true)
      << pad(row.has_two_threads ? rate(row.two_threads.median) : "-", 12, true)
      << pad(row.has_two_threads ? fmt("%.2fx", row.speedup) : "-", 10, true) << "  "
      << pad(target, 22) << pad(sp, 9) << pad(cpu, 11) << mark << "\n";
  }
  o << "(1 thread/2 threads. spread: (max - min) / median of the trials. cpu: median of\n"
       " process CPU time / (wall time x threads); well below 1 means other processes took\n"
       " the cores during the trials and the figures understate this machine)\n\n";

  if (!r.features.empty()) {
    o << "feature costs: 10x10x10 lattice, 1 thread, relative to all on\n";
    o << pad("variant", 48) << pad("rate", 12, true) << pad("rate/all-on", 13, true)
      << pad("time/all-on", 13, true) << pad("cpu", 6, true) << "\n";
    for (const auto& f : r.features)
      o << pad(f.description, 48) << pad(rate(f.measurement.median), 12, true)
        << pad(fmt("%.2f", f.rate_vs_all_on), 13, true)
        << pad(fmt("%.2f", f.time_vs_all_on), 13, true)
        << pad(fmt("%.2f", f.measurement.cpu_share_median), 6, true)
        << (f.measurement.ok ? "" : "  DIVERGED") << "\n";
    o << "\n";
  }

  if (!r.baseline.empty()) {
    o << "naive object-oriented baseline (the course notes' design, std::sin per spring), 1 "
         "thread\n";
    o << pad("scene", 20) << pad("springs", 9, true) << pad("springbok", 12, true)
      << pad("naive", 12, true) << pad("ratio", 9, true) << "  " << pad("target", 10)
      << pad("cpu", 11) << "\n";
    for (const auto& b : r.baseline)
      o << pad(b.scene, 20) << pad(thousands(b.springs), 9, true)
        << pad(rate(b.springbok.median), 12, true) << pad(rate(b.naive.median), 12, true)
        << pad(fmt("%.1fx", b.ratio), 9, true) << "  "
        << pad(">= " + fmt("%.1f", b.target_ratio) + "x", 10)
        << pad(fmt("%.2f", b.springbok.cpu_share_median) + "/" +
                   fmt("%.2f", b.naive.cpu_share_median),
               11)
        << (b.pass ? "pass" : "FAIL")
        << "\n";
    o << "\n";
  }

  if (!r.memory.empty()) {
    o << "memory, bytes (vector capacity x element size): model and per-step scratch per mass and "
         "per spring, state per mass\n";
    o << pad("scene", 20) << pad("masses", 8, true) << pad("springs", 10, true)
      << pad("model/mass", 12, true) << pad("model/spring", 14, true)
      << pad("scratch/mass", 14, true) << pad("scratch/spring", 16, true)
      << pad("state/mass", 12, true) << pad("total", 12, true) << "\n";
    for (const auto& mr : r.memory) {
      const Footprint& f = mr.footprint;
      o << pad(mr.scene, 20) << pad(thousands(f.n_masses), 8, true)
        << pad(thousands(f.n_springs), 10, true) << pad(fmt("%.1f", f.model.per_mass), 12, true)
        << pad(fmt("%.1f", f.model.per_spring), 14, true)
        << pad(fmt("%.1f", f.scratch.per_mass), 14, true)
        << pad(fmt("%.1f", f.scratch.per_spring), 16, true)
        << pad(fmt("%.1f", f.state.per_mass), 12, true) << pad(thousands(f.total_bytes), 12, true)
        << "\n";
    }
    o << "\n";
  }

  const Machine& m = r.machine;
  o << "machine   " << m.cpu << ", " << m.logical_cpus << " logical CPUs (OpenMP default "
    << m.omp_max_threads << " threads), SIMD: " << m.cpu_flags << "\n"
    << "os        " << m.os << "\n"
    << "compiler  " << m.compiler << "\n"
    << "build     " << m.build_type << ": " << m.build_flags << "\n"
    << "load      " << fmt("%.2f", r.load_before) << " before, " << fmt("%.2f", r.load_after)
    << " after (1-minute load average)\n"
    << "date      " << r.date << ", " << fmt("%.1f", r.total_wall_s) << " s\n"
    << "verdict   " << (r.all_pass() ? "all targets met" : "some targets missed (FAIL above)")
    << "\n";
  return o.str();
}

}  // namespace springbok::bench
