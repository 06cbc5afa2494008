// One spring's physics, written once over a lane type V: a double (energy,
// stiffness, tensions) or a register of springs or robots (the step,
// core/lane_kernel-inl.h). Every caller gets the same operations in the same
// order, so a force, an energy and a stiffness agree to the last bit.
#pragma once

#include "core/lane_ops.hpp"

namespace springbok {
#include "core/spring_law-inl.h"  // IWYU pragma: export
}  // namespace springbok
