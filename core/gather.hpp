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

// Sums sf{x,y,z}[list[j]] for j in [first, last) into four interleaved partial
// sums (j mod 4), then adds them pairwise: a fixed order, and four independent
// chains of additions instead of one, which is what bounds a mass's gather.
inline Force3 sum_listed(const std::int32_t* __restrict list, std::int32_t first,
                         std::int32_t last, const double* __restrict sfx,
                         const double* __restrict sfy, const double* __restrict sfz) {
  double x0 = 0, x1 = 0, x2 = 0, x3 = 0, y0 = 0, y1 = 0, y2 = 0, y3 = 0, z0 = 0, z1 = 0, z2 = 0,
         z3 = 0;
  std::int32_t j = first;
  for (; j + 4 <= last; j += 4) {
    const std::int32_t s0 = list[j], s1 = list[j + 1], s2 = list[j + 2], s3 = list[j + 3];
    x0 += sfx[s0], y0 += sfy[s0], z0 += sfz[s0];
    x1 += sfx[s1], y1 += sfy[s1], z1 += sfz[s1];
    x2 += sfx[s2], y2 += sfy[s2], z2 += sfz[s2];
    x3 += sfx[s3], y3 += sfy[s3], z3 += sfz[s3];
  }
  if (j < last) x0 += sfx[list[j]], y0 += sfy[list[j]], z0 += sfz[list[j]], ++j;
  if (j < last) x1 += sfx[list[j]], y1 += sfy[list[j]], z1 += sfz[list[j]], ++j;
  if (j < last) x2 += sfx[list[j]], y2 += sfy[list[j]], z2 += sfz[list[j]];
  return {(x0 + x1) + (x2 + x3), (y0 + y1) + (y2 + y3), (z0 + z1) + (z2 + z3)};
}

// spring_f{x,y,z}: each spring's force on its endpoint a.
inline Force3 gather_spring_forces(const Model& m, std::size_t i, const double* __restrict sfx,
                                   const double* __restrict sfy, const double* __restrict sfz) {
  const std::int32_t* __restrict list = m.node_spring.data();
  const Force3 pulled = sum_listed(list, m.node_spring_start[i], m.node_spring_split[i], sfx, sfy, sfz);
  const Force3 pushed = sum_listed(list, m.node_spring_split[i], m.node_spring_start[i + 1], sfx, sfy, sfz);
  return {pulled.x - pushed.x, pulled.y - pushed.y, pulled.z - pushed.z};
}

}  // namespace springbok
