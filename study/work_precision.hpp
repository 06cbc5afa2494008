// Work-precision: for each integrator and a geometric sweep of dt, the error
// against a reference solution, the wall time and the force evaluations it
// cost, and the observed order of convergence over the asymptotic range.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/model_spec.hpp"
#include "study/study_scenes.hpp"

namespace springbok::study {

struct WorkPrecisionConfig {
  std::vector<double> dts;               // the sweep [s]; each a whole fraction of sample_dt
  double sample_dt = 0.0;                // trajectory errors are taken every sample_dt [s]
  double reference_dt = 0.0;             // RK4 reference (scenes without an analytic solution) [s]
  std::vector<Integrator> methods;
  int repeats = 3;                       // timed runs per point; the median is kept
};

struct WorkPrecisionPoint {
  std::string scene;
  Integrator method = Integrator::symplectic_euler;
  double dt = 0.0;                       // [s]
  bool diverged = false;
  std::string cause;                     // why it diverged
  double error = 0.0;                    // [m], see ErrorMeasure
  double wall_s = 0.0;                   // median over the repeats [s]
  std::uint64_t force_evaluations = 0;   // as counted by step()
  std::uint64_t steps = 0;
};

struct OrderRow {
  std::string scene;
  Integrator method = Integrator::symplectic_euler;
  bool fitted = false;                   // false: fewer than three points in range, no power law, or slope <= 0
  double order = 0.0;                    // the slope, also when not fitted (0 below three points)
  double r2 = 0.0;                       // of the log-log line; below kMinOrderR2 it is not an order
  std::size_t points = 0;
  double dt_min = 0.0, dt_max = 0.0;     // the range fitted [s]
};

struct SceneReference {
  std::string scene;
  std::string kind;                      // "analytic" or "rk4 dt=..."
  double floor = 0.0;                    // error of the reference itself (vs half its dt) [m]
};

struct WorkPrecisionResult {
  std::vector<WorkPrecisionPoint> points;
  std::vector<OrderRow> orders;
  std::vector<SceneReference> references;
};

WorkPrecisionResult run_work_precision(const std::vector<StudyScene>& scenes, const WorkPrecisionConfig& config);

// The asymptotic range of one method's sweep: converged points (not
// diverged) whose error is above 10x the reference's own error and below a
// tenth of the scene's scale; the observed order is the least-squares slope
// there, if at least three points are in range, the line explains
// kMinOrderR2 of their log error (a scatter is not an order) and the slope is
// positive (an error growing as dt shrinks is not convergence). Exposed for tests.
inline constexpr double kMinOrderR2 = 0.9;
OrderRow fit_asymptotic_order(const std::vector<WorkPrecisionPoint>& sweep, double floor, double scale);

}  // namespace springbok::study
