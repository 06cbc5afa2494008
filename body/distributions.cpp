#include "body/distributions.hpp"

#include <cmath>

namespace springbok {

double uniform01(Rng& rng) {
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(rng.next() >> 11) * kTwoToMinus53;
}

double uniform_real(Rng& rng, double lo, double hi) {
  if (!(hi > lo)) return lo;
  const double v = lo + (hi - lo) * uniform01(rng);
  return v < hi ? v : std::nextafter(hi, lo);
}

std::uint64_t uniform_below(Rng& rng, std::uint64_t n) {
  // the high word of x * n is uniform on [0, n) once the low words that
  // would over-represent some values (fewer than n of the 2^64) are rejected
  WideProduct m = multiply_wide(rng.next(), n);
  if (m.lo < n) {
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    while (m.lo < threshold) m = multiply_wide(rng.next(), n);
  }
  return m.hi;
}

std::int64_t uniform_int(Rng& rng, std::int64_t lo, std::int64_t hi) {
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
  if (span == 0) return static_cast<std::int64_t>(rng.next());  // the full 64-bit range
  return lo + static_cast<std::int64_t>(uniform_below(rng, span));
}

bool bernoulli(Rng& rng, double p) {
  if (p <= 0.0) return false;
  if (p >= 1.0) return true;
  return uniform01(rng) < p;
}

double normal(Rng& rng) {
  for (;;) {
    const double u = 2.0 * uniform01(rng) - 1.0;
    const double v = 2.0 * uniform01(rng) - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

}  // namespace springbok
