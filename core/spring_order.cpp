#include "core/spring_order.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <tuple>

namespace springbok {

SpringOrder order_springs(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
  const std::size_t ns = a.size();
  // springs of equal offset b - a, by their end a: a run is a stretch of this
  // order in which a grows by one from each spring to the next
  std::vector<std::int32_t> by_offset(ns);
  std::iota(by_offset.begin(), by_offset.end(), 0);
  const auto offset = [&](std::int32_t s) { return static_cast<std::int64_t>(b[s]) - a[s]; };
  std::sort(by_offset.begin(), by_offset.end(), [&](std::int32_t s, std::int32_t t) {
    return std::make_tuple(offset(s), a[s], s) < std::make_tuple(offset(t), a[t], t);
  });

  // each maximal chain cut into runs of 8, then at most one of 4, of 2 and of 1
  constexpr std::array<std::size_t, 4> kSizes{8, 4, 2, 1};
  std::array<std::vector<std::size_t>, 4> runs;  // first position in by_offset, per size
  for (std::size_t q = 0; q < ns;) {
    std::size_t end = q + 1;
    while (end < ns && offset(by_offset[end]) == offset(by_offset[q]) &&
           a[by_offset[end]] == a[by_offset[end - 1]] + 1)
      ++end;
    for (std::size_t k = 0; k < kSizes.size(); ++k)
      for (; end - q >= kSizes[k]; q += kSizes[k]) runs[k].push_back(q);
  }
  // runs of a size by end a, so that the pass walks the masses roughly in order
  for (auto& list : runs)
    std::sort(list.begin(), list.end(), [&](std::size_t p, std::size_t q) {
      const std::int32_t s = by_offset[p], t = by_offset[q];
      return std::make_tuple(a[s], offset(s), s) < std::make_tuple(a[t], offset(t), t);
    });

  SpringOrder out;
  out.runs = {runs[0].size(), runs[1].size(), runs[2].size()};
  out.spring_of_slot.reserve(ns);
  for (std::size_t k = 0; k < kSizes.size(); ++k)
    for (const std::size_t q : runs[k])
      for (std::size_t i = 0; i < kSizes[k]; ++i) out.spring_of_slot.push_back(by_offset[q + i]);
  return out;
}

}  // namespace springbok
