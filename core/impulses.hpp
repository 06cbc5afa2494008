// Velocity-level effects applied once per step, after the smooth integrator's
// velocity update: Coulomb friction at the ground, then velocity damping.
// Symplectic Euler applies them before its position update, exactly the course
// notes' order (v += dt*a; friction; v *= d; p += dt*v), in its fused pass
// (core/lane_kernel-inl.h) through the same core/mass_law.hpp. The other
// integrators have already moved the node, so a change dv of velocity also
// shifts the new position by dt*dv: a first-order splitting with the same
// discrete effect. See docs/PHYSICS.md for the friction rule and why it is
// velocity-level.
#pragma once

namespace springbok {

struct LaneView;
struct State;
struct StepScratch;

// Applies friction (using the normal loads, at-rest flags and forces that the
// step's first force evaluation left in scratch) and damping to every robot of
// the view. Returns true when some velocity may have changed. When
// track_energy is set, the kinetic energy each node lost is left in
// scratch.dissipated. shift_positions adds dt*dv to the positions, except that
// a node friction holds or stops goes back to its horizontal start position
// (scratch.start_x/start_y).
bool apply_impulses(const LaneView& view, State& state, StepScratch& scratch, bool shift_positions,
                    bool track_energy);

}  // namespace springbok
