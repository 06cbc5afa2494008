#include "core/ledger.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

#include "core/lane_kernel.hpp"
#include "core/lane_view.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"
#include "core/step.hpp"

namespace springbok {

namespace {

// v[0 .. n) added in eight interleaved partial sums, which need not wait for
// each other, then pairwise: one fixed order, compiled once for every target.
double sum_of(const double* v, std::size_t n) {
  double part[8] = {};
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8)
    for (std::size_t j = 0; j < 8; ++j) part[j] += v[i + j];
  for (std::size_t j = 0; i + j < n; ++j) part[j] += v[i + j];
  return ((part[0] + part[1]) + (part[2] + part[3])) + ((part[4] + part[5]) + (part[6] + part[7]));
}

}  // namespace

RunLedger::RunLedger(const Model& m, const State& st, const RunOptions& o, StepScratch& s)
    : model_(m), options_(o) {
  const Pending first = sums_of(st, s);
  last_.t = st.t;
  last_.terms = {first.masses.kinetic, first.masses.gravity, first.springs.energy, first.masses.ground};
  e0_ = last_.terms.total();
  e_scale_ = std::max(std::abs(e0_), 1e-300);
  drag_power_ = first.masses.drag_power;
  actuation_power_ = first.springs.power;
  dashpot_power_ = first.springs.dashpot_power;
  p0_[0] = first.masses.px;
  p0_[1] = first.masses.py;
  p0_[2] = first.masses.pz;
  momentum_scale_ = first.masses.momentum_scale;
}

RunLedger::Pending RunLedger::sums_of(const State& st, StepScratch& s) const {
  const bool springs = s.spring_ledger_time != st.t, masses = s.mass_ledger_time != st.t;
  if (springs || masses) s.kernels->measure(lanes_of(model_), st, s, springs, masses);
  return {st.t, true, true, mass_ledger(s), spring_ledger(s)};
}

void RunLedger::before_step(const State& st, StepScratch& s) {
  // the springs are measured by the step's first force evaluation, which has
  // their lengths at hand, unless they were measured already (Verlet reusing
  // its forces: its previous end evaluation did); the masses by the step where
  // its mass pass reads them, else now
  start_.t = st.t;
  start_.springs_measured = s.spring_ledger_time == st.t;
  start_.masses_measured = !step_measures_masses(model_.sim.integrator);
  if (start_.springs_measured) start_.springs = spring_ledger(s);
  if (start_.masses_measured) {
    s.kernels->measure(lanes_of(model_), st, s, false, true);
    start_.masses = mass_ledger(s);
  }
}

std::string RunLedger::after_step(const State&, const StepScratch& s) {
  // why the state the step started from is a divergence: found now, or when a
  // frame closed it (a run's end does not depend on its frames)
  std::string cause = std::exchange(frame_cause_, {});
  if (start_.t > last_.t) {
    if (!start_.springs_measured) {
      // a model without springs has no spring terms, and no pass measures them
      assert(s.spring_ledger_time == start_.t || model_.n_springs == 0);
      start_.springs = spring_ledger(s);
    }
    if (!start_.masses_measured) {
      assert(s.mass_ledger_time == start_.t);
      start_.masses = mass_ledger(s);
    }
    cause = close(start_);
  }
  stepped_ += sum_of(s.dissipated.data(), model_.n_masses);
  return cause;
}

const LedgerSample& RunLedger::sample_now(const State& st, StepScratch& s) {
  if (st.t > last_.t) frame_cause_ = close(sums_of(st, s));
  return last_;
}

std::string RunLedger::close(const Pending& state) {
  const MassLedger& m = state.masses;
  const SpringLedger& springs = state.springs;
  // trapezoidal rule for the power terms, from the last closed sample (one step back)
  const double half_dt = 0.5 * model_.sim.dt;
  dragged_ += half_dt * (drag_power_ + m.drag_power);
  if (model_.features.dashpots) dashpotted_ += half_dt * (dashpot_power_ + springs.dashpot_power);
  LedgerSample next;
  next.t = state.t;
  next.terms = {m.kinetic, m.gravity, springs.energy, m.ground};
  next.dissipated = stepped_ + dragged_ + dashpotted_;
  next.actuation = last_.actuation + half_dt * (actuation_power_ + springs.power);
  if (pending_work_ != 0.0) next.actuation += pending_work_, pending_work_ = 0.0;  // no work: the same bits
  drag_power_ = m.drag_power;
  actuation_power_ = springs.power;
  dashpot_power_ = springs.dashpot_power;
  last_ = next;

  const double created = next.terms.total() + next.dissipated - next.actuation - e0_;
  const double deviation = std::abs(created);
  max_drift_ = std::max(max_drift_, deviation / e_scale_);
  const double work = std::abs(e0_) + next.dissipated + std::abs(next.actuation) + 1e-3;
  max_created_ = std::max(max_created_, created / work);
  const double dp[3] = {m.px - p0_[0], m.py - p0_[1], m.pz - p0_[2]};
  momentum_scale_ = std::max(momentum_scale_, m.momentum_scale);
  momentum_deviation_ =
      std::max(momentum_deviation_, std::sqrt(dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2]));
  const double allowed = options_.max_energy_factor * work;
  std::ostringstream out;
  if (!std::isfinite(deviation) || deviation > allowed) {
    out << "energy off its ledger by " << deviation << " J (t = " << state.t << " s)";
  } else if (created > options_.max_energy_created * work) {
    out << std::setprecision(3) << "the integrator made " << created << " J of energy by t = " << state.t
        << " s, " << 100 * created / work << "% of the run's work (more than " << 100 * options_.max_energy_created
        << "% is a divergence): dt = " << model_.sim.dt << " s is too large for this scene";
  }
  return out.str();
}

EnergyReport RunLedger::report() const {
  EnergyReport r;
  r.initial = e0_;
  r.final = last_.terms.total();
  r.max_rel_drift = max_drift_;
  r.max_created = max_created_;
  r.dissipated = last_.dissipated;
  r.actuation = last_.actuation;
  return r;
}

double RunLedger::momentum_drift() const {
  if (!model_.features.conserves_momentum) return std::numeric_limits<double>::quiet_NaN();
  return momentum_scale_ > 0.0 ? momentum_deviation_ / momentum_scale_ : 0.0;
}

}  // namespace springbok
