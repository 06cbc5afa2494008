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
    const __m128d dx = _mm_sub_pd(_mm_loadu_pd(x + b), _mm_loadu_pd(x + a));
    const __m128d dy = _mm_sub_pd(_mm_loadu_pd(y + b), _mm_loadu_pd(y + a));
    const __m128d dz = _mm_sub_pd(_mm_loadu_pd(z + b), _mm_loadu_pd(z + a));
    const __m128d len = _mm_sqrt_pd(
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz)));
    __m128d l0 = _mm_loadu_pd(sl.rest + i);
    if constexpr (Breathing)
      l0 = _mm_add_pd(_mm_add_pd(l0, _mm_mul_pd(_mm_loadu_pd(sl.rs + i), sin2)),
                      _mm_mul_pd(_mm_loadu_pd(sl.rc + i), cos2));
    __m128d per_length = _mm_div_pd(_mm_mul_pd(_mm_loadu_pd(sl.k + i), _mm_sub_pd(len, l0)), len);
    if constexpr (Cables) {
      // a slack cable pulls with 0 (the lanes' flags widened to all-ones masks)
      const __m128d cable = _mm_castsi128_pd(_mm_set_epi64x(-std::int64_t{sl.cable[i + 1] != 0},
                                                            -std::int64_t{sl.cable[i] != 0}));
      per_length = _mm_andnot_pd(_mm_and_pd(cable, _mm_cmple_pd(len, l0)), per_length);
    }
    _mm_storeu_pd(fx + i, _mm_mul_pd(per_length, dx));
    _mm_storeu_pd(fy + i, _mm_mul_pd(per_length, dy));
    _mm_storeu_pd(fz + i, _mm_mul_pd(per_length, dz));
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
