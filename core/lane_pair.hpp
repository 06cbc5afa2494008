// Two models of one shape stepped together by symplectic Euler: model 0 in the
// low and model 1 in the high lane of every SSE2 register, so that each index
// load of the spring pass and of the gather serves both. Each lane does the
// operations of the one-model kernel (core/symplectic_kernel.cpp) in the same
// order, so each model ends bit for bit where run() alone takes it.
#pragma once

#include <array>
#include <optional>

#include "core/simulation.hpp"

namespace springbok {

struct Model;
struct State;

// Same springs and masses (ends, slot order, spring lists), same time step,
// duration, breathing clock, gravity, damping and ground, same features, no
// drag, symplectic Euler; per-model masses, anchors, stiffnesses, rest lengths,
// breathing amplitudes and phases and cable flags may differ.
bool can_share_lanes(const Model& a, const Model& b);

// Runs both models (can_share_lanes, states at the same time, a run without the
// energy ledger, observer or OpenMP) from their states for their duration and
// leaves the final states there, each with the RunResult run() gives it (wall
// time shared half and half). When either model diverges both states are left
// as they came and nothing is returned: run them alone to learn where and why.
// Throws std::invalid_argument when the models cannot share lanes, the states
// are at different times, or the options ask for the ledger or an observer.
std::optional<std::array<RunResult, 2>> run_lane_pair(const Model& a, const Model& b, State& sa,
                                                      State& sb, const RunOptions& options);

}  // namespace springbok
