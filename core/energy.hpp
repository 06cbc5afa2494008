// Energy terms of a state and the power terms the ledger integrates over a run.
// Each is a sum of per-spring and per-mass terms (core/spring_law.hpp,
// core/mass_law.hpp) that the step's passes compute as they go, block by block
// (core/ledger_blocks.hpp); a run's ledger takes them from there instead of
// measuring every spring again (core/ledger.hpp).
#pragma once

namespace springbok {

struct Model;
struct State;
struct StepScratch;

struct EnergyTerms {
  double kinetic = 0.0;  // sum 1/2 m |v|^2 [J]
  double gravity = 0.0;  // sum -m g.p (m g z for g = (0, 0, -g)): zero at the ground plane [J]
  double spring = 0.0;   // sum 1/2 k (L - L0(t))^2, slack cables excluded [J]
  double ground = 0.0;   // sum 1/2 K_G z^2 over nodes below the plane [J]

  double total() const { return kinetic + gravity + spring + ground; }
};

// The springs' part of the ledger: their energy, the power breathing
// injects, sum over springs of dU/dt at fixed positions, -k (L - L0) dL0/dt,
// and the power their dashpots take, sum of c (dL/dt)^2 [J, W, W].
struct SpringLedger {
  double energy = 0.0, power = 0.0, dashpot_power = 0.0;
};

// The masses' part: kinetic, gravitational and ground energy, the power viscous
// drag removes (c sum |v|^3), and the linear momentum with its scale sum m|v|.
struct MassLedger {
  double kinetic = 0.0, gravity = 0.0, ground = 0.0, drag_power = 0.0;  // [J], [W]
  double px = 0.0, py = 0.0, pz = 0.0, momentum_scale = 0.0;           // [kg m/s]
};

// The sums the last force evaluation with the ledger on, or the kernels'
// measure, left in a scratch (core/ledger_blocks.hpp), block by block in order.
SpringLedger spring_ledger(const StepScratch& scratch);
MassLedger mass_ledger(const StepScratch& scratch);

// The same of a state on its own (through the kernels' measure: the same bits).
EnergyTerms energy_terms(const Model& model, const State& state);

}  // namespace springbok
