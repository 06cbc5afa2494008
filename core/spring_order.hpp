// The order the spring pass visits springs in. Springs whose endpoints are both
// consecutive masses (spring t has ends a+1 and b+1 where spring s has a and b) go
// two by two first, so that one 2-wide load fetches each coordinate of both
// springs' ends; the other springs follow in their own order. Lattices are made
// of such rows (b = a + a constant along each direction).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace springbok {

struct SpringOrder {
  std::vector<std::int32_t> spring_of_slot;  // slot -> spring index (n_springs)
  std::size_t pairs = 0;  // slots [0, 2 pairs) are pairs (2p, 2p+1): ends of 2p+1 = ends of 2p, + 1
};

SpringOrder order_springs(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b);

}  // namespace springbok
