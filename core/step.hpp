// One time step of the model's integrator: step(model, state, scratch).
// The model never changes during a run, the state is exactly what a snapshot
// holds, and the scratch is allocated once (make_scratch), so a step allocates nothing.
#pragma once

#include <optional>
#include <string_view>

#include "core/model_spec.hpp"

namespace springbok {

struct Model;
struct LaneView;
struct State;
struct StepScratch;

// Advances state by model.sim.dt. When track_energy is set, the kinetic energy
// removed by friction and damping is left per node in scratch.dissipated and,
// when the scratch was made with the ledger on, the springs' ledger terms of
// the state the step started from (or, for Verlet reusing its forces, of the
// state it ends at) in scratch (StepScratch::spring_ledger_time); where
// step_measures_masses, the masses' terms of that state too. Returns the
// number of force evaluations the step made.
int step(const Model& model, State& state, StepScratch& scratch, bool track_energy);

// The same for W robots side by side (core/lane_view.hpp); the state holds
// them side by side too. Implicit Euler steps one model only (width 1).
int step(const LaneView& view, State& state, StepScratch& scratch, bool track_energy);

// Whether a step with the ledger on leaves the masses' ledger terms of the
// state it starts from in the scratch (symplectic Euler: its mass pass reads
// every mass of that state), so that nobody needs to measure them before.
bool step_measures_masses(Integrator integrator);

// Whether robots of this integrator can be stepped side by side.
bool steps_side_by_side(Integrator integrator);

std::string_view integrator_name(Integrator integrator);

// The integrator a name stands for (as in scene files), if any.
std::optional<Integrator> integrator_from_name(std::string_view name);

}  // namespace springbok
