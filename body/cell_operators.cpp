#include "body/cell_operators.hpp"

#include <cstddef>

#include "body/distributions.hpp"

namespace springbok {

std::vector<std::int32_t> plane_crossover(const std::vector<std::int32_t>& a,
                                          const std::vector<std::int32_t>& b,
                                          const std::array<int, 3>& dims, Rng& rng) {
  std::vector<int> axes;
  for (int axis = 0; axis < 3; ++axis)
    if (dims[axis] >= 2) axes.push_back(axis);
  std::vector<std::int32_t> child = a;
  if (axes.empty()) return child;
  const int axis = axes[static_cast<std::size_t>(uniform_below(rng, axes.size()))];
  const auto cut = static_cast<int>(uniform_int(rng, 1, dims[axis] - 1));  // cells [0, cut) from a
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const int coordinate = axis == 0 ? i : axis == 1 ? j : k;
        if (coordinate < cut) continue;
        const std::size_t c = (static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i;
        child[c] = b[c];
      }
  return child;
}

std::int32_t other_value(std::int32_t current, std::int32_t n, Rng& rng) {
  if (n <= 1) return current;
  const auto v = static_cast<std::int32_t>(uniform_below(rng, static_cast<std::uint64_t>(n - 1)));
  return v < current ? v : v + 1;
}

double fraction_different(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
  if (a.empty()) return 0.0;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i];
  return static_cast<double>(differ) / static_cast<double>(a.size());
}

}  // namespace springbok
