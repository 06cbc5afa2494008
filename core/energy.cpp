#include "core/energy.hpp"

#include <cmath>
#include <cstddef>

#include "core/mass_law.hpp"
#include "core/model.hpp"
#include "core/ordered_sum.hpp"
#include "core/scratch.hpp"
#include "core/spring_law.hpp"
#include "core/state.hpp"

namespace springbok {

// Slot by slot, the spring pass's formulas (core/lane_kernel-inl.h, spring_lanes).
SpringLedger spring_ledger(const Model& m, const State& st) {
  const bool breathing = m.features.breathing;
  const Model::BreathingPhase phase = m.breathing_phase(st.t);
  const Model::BreathingRate rate = m.breathing_rate(st.t);
  OrderedSum energy, power;
  for (std::size_t p = 0; p < m.n_springs; ++p) {
    const std::int32_t a = m.slot_a[p], b = m.slot_b[p];
    const double l0 = breathing ? rest_length(m.slot_rest[p], m.slot_sin[p], m.slot_cos[p],
                                              phase.sin_wt, phase.cos_wt)
                                : m.slot_rest[p];
    const SpringTerms<double> s = spring_terms<true>(st.x[a], st.y[a], st.z[a], st.x[b], st.y[b],
                                                     st.z[b], m.slot_k[p], l0, m.slot_cable[p] != 0.0);
    energy.add(spring_energy(s, 0.5));
    if (breathing)
      power.add(actuation_power(s, rest_length_rate(m.slot_sin[p], m.slot_cos[p], rate.a, rate.b)));
  }
  return {energy.total(), power.total()};
}

SpringLedger spring_ledger(const Model& m, const StepScratch& s) {
  SpringLedger out;
  out.energy = OrderedSum::of(s.spring_energy.data(), m.n_springs);
  if (m.features.breathing) out.power = OrderedSum::of(s.spring_power.data(), m.n_springs);
  return out;
}

MassLedger mass_ledger(const Model& m, const State& st) {
  const MassLaw<double> law = mass_law_of(m);
  OrderedSum kinetic, gravity, ground, drag, px, py, pz, scale;
  for (std::size_t i = 0; i < m.n_masses; ++i) {
    const double mi = m.mass[i];
    const Vec3Of<double> v{st.vx[i], st.vy[i], st.vz[i]};
    kinetic.add(kinetic_energy(mi, v, law));
    gravity.add(gravity_energy(mi, st.x[i], st.y[i], st.z[i], law));
    if (m.features.ground) ground.add(ground_energy(st.z[i], law));
    if (m.features.drag) drag.add(drag_power(v, law));
    px.add(mi * v.x);
    py.add(mi * v.y);
    pz.add(mi * v.z);
    scale.add(mi * std::sqrt(squared_norm(v.x, v.y, v.z)));
  }
  return {kinetic.total(), gravity.total(), ground.total(), drag.total(),
          px.total(),      py.total(),      pz.total(),     scale.total()};
}

EnergyTerms energy_terms(const Model& m, const State& st) {
  const MassLedger masses = mass_ledger(m, st);
  return {masses.kinetic, masses.gravity, spring_ledger(m, st).energy, masses.ground};
}

double actuation_power(const Model& m, const State& st) { return spring_ledger(m, st).power; }

double drag_power(const Model& m, const State& st) { return mass_ledger(m, st).drag_power; }

}  // namespace springbok
