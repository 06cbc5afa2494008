// Sums whose rounding depends only on the terms and their order: terms go
// round four partial sums in turn, which are added pairwise at the end. The
// energy ledger sums per-spring and per-mass terms this way wherever they come
// from (the step's spring pass, or a state evaluated on its own), so a ledger
// is the same bits whatever computed its terms and on how many threads.
#pragma once

#include <cstddef>

namespace springbok {

class OrderedSum {
 public:
  void add(double v) { part_[count_++ % 4] += v; }
  double total() const { return (part_[0] + part_[1]) + (part_[2] + part_[3]); }

  // The same sum of v[0 .. n) at once.
  static double of(const double* v, std::size_t n) {
    double p0 = 0.0, p1 = 0.0, p2 = 0.0, p3 = 0.0;
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
      p0 += v[i];
      p1 += v[i + 1];
      p2 += v[i + 2];
      p3 += v[i + 3];
    }
    if (i < n) p0 += v[i++];
    if (i < n) p1 += v[i++];
    if (i < n) p2 += v[i];
    return (p0 + p1) + (p2 + p3);
  }

 private:
  double part_[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t count_ = 0;
};

}  // namespace springbok
