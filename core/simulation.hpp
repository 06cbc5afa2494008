// Runs a model for its duration: steps, the energy ledger, divergence checks and
// frames for an observer (a trajectory writer, say). The physics is in step.hpp.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "core/energy.hpp"
#include "core/model_spec.hpp"
#include "core/simd_target.hpp"

namespace springbok {

struct Model;
struct State;
struct StepScratch;

// ok: the run reached its duration; diverged: it left its bounds (RunResult::cause);
// interrupted: RunOptions::stop was set before it got there.
enum class RunStatus { ok, diverged, interrupted };

// "ok", "diverged", "interrupted": the one name table of the statuses.
std::string_view run_status_name(RunStatus status);

// The ledger at one instant: E(t) + dissipated(t) - actuation(t) stays E(0).
struct LedgerSample {
  double t = 0.0;              // [s]
  EnergyTerms terms;           // [J]
  double dissipated = 0.0;     // by damping, drag and friction since the start [J]
  double actuation = 0.0;      // work done by breathing springs since the start [J]
};

class FrameObserver {
 public:
  virtual ~FrameObserver() = default;
  // Called for the initial state and then every RunOptions::frame_every steps.
  virtual void on_frame(const Model& model, const State& state, const LedgerSample& ledger) = 0;
};

inline constexpr std::uint64_t kProgressSteps = 4096;

struct RunOptions {
  bool track_energy = true;           // keep the energy ledger (core/ledger.hpp)
  std::uint64_t frame_every = 0;      // 0: no frames
  FrameObserver* observer = nullptr;
  // called with the simulated time every kProgressSteps steps (a progress bar, say)
  std::function<void(double t)> progress;
  std::uint64_t parallel_min_springs = 10000;  // OpenMP inside the model from this size
  // for such a model; 0: one or OpenMP's default, whichever steps faster as the
  // run goes (core/thread_choice.hpp)
  int threads = 0;
  std::optional<SimdTarget> simd = std::nullopt;  // the kernels' target; empty: default_simd_target()
  // divergence: a node farther than max_distance from where the model started
  // (plus its initial radius), or faster than max_speed, or total energy off by
  // more than max_energy_factor times the energy scale of the run
  double max_distance = 1000.0;       // [m]
  double max_speed = 1.0e4;           // [m/s]
  double max_energy_factor = 1.0e3;   // [-]
  // where the ledger is kept: a run whose integrator made more energy than this
  // fraction of the run's work (EnergyReport::max_created) counts as diverged
  // too. Healthy runs of every scene and integrator at dt = 1e-4 make at most
  // 3.3%; the walking cube at 93% of its stability limit makes 52%, and at
  // 1.2 times it 123 times its work while staying within its bounds.
  double max_energy_created = 0.25;   // [-]
  // read after every step: once it is true the run ends there, interrupted
  // (a signal handler's flag, say); null: never
  const std::atomic<bool>* stop = nullptr;
};

struct EnergyReport {
  double initial = 0.0, final = 0.0;  // E(0), E(t_end) [J]
  double max_rel_drift = 0.0;         // max_t |E + dissipated - actuation - E(0)| / |E(0)|
  // max_t (E + dissipated - actuation - E(0)) / (|E(0)| + dissipated + |actuation|):
  // energy the integrator made, for the work the run did (RunOptions::max_energy_created)
  double max_created = 0.0;
  double dissipated = 0.0, actuation = 0.0;  // [J]
};

struct RunResult {
  RunStatus status = RunStatus::ok;
  std::string cause;                  // why it diverged, or where it was interrupted
  double t_end = 0.0;                 // [s]
  std::uint64_t steps = 0;
  std::uint64_t force_evaluations = 0;
  Vec3 com_start{}, com_end{};        // [m]
  double displacement = 0.0;          // horizontal distance of the centre of mass [m]
  EnergyReport energy;                // zeros unless track_energy
  // max_t |P(t) - P(0)| / max_t sum m|v| (0 if at rest); measured only where
  // momentum is conserved (Features::conserves_momentum), else NaN
  double momentum_drift = 0.0;
  int threads = 1;                    // OpenMP threads most of the model's steps ran on
  SimdTarget simd = SimdTarget::scalar;  // the kernels' target
  // robots stepped side by side with this one, itself included (1: alone), and
  // how full of real springs their lanes were (core/lane_group.hpp)
  std::size_t lanes = 1;
  double lane_fill = 1.0;
  double wall_s = 0.0;
  double spring_evals_per_s = 0.0;    // springs x steps / wall time
};

// Where a run lets the model go before it counts as diverged: every node within
// options.max_distance plus the model's initial radius of the centre of mass it
// started from, no node faster than options.max_speed.
struct RunBounds {
  Vec3 origin{};         // [m]
  double radius2 = 0.0;  // [m^2]
  double speed2 = 0.0;   // [m^2/s^2]
};
RunBounds run_bounds(const Model& model, const State& state, const RunOptions& options);

// Empty when every node of the state is within the bounds; otherwise what went
// wrong, at which mass and when: the cause a diverged run reports.
std::string check_bounds(const Model& model, const State& state, const RunBounds& bounds);

// The bounds of the robot in lane `lane` of a scratch (core/scratch.hpp).
void set_bounds(StepScratch& scratch, std::size_t lane, const RunBounds& bounds);

// The steps a run of the model makes: duration / dt, rounded.
std::uint64_t run_steps(const Model& model);

// Fills what a run reports of its end: time, steps, centre of mass and
// displacement from r.com_start, wall time and throughput.
void finish_result(const Model& model, const State& state, std::uint64_t steps, double wall_s,
                   RunResult& r);

// Runs from the state's current time for model.sim.duration and leaves the final
// state in `state` (when diverged: the state of the step that was caught).
RunResult run(const Model& model, State& state, const RunOptions& options = {});

}  // namespace springbok
