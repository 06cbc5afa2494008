#include "master/request_size.hpp"

#include <algorithm>
#include <cmath>

namespace springbok::master {

std::size_t request_size(const RequestSizing& s, int threads, std::size_t lanes, std::size_t batch_size) {
  if (s.workers <= 1) return std::max<std::size_t>(batch_size, 1);
  auto ceil_div = [](std::size_t a, std::size_t b) { return (a + b - 1) / b; };
  const std::size_t slots = s.workers * static_cast<std::size_t>(std::max(s.in_flight, 1));
  const std::size_t balanced = ceil_div(batch_size, 2 * slots);
  std::size_t timed = 1;
  if (s.seconds_per_candidate > 0)
    timed = static_cast<std::size_t>(std::lround(s.target_request_s / s.seconds_per_candidate));
  const std::size_t full = static_cast<std::size_t>(std::max(threads, 1)) * std::max<std::size_t>(lanes, 1);
  const std::size_t share = ceil_div(batch_size, s.workers);
  return std::clamp<std::size_t>(std::max(full, std::min(timed, balanced)), 1, std::max<std::size_t>(share, 1));
}

}  // namespace springbok::master
