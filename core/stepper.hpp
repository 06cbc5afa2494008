// A model stepped a step at a time with run()'s divergence checks:
//  - StepLoop is the body of run()'s loop (core/simulation.cpp): one step on
//    the chosen kernels and thread count, the bounds, the energy ledger;
//  - Stepper owns a model, its state and a StepLoop over them, for a
//    controller that changes the springs' rest lengths and breathing between
//    its calls (python/simulation_binding.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/lane_view.hpp"
#include "core/ledger.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "core/thread_choice.hpp"

namespace springbok {

class StepLoop {
 public:
  // Steps `model` from `state` under `options`; all three outlive the loop.
  // The divergence bounds are those of the state it starts from, as is the
  // ledger's E(0) (with options.track_energy).
  StepLoop(const Model& model, State& state, const RunOptions& options);

  // One step, then its checks: why it diverged, or empty.
  std::string step();

  // The ledger's sample of the current state; zeros without the ledger.
  const LedgerSample& sample();

  // Around a change of the model's springs between steps: the springs' energy
  // at the current state before it (0 without the ledger) [J], then
  // springs_changed with that figure, which the ledger counts as work done.
  double spring_energy();
  void springs_changed(double energy_before);

  const RunLedger* ledger() const { return ledger_ ? &*ledger_ : nullptr; }
  SimdTarget simd() const;
  std::uint64_t steps() const { return steps_; }
  std::uint64_t force_evaluations() const { return force_evaluations_; }
  int threads() const;  // the OpenMP threads most steps ran on

 private:
  const Model& model_;
  State& state_;
  const LaneView view_;
  StepScratch scratch_;
  const RunBounds bounds_;
  // a large model's threads: as many as asked, or by default whichever of one
  // and all is stepping faster (core/thread_choice.hpp); a small model's: one
  const bool adaptive_;
  ThreadChoice choice_;
  const int fixed_threads_;
  std::uint64_t steps_ = 0, steps_on_more_ = 0, force_evaluations_ = 0;
  const bool track_energy_;
  std::optional<RunLedger> ledger_;
  const LedgerSample no_ledger_;
};

class Stepper {
 public:
  // `springs` are those the model was built from (the spec's), kept to be
  // changed and read back. options.observer, frame_every and progress are
  // not used.
  Stepper(Model model, State state, std::vector<SpringSpec> springs, const RunOptions& options);
  Stepper(const Stepper&) = delete;  // the loop refers to the members
  Stepper& operator=(const Stepper&) = delete;

  // n steps, or fewer when one diverges (or options.stop is set); none once
  // diverged. Returns diverged() afterwards.
  bool step(std::uint64_t n);

  // The springs become `springs` where `changed` says (core/model.hpp
  // set_springs, which throws before changing anything): the next step sees them.
  void set_springs(std::vector<SpringSpec> springs, std::span<const std::size_t> changed);

  const Model& model() const { return model_; }
  const State& state() const { return state_; }
  const std::vector<SpringSpec>& springs() const { return springs_; }
  bool diverged() const { return !cause_.empty(); }
  const std::string& cause() const { return cause_; }  // why it diverged; empty while it has not
  std::uint64_t steps() const { return loop_.steps(); }
  SimdTarget simd() const { return loop_.simd(); }
  // The energy of the current state; with the ledger, also what was dissipated
  // and done by actuation since the start.
  LedgerSample energy();
  bool tracks_energy() const { return loop_.ledger() != nullptr; }

 private:
  const RunOptions options_;
  Model model_;
  State state_;
  std::vector<SpringSpec> springs_;
  StepLoop loop_;
  std::string cause_;
};

}  // namespace springbok
