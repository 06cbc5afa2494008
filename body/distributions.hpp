// The project's own distributions over Rng: the same bits give the same values
// on every platform (the standard library's distributions are allowed to
// differ). The only libm call is std::log in normal(), which glibc and the
// other common libms round the same way for the arguments it sees.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "body/random.hpp"

namespace springbok {

// Uniform on [0, 1): the top 53 bits of a word, times 2^-53.
double uniform01(Rng& rng);

// Uniform on [lo, hi); lo when lo == hi. Never returns hi, even where
// lo + (hi - lo) u rounds up to it.
double uniform_real(Rng& rng, double lo, double hi);

// Uniform on {0, ..., n - 1} for n >= 1, without modulo bias (Lemire's
// multiply-and-reject, "Fast random integer generation in an interval", 2019).
std::uint64_t uniform_below(Rng& rng, std::uint64_t n);

// Uniform on {lo, ..., hi} for lo <= hi.
std::int64_t uniform_int(Rng& rng, std::int64_t lo, std::int64_t hi);

// True with probability p (p <= 0: never; p >= 1: always, without drawing).
bool bernoulli(Rng& rng, double p);

// Standard normal N(0, 1), Marsaglia's polar method: no trigonometric calls.
// The method makes a second, independent variate, which is dropped so that
// every call depends only on the draws it makes.
double normal(Rng& rng);

// Fisher-Yates: every permutation equally likely.
template <class T>
void shuffle(std::vector<T>& items, Rng& rng) {
  for (std::size_t i = items.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(uniform_below(rng, i));
    std::swap(items[i - 1], items[j]);
  }
}

}  // namespace springbok
