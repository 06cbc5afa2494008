#include "study/stability_study.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/energy.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "study/time_step.hpp"

namespace springbok::study {

namespace {

// The largest total energy seen, at every step.
class EnergyWatch final : public FrameObserver {
 public:
  void on_frame(const Model& model, const State& state, const LedgerSample&) override {
    const double e = energy_terms(model, state).total();
    if (first_) {
      start = e;
      first_ = false;
    }
    largest = std::max(largest, e);
  }
  double start = 0.0, largest = -std::numeric_limits<double>::infinity();

 private:
  bool first_ = true;
};

}  // namespace

StabilityProbe probe_stability(const StudyScene& scene, Integrator method, double dt, const StabilityConfig& config) {
  ModelSpec spec = at_time_step(scene.spec, dt);
  spec.sim.integrator = method;
  const Model model = build_model(spec);
  State state = initial_state(spec);
  EnergyWatch watch;
  RunOptions options;
  options.track_energy = false;
  options.observer = &watch;
  options.frame_every = 1;
  const RunResult r = run(model, state, options);
  StabilityProbe p;
  const double scale = std::max(std::abs(watch.start), 1e-300);
  p.max_energy_ratio = watch.largest / scale;
  if (r.status == RunStatus::diverged) {
    p.why = "diverged: " + r.cause;
  } else if (!(p.max_energy_ratio <= config.energy_factor)) {
    std::ostringstream why;
    why << "energy reached " << p.max_energy_ratio << " x its start";
    p.why = why.str();
  } else {
    p.stable = true;
  }
  return p;
}

StabilityRow largest_stable_dt(const StudyScene& scene, Integrator method, const StabilityConfig& config) {
  StabilityRow row;
  row.scene = scene.name;
  row.method = method;
  auto probe = [&](double dt) {
    ++row.runs;
    return probe_stability(scene, method, dt, config);
  };

  // 1. bracket: double from dt_start while stable, halve while unstable
  double stable = 0.0, unstable = 0.0;
  std::string why;
  double dt = config.dt_start;
  StabilityProbe p = probe(dt);
  if (p.stable) {
    stable = dt;
    while (unstable == 0.0) {
      dt *= 2.0;
      if (dt > config.dt_max) {
        row.stable_everywhere = true;
        row.measured = stable;
        return row;
      }
      p = probe(dt);
      (p.stable ? stable : unstable) = dt;
      if (!p.stable) why = p.why;
    }
  } else {
    unstable = dt;
    why = p.why;
    while (stable == 0.0) {
      dt /= 2.0;
      if (dt < config.dt_min) {
        row.unstable_everywhere = true;
        row.unstable = unstable;
        row.why = why;
        return row;
      }
      p = probe(dt);
      if (p.stable) {
        stable = dt;
      } else {
        unstable = dt;
        why = p.why;
      }
    }
  }

  // 2. bisect, geometrically: the limits of interest span decades
  while (unstable / stable > 1.0 + config.resolution) {
    const double mid = std::sqrt(stable * unstable);
    p = probe(mid);
    if (p.stable) {
      stable = mid;
    } else {
      unstable = mid;
      why = p.why;
    }
  }
  row.measured = stable;
  row.unstable = unstable;
  row.why = why;
  return row;
}

}  // namespace springbok::study
