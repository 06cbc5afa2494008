#include "core/stepper.hpp"

#include <chrono>
#include <omp.h>
#include <utility>

#include "core/energy.hpp"
#include "core/lane_kernel.hpp"
#include "core/step.hpp"

namespace springbok {

namespace {

const LaneKernels& kernels_of(const RunOptions& o) { return lane_kernels(o.simd ? *o.simd : default_simd_target()); }

bool large(const Model& m, const RunOptions& o) { return m.n_springs >= o.parallel_min_springs; }

}  // namespace

StepLoop::StepLoop(const Model& m, State& st, const RunOptions& o)
    : model_(m),
      state_(st),
      view_(lanes_of(m)),
      scratch_(make_scratch(view_, kernels_of(o), {.ledger = o.track_energy})),
      bounds_(run_bounds(m, st, o)),
      adaptive_(large(m, o) && o.threads <= 0),
      choice_(adaptive_ ? omp_get_max_threads() : 1),
      fixed_threads_(large(m, o) && o.threads > 0 ? o.threads : 1),
      track_energy_(o.track_energy) {
  set_bounds(scratch_, 0, bounds_);
  if (o.track_energy) ledger_.emplace(m, st, o, scratch_);
}

std::string StepLoop::step() {
  const auto start = std::chrono::steady_clock::now();
  if (ledger_) ledger_->before_step(state_, scratch_);
  scratch_.threads = adaptive_ ? choice_.threads() : fixed_threads_;
  force_evaluations_ += springbok::step(view_, state_, scratch_, track_energy_);
  ++steps_;
  if (scratch_.threads > 1) ++steps_on_more_;

  // a step that checked its own bounds is only looked at closely when it failed
  std::string cause;
  if (!scratch_.checked || scratch_.insane_lanes != 0) cause = check_bounds(model_, state_, bounds_);
  if (ledger_ && cause.empty()) cause = ledger_->after_step(state_, scratch_);
  if (adaptive_) choice_.stepped(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return cause;
}

const LedgerSample& StepLoop::sample() { return ledger_ ? ledger_->sample_now(state_, scratch_) : no_ledger_; }

double StepLoop::spring_energy() {
  if (!ledger_) return 0.0;
  scratch_.kernels->measure(view_, state_, scratch_, true, false);
  return spring_ledger(scratch_).energy;
}

void StepLoop::springs_changed(double energy_before) {
  scratch_.forces_valid = false;  // Verlet's kept forces are the old springs'
  if (ledger_) ledger_->add_work(spring_energy() - energy_before);
}

SimdTarget StepLoop::simd() const { return scratch_.kernels->target; }

int StepLoop::threads() const {
  return !adaptive_ ? fixed_threads_ : 2 * steps_on_more_ > steps_ ? omp_get_max_threads() : 1;
}

Stepper::Stepper(Model model, State state, std::vector<SpringSpec> springs, const RunOptions& options)
    : options_(options),
      model_(std::move(model)),
      state_(std::move(state)),
      springs_(std::move(springs)),
      loop_(model_, state_, options_) {}

bool Stepper::step(std::uint64_t n) {
  for (std::uint64_t k = 0; k < n && !diverged(); ++k) {
    cause_ = loop_.step();
    if (options_.stop && options_.stop->load(std::memory_order_relaxed)) break;
  }
  return diverged();
}

void Stepper::set_springs(std::vector<SpringSpec> springs, std::span<const std::size_t> changed) {
  const double before = loop_.spring_energy();
  springbok::set_springs(model_, springs, changed);
  springs_ = std::move(springs);
  loop_.springs_changed(before);
}

LedgerSample Stepper::energy() {
  if (loop_.ledger()) return loop_.sample();
  LedgerSample sample;
  sample.t = state_.t;
  sample.terms = energy_terms(model_, state_);
  return sample;
}

}  // namespace springbok
