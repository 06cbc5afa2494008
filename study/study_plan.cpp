#include "study/study_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/model.hpp"
#include "core/simulation.hpp"
#include "core/stability.hpp"
#include "core/state.hpp"
#include "study/time_step.hpp"

namespace springbok::study {

namespace {

// dt_max, dt_max / 2, ... : a factor of two between points, every one a whole
// fraction of dt_max so that all runs sample the same instants
std::vector<double> halvings(double dt_max, int count) {
  std::vector<double> dts;
  for (int i = 0; i < count; ++i) dts.push_back(dt_max / std::pow(2.0, i));
  return dts;
}

// The largest omega_max along the scene's own run (its dt and integrator),
// sampled every millisecond: contact adds K_G only while nodes touch the
// ground, so the initial state of a dropped body does not see it.
class OmegaWatch final : public FrameObserver {
 public:
  void on_frame(const Model& model, const State& state, const LedgerSample&) override {
    largest = std::max(largest, max_natural_frequency(model, state));
  }
  double largest = 0.0;
};

double omega_along_run(const StudyScene& scene) {
  const Model model = build_model(scene.spec);
  State state = initial_state(scene.spec);
  OmegaWatch watch;
  RunOptions options;
  options.track_energy = false;
  options.observer = &watch;
  options.frame_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1e-3 / scene.spec.sim.dt)));
  run(model, state, options);
  return watch.largest;
}

}  // namespace

StudyPlan full_plan(const ModelSpec& walker) {
  StudyPlan p;
  // durations are whole multiples of the sample interval 3.2 ms; the walker
  // twice: over 0.32 s, before stick-slip has amplified rounding differences
  // into millimetres, and over 1.92 s, after
  p.work_scenes = {two_masses_scene(0.96), dropped_cube_scene(0.32), walking_scene(walker, 0.32, "walking_cube"),
                   walking_scene(walker, 1.92, "walking_cube_2s")};
  p.work.dts = halvings(3.2e-3, 9);          // 3.2 ms .. 12.5 us
  p.work.sample_dt = 3.2e-3;
  p.work.reference_dt = 3.2e-3 / 2048.0;     // 1.5625 us, 8x below the finest
  p.work.methods = study_integrators();
  p.work.repeats = 3;

  p.stability_scenes = {two_masses_scene(1.0), dropped_cube_scene(1.0), walking_scene(walker, 2.0)};
  p.stability_methods = study_integrators();

  p.fidelity.gaits = 100;
  p.fidelity.reference_dt = 1.25e-5;
  p.fidelity.dts = {2.5e-5, 5e-5, 1e-4, 2e-4, 4e-4, 8e-4};
  p.fidelity.repeats = 3;
  return p;
}

StudyPlan quick_plan(const ModelSpec& walker) {
  StudyPlan p;
  p.work_scenes = {two_masses_scene(0.32), dropped_cube_scene(0.32), walking_scene(walker, 0.48)};
  p.work.dts = halvings(1.6e-3, 5);          // 1.6 ms .. 0.1 ms
  p.work.sample_dt = 1.6e-3;
  p.work.reference_dt = 2.5e-5;
  p.work.methods = study_integrators();
  p.work.repeats = 1;

  p.stability_scenes = {two_masses_scene(0.2), dropped_cube_scene(0.4)};
  p.stability_methods = study_integrators();
  p.stability.resolution = 0.05;

  p.fidelity.gaits = 6;
  p.fidelity.reference_dt = 5e-5;
  p.fidelity.dts = {1e-4, 2e-4};
  p.fidelity.repeats = 1;
  p.fidelity.floor_noises = {1e-6};
  p.fidelity.floor_draws = 1;
  return p;
}

FitnessConfig quick_fitness() {
  FitnessConfig f;
  f.settle = 0.2;
  f.duration = 0.4;
  return f;
}

std::vector<StabilityEntry> run_stability(const StudyPlan& plan) {
  std::vector<StabilityEntry> out;
  for (const StudyScene& scene : plan.stability_scenes) {
    const Model model = build_model(scene.spec);
    const double omega_start = max_natural_frequency(model, initial_state(scene.spec));
    const double omega_run = scene.spec.ground.enabled ? omega_along_run(scene) : 0.0;
    // what dt = "auto" and the scene check use: K_G on every node, cables taut
    const double omega_bound =
        max_natural_frequency(model, initial_state(scene.spec), ContactStiffness::all_nodes);
    for (Integrator method : plan.stability_methods) {
      StabilityEntry e;
      e.row = largest_stable_dt(scene, method, plan.stability);
      e.omega_max = omega_start;
      e.theory = stability_limit(method, omega_start);
      if (omega_run > omega_start) {
        e.omega_contact = omega_run;
        e.theory_contact = stability_limit(method, omega_run);
      }
      e.omega_bound = omega_bound;
      e.theory_bound = stability_limit(method, omega_bound);
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace springbok::study
