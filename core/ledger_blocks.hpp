// How the energy ledger's sums are cut up so that they are the same bits on
// every SIMD target and thread count: slots (per spring region, core/spring_order.hpp)
// and masses come in blocks of kLedgerBlock; a block is summed by one thread
// in a fixed order (eight partial sums, its slot or mass i in sum i mod 8,
// added pairwise at the block's end, which every register width computes
// alike), and the blocks' sums are added in order.
#pragma once

#include <array>
#include <cstddef>

namespace springbok {

struct Model;

inline constexpr std::size_t kLedgerBlock = 128;  // slots or masses per block
inline constexpr std::size_t kSpringTerms = 3;    // energy [J], power breathing injects, power dashpots take [W]
inline constexpr std::size_t kMassTerms = 8;      // kinetic, gravity, ground [J], drag power [W],
                                                  // momentum x, y, z, sum m|v| [kg m/s]

struct LedgerBlocks {
  // spring region k (runs of 8, 4, 2, then single springs) owns blocks
  // [region[k], region[k + 1])
  std::array<std::size_t, 5> region{};
  std::size_t masses = 0;  // mass blocks

  std::size_t springs() const { return region[4]; }
};

LedgerBlocks ledger_blocks(const Model& model);

// Blocks of `count` items (runs, masses) of `per_block` each, and the share of
// thread `me` of `threads`: [first, last) of the blocks.
inline std::size_t blocks_of(std::size_t count, std::size_t per_block) {
  return (count + per_block - 1) / per_block;
}

}  // namespace springbok
