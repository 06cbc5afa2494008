#include "core/ledger.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

#include "core/model.hpp"
#include "core/ordered_sum.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"

namespace springbok {

RunLedger::RunLedger(const Model& m, const State& st, const RunOptions& o) : model_(m), options_(o) {
  const MassLedger masses = mass_ledger(m, st);
  const SpringLedger springs = spring_ledger(m, st);
  last_.t = st.t;
  last_.terms = {masses.kinetic, masses.gravity, springs.energy, masses.ground};
  e0_ = last_.terms.total();
  e_scale_ = std::max(std::abs(e0_), 1e-300);
  drag_power_ = masses.drag_power;
  actuation_power_ = springs.power;
  p0_[0] = masses.px;
  p0_[1] = masses.py;
  p0_[2] = masses.pz;
  momentum_scale_ = masses.momentum_scale;
}

void RunLedger::before_step(const State& st, const StepScratch& s) {
  start_.t = st.t;
  start_.masses = mass_ledger(model_, st);
  // Verlet reusing its forces: its previous end evaluation measured this state
  start_.has_springs = s.ledger_time == st.t;
  if (start_.has_springs) start_.springs = spring_ledger(model_, s);
}

std::string RunLedger::after_step(const State&, const StepScratch& s) {
  std::string cause;
  // the state the step started from, unless a frame closed it already: the
  // step's first force evaluation measured its springs, unless they were
  // measured before the step
  if (start_.t > last_.t) {
    assert(start_.has_springs || s.ledger_time == start_.t);
    cause = close(start_, start_.has_springs ? start_.springs : spring_ledger(model_, s));
  }
  stepped_ += OrderedSum::of(s.dissipated.data(), model_.n_masses);
  return cause;
}

const LedgerSample& RunLedger::sample_now(const State& st, const StepScratch& s) {
  if (st.t > last_.t) {
    const Pending now{st.t, mass_ledger(model_, st)};
    close(now, s.ledger_time == st.t ? spring_ledger(model_, s) : spring_ledger(model_, st));
  }
  return last_;
}

std::string RunLedger::close(const Pending& state, const SpringLedger& springs) {
  const MassLedger& m = state.masses;
  // trapezoidal rule for the power terms, from the last closed sample (one step back)
  const double half_dt = 0.5 * model_.sim.dt;
  dragged_ += half_dt * (drag_power_ + m.drag_power);
  LedgerSample next;
  next.t = state.t;
  next.terms = {m.kinetic, m.gravity, springs.energy, m.ground};
  next.dissipated = stepped_ + dragged_;
  next.actuation = last_.actuation + half_dt * (actuation_power_ + springs.power);
  drag_power_ = m.drag_power;
  actuation_power_ = springs.power;
  last_ = next;

  const double deviation = std::abs(next.terms.total() + next.dissipated - next.actuation - e0_);
  max_drift_ = std::max(max_drift_, deviation / e_scale_);
  const double dp[3] = {m.px - p0_[0], m.py - p0_[1], m.pz - p0_[2]};
  momentum_scale_ = std::max(momentum_scale_, m.momentum_scale);
  momentum_deviation_ =
      std::max(momentum_deviation_, std::sqrt(dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2]));
  const double allowed =
      options_.max_energy_factor * (std::abs(e0_) + next.dissipated + std::abs(next.actuation) + 1e-3);
  if (std::isfinite(deviation) && deviation <= allowed) return {};
  std::ostringstream out;
  out << "energy off its ledger by " << deviation << " J (t = " << state.t << " s)";
  return out.str();
}

EnergyReport RunLedger::report() const {
  EnergyReport r;
  r.initial = e0_;
  r.final = last_.terms.total();
  r.max_rel_drift = max_drift_;
  r.dissipated = last_.dissipated;
  r.actuation = last_.actuation;
  return r;
}

double RunLedger::momentum_drift() const {
  return momentum_scale_ > 0.0 ? momentum_deviation_ / momentum_scale_ : 0.0;
}

}  // namespace springbok
