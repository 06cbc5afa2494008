#include "core/spring_order.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>
#include <utility>

namespace springbok {

SpringOrder order_springs(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
  const std::size_t ns = a.size();
  // springs of equal offset b - a, by their end a: candidates for a pair are neighbours
  std::vector<std::int32_t> by_offset(ns);
  std::iota(by_offset.begin(), by_offset.end(), 0);
  const auto offset = [&](std::int32_t s) { return static_cast<std::int64_t>(b[s]) - a[s]; };
  std::sort(by_offset.begin(), by_offset.end(), [&](std::int32_t s, std::int32_t t) {
    return std::make_tuple(offset(s), a[s], s) < std::make_tuple(offset(t), a[t], t);
  });

  std::vector<std::pair<std::int32_t, std::int32_t>> found;  // (s, its partner)
  std::vector<char> paired(ns, 0);
  for (std::size_t q = 0; q + 1 < ns;) {
    const std::int32_t s = by_offset[q], t = by_offset[q + 1];
    if (offset(s) == offset(t) && a[t] == a[s] + 1) {
      found.emplace_back(s, t);
      paired[s] = paired[t] = 1;
      q += 2;
    } else {
      ++q;
    }
  }
  // pairs by end a, so that the pass walks the masses roughly in order
  std::sort(found.begin(), found.end(), [&](const auto& p, const auto& q) {
    return std::make_tuple(a[p.first], offset(p.first), p.first) <
           std::make_tuple(a[q.first], offset(q.first), q.first);
  });

  SpringOrder out;
  out.pairs = found.size();
  out.spring_of_slot.reserve(ns);
  for (const auto& [s, t] : found) {
    out.spring_of_slot.push_back(s);
    out.spring_of_slot.push_back(t);
  }
  for (std::size_t s = 0; s < ns; ++s)
    if (!paired[s]) out.spring_of_slot.push_back(static_cast<std::int32_t>(s));
  return out;
}

}  // namespace springbok
