#include "study/study_report.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/step.hpp"
#include "study/csv_table.hpp"

namespace springbok::study {

namespace {

std::string name(Integrator i) { return std::string(integrator_name(i)); }

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

void write_work_precision(const WorkPrecisionResult& r, const std::filesystem::path& dir) {
  CsvTable points({"scene", "method", "dt", "status", "error", "wall_s", "force_evaluations", "steps", "cause"});
  for (const WorkPrecisionPoint& p : r.points) {
    points.add(p.scene).add(name(p.method)).add(p.dt).add(std::string(p.diverged ? "diverged" : "ok"));
    if (p.diverged)
      points.add(std::string("")).add(std::string(""));
    else
      points.add(p.error).add(p.wall_s);
    points.add(static_cast<double>(p.force_evaluations)).add(static_cast<double>(p.steps)).add(p.cause);
    points.end_row();
  }
  points.write(dir / "work_precision.csv");

  CsvTable orders({"scene", "method", "fitted", "order", "points", "dt_min", "dt_max", "r2"});
  for (const OrderRow& o : r.orders) {
    orders.add(o.scene).add(name(o.method)).add(std::string(o.fitted ? "yes" : "no"));
    if (o.fitted)
      orders.add(o.order).add(static_cast<double>(o.points)).add(o.dt_min).add(o.dt_max);
    else
      orders.add(std::string("")).add(static_cast<double>(o.points)).add(std::string("")).add(std::string(""));
    orders.add(o.r2).end_row();
  }
  orders.write(dir / "orders.csv");

  CsvTable refs({"scene", "reference", "floor"});
  for (const SceneReference& s : r.references) refs.add(s.scene).add(s.kind).add(s.floor).end_row();
  refs.write(dir / "references.csv");
}

void write_stability(const std::vector<StabilityEntry>& rows, const std::filesystem::path& dir) {
  CsvTable t({"scene", "method", "measured_dt", "unstable_dt", "stable_everywhere", "unstable_everywhere", "omega_max",
              "theory_dt", "omega_contact", "theory_contact_dt", "omega_bound", "theory_bound_dt", "runs", "why"});
  for (const StabilityEntry& e : rows) {
    t.add(e.row.scene).add(name(e.row.method)).add(e.row.measured).add(e.row.unstable);
    t.add(std::string(e.row.stable_everywhere ? "yes" : "no")).add(std::string(e.row.unstable_everywhere ? "yes" : "no"));
    t.add(e.omega_max).add(e.theory).add(e.omega_contact).add(e.theory_contact).add(e.omega_bound).add(e.theory_bound);
    t.add(static_cast<double>(e.row.runs)).add(e.row.why).end_row();
  }
  t.write(dir / "stability.csv");
}

void write_fidelity(const FidelityResult& r, const std::filesystem::path& dir) {
  CsvTable t({"dt", "noise", "spearman", "median_rel_error", "invalid", "wall_s", "within"});
  t.add(r.reference_dt).add(0.0).add(1.0).add(0.0).add(static_cast<double>(r.reference_invalid)).add(r.reference_wall_s);
  t.add(std::string("reference")).end_row();
  for (const FidelityRow& row : r.floor) {
    t.add(row.dt).add(row.noise).add(row.spearman).add(row.median_rel_error).add(static_cast<double>(row.invalid)).add(row.wall_s);
    t.add(std::string("floor")).end_row();
  }
  for (const FidelityRow& row : r.rows) {
    t.add(row.dt).add(0.0).add(row.spearman).add(row.median_rel_error).add(static_cast<double>(row.invalid)).add(row.wall_s);
    t.add(std::string(row.within ? "yes" : "no")).end_row();
  }
  t.write(dir / "fidelity.csv");

  std::vector<std::string> header{"gait", "reference"};
  for (const FidelityRow& row : r.rows) header.push_back(fmt("dt=%g", row.dt));
  CsvTable g(header);
  for (std::size_t i = 0; i < r.reference.size(); ++i) {
    g.add(static_cast<double>(i)).add(r.reference[i]);
    for (const auto& column : r.fitness) g.add(column[i]);
    g.end_row();
  }
  g.write(dir / "fidelity_gaits.csv");
}

void write_audit(const AuditReport& r, const std::filesystem::path& path) {
  CsvTable t({"check", "what", "valid", "fitness", "spread_lo", "spread_hi", "change", "relative", "holds", "verdict"});
  t.add(std::string("baseline")).add(std::string("the robot as given")).add(std::string(r.baseline_valid ? "yes" : "no"));
  t.add(r.baseline).add(r.baseline).add(r.baseline).add(0.0).add(0.0).add(std::string("")).add(r.baseline_cause).end_row();
  for (const AuditCheck& c : r.checks) {
    t.add(c.name).add(c.what).add(std::string(c.valid ? "yes" : "no")).add(c.fitness).add(c.spread_lo).add(c.spread_hi);
    t.add(c.change).add(c.relative).add(std::string(c.holds ? "yes" : "no")).add(c.verdict).end_row();
  }
  t.write(path);
}

void print_work_precision(const WorkPrecisionResult& r, std::ostream& out) {
  out << "work-precision: observed order (least squares over the asymptotic range)\n";
  for (const SceneReference& s : r.references)
    out << "  " << s.scene << ": reference " << s.kind << ", its own error " << fmt("%.2e", s.floor) << " m\n";
  for (const OrderRow& o : r.orders) {
    out << "  " << o.scene << std::string(14 - std::min<std::size_t>(13, o.scene.size()), ' ') << name(o.method)
        << std::string(18 - std::min<std::size_t>(17, name(o.method).size()), ' ');
    if (o.fitted)
      out << fmt("%5.2f", o.order) << "  over dt " << fmt("%.3g", o.dt_min) << " .. " << fmt("%.3g", o.dt_max) << " ("
          << o.points << " points, r2 " << fmt("%.3f", o.r2) << ")\n";
    else if (o.points >= 3 && o.r2 < kMinOrderR2)
      out << "  -    no power law over the range (r2 " << fmt("%.2f", o.r2) << ")\n";
    else if (o.points >= 3)
      out << "  -    no convergence: the error grows as dt shrinks (slope " << fmt("%.2f", o.order) << ")\n";
    else
      out << "  -    fewer than three points between the reference's error and a tenth of the scene's size\n";
  }
}

void print_stability(const std::vector<StabilityEntry>& rows, std::ostream& out) {
  out << "stability: largest stable dt (bisection) vs stability_limit(method, omega_max)\n";
  for (const StabilityEntry& e : rows) {
    out << "  " << e.row.scene << std::string(14 - std::min<std::size_t>(13, e.row.scene.size()), ' ')
        << name(e.row.method) << std::string(18 - std::min<std::size_t>(17, name(e.row.method).size()), ' ');
    if (e.row.stable_everywhere)
      out << "stable up to " << fmt("%.3g", e.row.measured) << " s (the largest tried)";
    else if (e.row.unstable_everywhere)
      out << "unstable down to " << fmt("%.3g", e.row.unstable) << " s";
    else
      out << "measured " << fmt("%.4g", e.row.measured) << " s";
    if (e.omega_max > 0.0) {
      out << "   theory " << fmt("%.4g", e.theory) << " s (omega_max " << fmt("%.4g", e.omega_max) << ")";
      if (e.theory > 0.0 && std::isfinite(e.theory) && e.row.measured > 0.0)
        out << " ratio " << fmt("%.3f", e.row.measured / e.theory);
    }
    if (e.omega_contact > 0.0)
      out << "   in contact " << fmt("%.4g", e.theory_contact) << " s (omega " << fmt("%.4g", e.omega_contact) << ")";
    if (e.omega_contact > 0.0 && e.theory_contact > 0.0 && std::isfinite(e.theory_contact) && e.row.measured > 0.0)
      out << " ratio " << fmt("%.3f", e.row.measured / e.theory_contact);
    out << "\n";
  }
}

void print_fidelity(const FidelityResult& r, const FidelityConfig& config, std::ostream& out) {
  out << "fitness fidelity: " << r.reference.size() << " random gaits, reference dt " << fmt("%g", r.reference_dt)
      << " s (" << r.reference_invalid << " invalid, batch " << fmt("%.2f", r.reference_wall_s) << " s)\n";
  for (std::size_t d = 0; d < r.floor.size(); ++d)
    out << "  chaos floor: the reference with " << fmt("%g", r.floor[d].noise) << " noise on its springs: spearman "
        << fmt("%.4f", r.floor[d].spearman) << ", median rel. error " << fmt("%.3e", r.floor[d].median_rel_error) << "\n";
  out << "  dt [s]     spearman  median rel. error  invalid  wall [s]  within bounds\n";
  for (const FidelityRow& row : r.rows)
    out << "  " << fmt("%-9.3g", row.dt) << "  " << fmt("%8.4f", row.spearman) << "  " << fmt("%17.3e", row.median_rel_error)
        << "  " << fmt("%7.0f", row.invalid) << "  " << fmt("%8.3f", row.wall_s) << "  " << (row.within ? "yes" : "no")
        << "\n";
  if (r.chosen_dt > 0.0)
    out << "  evolution default: dt = " << fmt("%g", r.chosen_dt) << " s (spearman >= " << config.min_correlation
        << ", median rel. error <= " << config.max_median_error << "), " << fmt("%.2f", r.speedup_wall)
        << "x the wall time of dt = " << fmt("%g", config.baseline_dt) << " s (" << fmt("%.2f", r.speedup_steps)
        << "x fewer steps)\n";
  else
    out << "  no dt of the sweep keeps spearman >= " << config.min_correlation << " and median rel. error <= "
        << config.max_median_error << "\n";
  if (r.floor_dt > 0.0)
    out << "  indistinguishable from the chaos floor (spearman >= " << fmt("%.4f", r.floor_spearman_bound)
        << ", median rel. error <= " << fmt("%.3e", r.floor_median_bound) << ", two standard errors) up to dt = " << fmt("%g", r.floor_dt) << " s: "
        << fmt("%.2f", r.floor_speedup_wall) << "x the wall time of dt = " << fmt("%g", config.baseline_dt) << " s ("
        << fmt("%.2f", r.floor_speedup_steps) << "x fewer steps)\n";
}

void print_audit(const AuditReport& r, std::ostream& out) {
  out << "baseline          " << (r.baseline_valid ? fmt("%.4f m", r.baseline) : "diverged: " + r.baseline_cause) << "\n";
  for (const AuditCheck& c : r.checks) {
    out << c.name << std::string(18 - std::min<std::size_t>(17, c.name.size()), ' ');
    if (c.valid) {
      out << fmt("%.4f m", c.fitness);
      if (c.draws.size() > 1) out << " (median; " << fmt("%.4f", c.spread_lo) << " .. " << fmt("%.4f", c.spread_hi) << ")";
      out << "  change " << fmt("%+.4f m", c.change) << " " << fmt("%+.1f%%", 100.0 * c.relative);
    }
    out << "\n  " << c.what << "\n  " << c.verdict << "\n";
  }
  out << (r.failed == 0 ? "verdict: every check holds\n"
                        : "verdict: " + std::to_string(r.failed) + " of " + std::to_string(r.checks.size()) +
                              " checks fail\n");
}

}  // namespace springbok::study
