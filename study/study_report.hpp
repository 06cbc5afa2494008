// The study's results as CSV files (what plot_study.py and docs/ACCURACY.md
// read) and as short text tables for the terminal.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "study/audit.hpp"
#include "study/fitness_fidelity.hpp"
#include "study/stability_study.hpp"
#include "study/work_precision.hpp"

namespace springbok::study {

// The theory beside a measured stability limit.
struct StabilityEntry {
  StabilityRow row;
  double omega_max = 0.0;        // at the scene's initial state [rad/s]
  double omega_contact = 0.0;    // largest along the scene's own run, contact included; 0: never above omega_max [rad/s]
  double theory = 0.0;           // stability_limit(method, omega_max) [s]
  double theory_contact = 0.0;   // stability_limit(method, omega_contact) [s]
  double omega_bound = 0.0;      // K_G on every node, every cable taut: the scene check's bound [rad/s]
  double theory_bound = 0.0;     // stability_limit(method, omega_bound) [s]
};

// work_precision.csv, orders.csv, references.csv
void write_work_precision(const WorkPrecisionResult& r, const std::filesystem::path& dir);
// stability.csv
void write_stability(const std::vector<StabilityEntry>& rows, const std::filesystem::path& dir);
// fidelity.csv, fidelity_gaits.csv
void write_fidelity(const FidelityResult& r, const std::filesystem::path& dir);
// audit.csv
void write_audit(const AuditReport& r, const std::filesystem::path& path);

void print_work_precision(const WorkPrecisionResult& r, std::ostream& out);
void print_stability(const std::vector<StabilityEntry>& rows, std::ostream& out);
void print_fidelity(const FidelityResult& r, const FidelityConfig& config, std::ostream& out);
void print_audit(const AuditReport& r, std::ostream& out);

}  // namespace springbok::study
