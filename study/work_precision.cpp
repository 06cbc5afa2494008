#include "study/work_precision.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/model.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "study/statistics.hpp"
#include "study/time_step.hpp"

namespace springbok::study {

namespace {

// Positions at every sample time, x y z per node, one row per sample.
class Sampler final : public FrameObserver {
 public:
  void on_frame(const Model&, const State& st, const LedgerSample&) override {
    auto& row = rows.emplace_back();
    row.reserve(3 * st.size());
    for (std::size_t i = 0; i < st.size(); ++i) {
      row.push_back(st.x[i]);
      row.push_back(st.y[i]);
      row.push_back(st.z[i]);
    }
  }
  std::vector<std::vector<double>> rows;
};

struct Solution {
  RunResult result;
  std::vector<std::vector<double>> samples;
};

std::uint64_t steps_between(double interval, double dt) {
  const double n = interval / dt;
  const auto whole = static_cast<std::uint64_t>(std::llround(n));
  if (whole == 0 || std::abs(n - static_cast<double>(whole)) > 1e-9 * n) {
    std::ostringstream msg;
    msg << "dt = " << dt << " s does not divide the sample interval " << interval << " s";
    throw std::invalid_argument(msg.str());
  }
  return whole;
}

Solution solve(const StudyScene& scene, Integrator method, double dt, double sample_dt) {
  ModelSpec spec = at_time_step(scene.spec, dt);
  spec.sim.integrator = method;
  const Model model = build_model(spec);
  State state = initial_state(spec);
  Sampler sampler;
  RunOptions options;
  options.track_energy = false;  // as evolution runs; the ledger would cost a pass per step
  options.observer = &sampler;
  options.frame_every = steps_between(sample_dt, dt);
  Solution s;
  s.result = run(model, state, options);
  s.samples = std::move(sampler.rows);
  return s;
}

double max_distance(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
  double worst = 0.0;
  const std::size_t rows = std::min(a.size(), b.size());
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t i = 0; i + 2 < a[r].size(); i += 3)
      worst = std::max(worst, std::hypot(a[r][i] - b[r][i], a[r][i + 1] - b[r][i + 1], a[r][i + 2] - b[r][i + 2]));
  return worst;
}

double error_between(const StudyScene& scene, const Solution& run, const Solution& reference) {
  if (scene.measure == ErrorMeasure::displacement)
    return std::abs(run.result.displacement - reference.result.displacement);
  return max_distance(run.samples, reference.samples);
}

// The exact solution of the two-mass scene, sampled like a run.
Solution analytic_solution(const StudyScene& scene, double sample_dt) {
  Solution s;
  const auto samples = static_cast<std::size_t>(std::llround(scene.spec.sim.duration / sample_dt));
  for (std::size_t k = 0; k <= samples; ++k) {
    const auto x = two_masses_exact(scene.spec, static_cast<double>(k) * sample_dt);
    const auto& m = scene.spec.masses;
    s.samples.push_back({x[0], m[0].position[1], m[0].position[2], x[1], m[1].position[1], m[1].position[2]});
  }
  return s;
}

// Round-off over ~1e5 steps of positions of order 0.1 m: below this an
// analytic comparison measures the arithmetic, not the method.
constexpr double kAnalyticFloor = 1e-12;  // [m]

}  // namespace

OrderRow fit_asymptotic_order(const std::vector<WorkPrecisionPoint>& sweep, double floor, double scale) {
  OrderRow row;
  if (!sweep.empty()) {
    row.scene = sweep.front().scene;
    row.method = sweep.front().method;
  }
  std::vector<double> dt, err;
  for (const WorkPrecisionPoint& p : sweep) {
    if (p.diverged || !(p.error > 10.0 * floor) || !(p.error < 0.1 * scale)) continue;
    dt.push_back(p.dt);
    err.push_back(p.error);
  }
  if (dt.size() < 3) return row;
  const OrderFit fit = fit_order(dt, err);
  row.r2 = fit.r2;
  row.points = fit.points;
  row.order = fit.order;
  if (fit.r2 < kMinOrderR2 || !(fit.order > 0.0)) return row;
  row.fitted = true;
  row.order = fit.order;
  row.points = fit.points;
  row.dt_min = *std::min_element(dt.begin(), dt.end());
  row.dt_max = *std::max_element(dt.begin(), dt.end());
  return row;
}

WorkPrecisionResult run_work_precision(const std::vector<StudyScene>& scenes, const WorkPrecisionConfig& config) {
  if (config.dts.empty() || config.methods.empty()) throw std::invalid_argument("work-precision: no dt or no method");
  if (!(config.sample_dt > 0.0)) throw std::invalid_argument("work-precision: sample_dt must be positive");
  if (config.repeats < 1) throw std::invalid_argument("work-precision: repeats must be at least 1");
  WorkPrecisionResult out;
  for (const StudyScene& scene : scenes) {
    // 1. the reference, and how far it is from its own half-resolution run
    Solution reference;
    SceneReference ref{scene.name, "analytic", kAnalyticFloor};
    if (scene.analytic) {
      reference = analytic_solution(scene, config.sample_dt);
    } else {
      reference = solve(scene, Integrator::rk4, config.reference_dt, config.sample_dt);
      const Solution coarser = solve(scene, Integrator::rk4, 2.0 * config.reference_dt, config.sample_dt);
      if (reference.result.status == RunStatus::diverged || coarser.result.status == RunStatus::diverged)
        throw std::runtime_error("work-precision: the reference run of " + scene.name + " diverged");
      std::ostringstream kind;
      kind << "rk4 dt=" << config.reference_dt;
      ref.kind = kind.str();
      ref.floor = error_between(scene, coarser, reference);
    }
    out.references.push_back(ref);

    // 2. the sweep
    for (Integrator method : config.methods) {
      std::vector<WorkPrecisionPoint> sweep;
      for (double dt : config.dts) {
        WorkPrecisionPoint p;
        p.scene = scene.name;
        p.method = method;
        p.dt = dt;
        const Solution s = solve(scene, method, dt, config.sample_dt);
        p.steps = s.result.steps;
        p.force_evaluations = s.result.force_evaluations;
        if (s.result.status == RunStatus::diverged) {
          p.diverged = true;
          p.cause = s.result.cause;
        } else {
          p.error = error_between(scene, s, reference);
          std::vector<double> walls{s.result.wall_s};
          for (int r = 1; r < config.repeats; ++r) walls.push_back(solve(scene, method, dt, config.sample_dt).result.wall_s);
          p.wall_s = median(walls);
        }
        sweep.push_back(p);
      }
      out.orders.push_back(fit_asymptotic_order(sweep, ref.floor, scene.scale));
      out.points.insert(out.points.end(), sweep.begin(), sweep.end());
    }
  }
  return out;
}

}  // namespace springbok::study
