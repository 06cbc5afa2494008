// The energy ledger of one run: E(t) + dissipated(t) - actuation(t) stays E(0).
// Each state's sample is put together from the springs' terms that the step's
// first force evaluation leaves in the scratch (core/lane_kernel.hpp: the
// spring pass has every length at hand), its masses' terms (left by the mass
// pass of symplectic Euler, which reads every mass of the state, or measured
// before the step, several masses per register: step_measures_masses), and the
// energy friction and damping removed during the steps. Drag, dashpot and actuation powers are integrated by the
// trapezoidal rule. A state's sample is thus complete one step after it; a
// frame, the end of the run or an integrator that leaves no terms has its
// springs measured on the spot, with the same formulas and sums, so the
// ledger is the same bits either way.
#pragma once

#include <string>

#include "core/energy.hpp"
#include "core/simulation.hpp"

namespace springbok {

class RunLedger {
 public:
  // Samples the initial state, measuring it with the scratch's kernels (a
  // scratch made with the ledger on).
  RunLedger(const Model& model, const State& state, const RunOptions& options, StepScratch& scratch);

  // Before a step from `state`.
  void before_step(const State& state, StepScratch& scratch);
  // After it (`state` is where it ended): takes the springs' terms of the state
  // it started from and the energy it dissipated. Returns why the run diverged
  // when the energy left its ledger, else an empty string.
  std::string after_step(const State& state, const StepScratch& scratch);
  // The current state's sample, complete (for a frame or the end of the run).
  const LedgerSample& sample_now(const State& state, StepScratch& scratch);
  // Work done on the springs between two steps by changing their rest lengths
  // or breathing (core/stepper.hpp): their energy's jump at the current state,
  // counted as actuation from the next sample on [J].
  void add_work(double joules) { pending_work_ += joules; }

  EnergyReport report() const;
  // RunResult::momentum_drift: NaN where momentum is not conserved.
  double momentum_drift() const;

 private:
  struct Pending {
    double t = -1.0;
    bool springs_measured = false;  // before the step (Verlet reusing its forces leaves no terms)
    bool masses_measured = false;   // before the step (the step does not measure them)
    MassLedger masses;
    SpringLedger springs;
  };
  // The sums of `state` in the scratch, measuring what it does not hold.
  Pending sums_of(const State& state, StepScratch& scratch) const;
  std::string close(const Pending& state);

  const Model& model_;
  const RunOptions& options_;
  double e0_ = 0.0, e_scale_ = 0.0, max_drift_ = 0.0, max_created_ = 0.0;
  double drag_power_ = 0.0, actuation_power_ = 0.0, dashpot_power_ = 0.0;  // of the last closed sample [W]
  double pending_work_ = 0.0;  // add_work's since the last closed sample [J]
  double stepped_ = 0.0;   // removed by friction and damping in the steps so far [J]
  double dragged_ = 0.0;   // removed by drag up to the last closed sample [J]
  double dashpotted_ = 0.0;  // removed by the springs' dashpots up to the last closed sample [J]
  double p0_[3] = {0.0, 0.0, 0.0};
  double momentum_scale_ = 0.0, momentum_deviation_ = 0.0;
  Pending start_;          // the state the current step started from
  std::string frame_cause_;  // a divergence found closing a frame's state, for the next after_step
  LedgerSample last_;      // the last closed sample
};

}  // namespace springbok
