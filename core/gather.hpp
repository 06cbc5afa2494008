// The force the springs exert on one mass, gathered through its CSR lists in a
// fixed order (so the sum is the same whatever thread computes it).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/model.hpp"

namespace springbok {

struct Force3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

// spring_f{x,y,z}: each spring slot's force on its endpoint a. A mass adds the forces
// of the springs it is endpoint a of and subtracts those it is endpoint b of, in
// list order. (Four interleaved partial sums measured no faster on the 10^3
// lattice and slower on small robots, whose lists are a few springs long.)
inline Force3 gather_spring_forces(const Model& m, std::size_t i, const double* __restrict sfx,
                                   const double* __restrict sfy, const double* __restrict sfz) {
  const std::int32_t* __restrict list = m.node_spring.data();
  const std::int32_t first = m.node_spring_start[i], split = m.node_spring_split[i],
                     last = m.node_spring_start[i + 1];
  Force3 f;
  for (std::int32_t j = first; j < split; ++j) {
    const std::int32_t s = list[j];
    f.x += sfx[s];
    f.y += sfy[s];
    f.z += sfz[s];
  }
  for (std::int32_t j = split; j < last; ++j) {
    const std::int32_t s = list[j];
    f.x -= sfx[s];
    f.y -= sfy[s];
    f.z -= sfz[s];
  }
  return f;
}

}  // namespace springbok
