// The spring pass over pairs of springs with consecutive ends (slots 2p and 2p+1,
// core/spring_order.hpp): each coordinate of both springs' ends comes in one
// 2-wide load instead of four scalar loads through the end indices. The same
// operations in the same order as the per-spring loop in forces.cpp, lane by
// lane, so the forces are bit for bit the same.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace springbok {

struct SpringSlots {
  const std::int32_t *a, *b;
  const double *k, *rest, *rs, *rc;
  const std::uint8_t* cable;
};

#if defined(__SSE2__)
// Where two springs' ends are: each pointer to two consecutive doubles, lane r
// for spring r.
struct TwoEnds {
  const double *xa, *xb, *ya, *yb, *za, *zb;
};

// Two springs at once, one per lane, with the operations of one_spring: their
// parameters at k, rest, rs, rc (two each), `cable` all ones in a lane whose
// spring is tension-only; their forces on end a go to fx, fy, fz (two each).
// The paired pass and two robots side by side (core/lane_pair.cpp) both step
// through here, so every spring sees the same operations in the same order.
template <bool Breathing, bool Cables>
[[gnu::always_inline]] inline void two_springs(const TwoEnds& e, const double* k,
                                               const double* rest, const double* rs,
                                               const double* rc, __m128d cable, __m128d sin2,
                                               __m128d cos2, double* fx, double* fy, double* fz) {
  const __m128d dx = _mm_sub_pd(_mm_loadu_pd(e.xb), _mm_loadu_pd(e.xa));
  const __m128d dy = _mm_sub_pd(_mm_loadu_pd(e.yb), _mm_loadu_pd(e.ya));
  const __m128d dz = _mm_sub_pd(_mm_loadu_pd(e.zb), _mm_loadu_pd(e.za));
  const __m128d len = _mm_sqrt_pd(
      _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz)));
  __m128d l0 = _mm_loadu_pd(rest);
  if constexpr (Breathing)
    l0 = _mm_add_pd(_mm_add_pd(l0, _mm_mul_pd(_mm_loadu_pd(rs), sin2)),
                    _mm_mul_pd(_mm_loadu_pd(rc), cos2));
  __m128d per_length = _mm_div_pd(_mm_mul_pd(_mm_loadu_pd(k), _mm_sub_pd(len, l0)), len);
  if constexpr (Cables)  // a slack cable pulls with 0
    per_length = _mm_andnot_pd(_mm_and_pd(cable, _mm_cmple_pd(len, l0)), per_length);
  _mm_storeu_pd(fx, _mm_mul_pd(per_length, dx));
  _mm_storeu_pd(fy, _mm_mul_pd(per_length, dy));
  _mm_storeu_pd(fz, _mm_mul_pd(per_length, dz));
}
#endif

// Pairs [first, last): slots [2 first, 2 last).
template <bool Breathing, bool Cables>
void spring_pairs(std::size_t first, std::size_t last, const SpringSlots& sl,
                  const double* __restrict x, const double* __restrict y,
                  const double* __restrict z, double sin_wt, double cos_wt, double* __restrict fx,
                  double* __restrict fy, double* __restrict fz) {
#if defined(__SSE2__)
  const __m128d sin2 = _mm_set1_pd(sin_wt), cos2 = _mm_set1_pd(cos_wt);
  for (std::size_t p = first; p < last; ++p) {
    const std::size_t i = 2 * p;
    const std::int32_t a = sl.a[i], b = sl.b[i];
    __m128d cable = _mm_setzero_pd();
    if constexpr (Cables)  // the lanes' flags widened to all-ones masks
      cable = _mm_castsi128_pd(_mm_set_epi64x(-std::int64_t{sl.cable[i + 1] != 0},
                                              -std::int64_t{sl.cable[i] != 0}));
    two_springs<Breathing, Cables>({x + a, x + b, y + a, y + b, z + a, z + b}, sl.k + i,
                                   sl.rest + i, sl.rs + i, sl.rc + i, cable, sin2, cos2, fx + i,
                                   fy + i, fz + i);
  }
#else
  for (std::size_t p = first; p < last; ++p)
    for (std::size_t i = 2 * p; i < 2 * p + 2; ++i) {
      const std::int32_t a = sl.a[2 * p] + static_cast<std::int32_t>(i - 2 * p);
      const std::int32_t b = sl.b[2 * p] + static_cast<std::int32_t>(i - 2 * p);
      const double dx = x[b] - x[a], dy = y[b] - y[a], dz = z[b] - z[a];
      const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
      double l0 = sl.rest[i];
      if constexpr (Breathing) l0 = l0 + sl.rs[i] * sin_wt + sl.rc[i] * cos_wt;
      double per_length = sl.k[i] * (len - l0) / len;
      if constexpr (Cables) per_length = (sl.cable[i] && len <= l0) ? 0.0 : per_length;
      fx[i] = per_length * dx;
      fy[i] = per_length * dy;
      fz[i] = per_length * dz;
    }
#endif
}

}  // namespace springbok
