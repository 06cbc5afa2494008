// Energy terms of a state and the power terms the ledger integrates over a run.
#pragma once

namespace springbok {

struct Model;
struct State;

struct EnergyTerms {
  double kinetic = 0.0;  // sum 1/2 m |v|^2 [J]
  double gravity = 0.0;  // sum -m g.p (m g z for g = (0, 0, -g)): zero at the ground plane [J]
  double spring = 0.0;   // sum 1/2 k (L - L0(t))^2, slack cables excluded [J]
  double ground = 0.0;   // sum 1/2 K_G z^2 over nodes below the plane [J]

  double total() const { return kinetic + gravity + spring + ground; }
};

EnergyTerms energy_terms(const Model& model, const State& state);

// Power the breathing springs inject, sum over springs of dU/dt at fixed positions:
// -k (L - L0) dL0/dt [W].
double actuation_power(const Model& model, const State& state);

// Power viscous drag removes, c sum |v|^3 [W].
double drag_power(const Model& model, const State& state);

}  // namespace springbok
