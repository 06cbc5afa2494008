// One mass's physics besides its springs, written once over a lane type V (a
// double, or a register of masses or robots; see core/spring_law.hpp):
// gravity, drag, the ground's penalty and the load friction sees, Coulomb
// friction on the velocity, damping, and the semi-implicit velocity update.
// docs/PHYSICS.md states the model; every integrator and lane width goes
// through these, so each computes the same bits.
#pragma once

#include "core/lane_ops.hpp"
#include "core/model.hpp"

namespace springbok {
#include "core/mass_law-inl.h"  // IWYU pragma: export

// The model's parameters as doubles.
inline MassLaw<double> mass_law_of(const Model& m) {
  return mass_law_of<double>(m, [](double v) { return v; });
}
}  // namespace springbok
