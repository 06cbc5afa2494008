#include "core/energy.hpp"

#include <cstddef>

#include "core/lane_kernel.hpp"
#include "core/lane_view.hpp"
#include "core/ledger_blocks.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"

namespace springbok {

SpringLedger spring_ledger(const StepScratch& s) {
  SpringLedger out;
  const std::size_t blocks = s.ledger_blocks.springs();
  for (std::size_t b = 0; b < blocks; ++b) {
    out.energy += s.ledger_springs[kSpringTerms * b];
    out.power += s.ledger_springs[kSpringTerms * b + 1];
    out.dashpot_power += s.ledger_springs[kSpringTerms * b + 2];
  }
  return out;
}

MassLedger mass_ledger(const StepScratch& s) {
  double t[kMassTerms] = {};
  const std::size_t blocks = s.ledger_blocks.masses;
  for (std::size_t b = 0; b < blocks; ++b)
    for (std::size_t k = 0; k < kMassTerms; ++k) t[k] += s.ledger_masses[kMassTerms * b + k];
  return {t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7]};
}

namespace {

// A scratch that has measured the state.
StepScratch measured(const Model& m, const State& st) {
  const LaneView view = lanes_of(m);
  const LaneKernels& kernels = lane_kernels(default_simd_target());
  StepScratch s = make_scratch(view, kernels, {.ledger = true});
  kernels.measure(view, st, s, true, true);
  return s;
}

}  // namespace

EnergyTerms energy_terms(const Model& m, const State& st) {
  const StepScratch s = measured(m, st);
  const MassLedger masses = mass_ledger(s);
  return {masses.kinetic, masses.gravity, spring_ledger(s).energy, masses.ground};
}

}  // namespace springbok
