// Symplectic Euler, the default integrator, as two passes per step: the spring
// pass, then one pass over masses that gathers, adds external forces, integrates,
// applies friction and damping, moves the mass and checks its bounds. Same
// physics as the general path (forces.cpp + impulses.cpp), specialised at compile
// time on the features the model uses.
#pragma once

namespace springbok {

struct Model;
struct State;
struct StepScratch;

// Advances state by dt (not its time); sets scratch.checked and scratch.sane.
void symplectic_euler_fused(const Model& model, State& state, StepScratch& scratch,
                            bool track_energy);

}  // namespace springbok
