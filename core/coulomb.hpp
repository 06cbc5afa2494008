// The Coulomb friction rule of docs/PHYSICS.md, applied to one node's horizontal
// velocity; shared by every integrator's step.
#pragma once

#include <cmath>

namespace springbok {

// Coulomb friction on the horizontal velocity (vx, vy) of one node that the
// smooth step has just produced. N is the normal load and (fx, fy) the
// horizontal force at the start of the step; m the node's mass.
//  - a node at rest whose horizontal force is within the static cone
//    |F_H| <= mu_s N stays at rest (the notes: "zero the horizontal forces");
//  - otherwise kinetic friction mu_k N acts against the sliding direction for
//    the whole step, but never reverses it: if its impulse mu_k N dt exceeds the
//    horizontal momentum, the node stops (and static friction may hold it next step).
// Returns true when the node ends the step at rest horizontally.
inline bool coulomb(double& vx, double& vy, double normal, double fx, double fy, bool at_rest,
                    double mass, double dt, double mu_s, double mu_k) {
  if (at_rest && fx * fx + fy * fy <= (mu_s * normal) * (mu_s * normal)) {
    vx = 0.0;
    vy = 0.0;
    return true;
  }
  const double speed = std::sqrt(vx * vx + vy * vy);
  const double slow = mu_k * normal * dt / mass;  // speed kinetic friction removes this step
  if (speed <= slow) {
    vx = 0.0;
    vy = 0.0;
    return true;
  }
  const double keep = 1.0 - slow / speed;
  vx *= keep;
  vy *= keep;
  return false;
}

}  // namespace springbok
