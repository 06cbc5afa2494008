// The order the spring pass of one model visits springs in. Springs whose
// endpoints are both consecutive masses (spring t has ends a+1 and b+1 where
// spring s has a and b) form runs; a run of R such springs loads each
// coordinate of all R springs' ends with one R-wide load, R lanes of a
// register. Runs of 8 come first, then runs of 4, then pairs, then the springs
// that are in no run, so that every register width from 1 to 8 finds its
// springs contiguous. Lattices are made of such rows (b = a + a constant
// along each direction). The order changes no result: each mass sums its
// springs in spring order whatever their slots (core/model.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace springbok {

// Slots [0, 8 eights) are runs of 8, then `fours` runs of 4, then `pairs`
// runs of 2; the rest are single springs.
struct SpringRuns {
  std::size_t eights = 0, fours = 0, pairs = 0;

  std::size_t fours_begin() const { return 8 * eights; }
  std::size_t pairs_begin() const { return fours_begin() + 4 * fours; }
  std::size_t singles_begin() const { return pairs_begin() + 2 * pairs; }
};

struct SpringOrder {
  std::vector<std::int32_t> spring_of_slot;  // slot -> spring index (n_springs)
  SpringRuns runs;
};

SpringOrder order_springs(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b);

}  // namespace springbok
