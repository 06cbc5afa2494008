// Counter-based random numbers. Every draw is a pure function of a key
// (seed, island, generation, individual, stream) and of how many draws that key
// has made, so the GA's choices do not depend on the order in which islands or
// individuals are processed, nor on the number of threads or (later) ranks.
// Philox4x64-10 (Salmon, Moraes, Dror and Shaw, "Parallel random numbers: as
// easy as 1, 2, 3", SC 2011) does the mixing; the distributions on top are the
// project's own (distributions.hpp), because the standard library's differ
// between implementations.
#pragma once

#include <array>
#include <cstdint>

namespace springbok {

using PhiloxCounter = std::array<std::uint64_t, 4>;
using PhiloxKey = std::array<std::uint64_t, 2>;

// The full 128-bit product of two 64-bit words, from 32-bit halves (portable C++).
struct WideProduct {
  std::uint64_t hi, lo;
};
constexpr WideProduct multiply_wide(std::uint64_t a, std::uint64_t b) {
  const std::uint64_t a_lo = a & 0xFFFFFFFFu, a_hi = a >> 32, b_lo = b & 0xFFFFFFFFu, b_hi = b >> 32;
  const std::uint64_t ll = a_lo * b_lo, lh = a_lo * b_hi, hl = a_hi * b_lo, hh = a_hi * b_hi;
  const std::uint64_t middle = (ll >> 32) + (lh & 0xFFFFFFFFu) + (hl & 0xFFFFFFFFu);
  return {hh + (lh >> 32) + (hl >> 32) + (middle >> 32), (middle << 32) | (ll & 0xFFFFFFFFu)};
}

// Philox4x64 with 10 rounds: Random123's philox4x64_R(10, counter, key).
PhiloxCounter philox4x64(PhiloxCounter counter, PhiloxKey key);

// What a key's draws are for. Separate streams keep, say, an individual's
// mutation independent of how many draws its parents' selection needed.
enum class Stream : std::uint32_t {
  initial = 1,   // random genomes of the first population (and AFPO newcomers)
  selection,     // tournaments
  crossover,
  mutation,
  survival,      // reserved for survival policies that draw
  migration,     // random emigrants, random destinations, random replacement
};

struct RngKey {
  std::uint64_t seed = 0;
  std::uint32_t island = 0;
  std::uint32_t generation = 0;
  std::uint32_t individual = 0;
  Stream stream = Stream::initial;
};

// The draws of one key: the Philox block with key {seed, stream} and counter
// {block, individual, generation, island}, for block = 0, 1, 2, ..., four
// 64-bit words per block, in order.
class Rng {
 public:
  explicit Rng(const RngKey& key);

  std::uint64_t next();                          // the next 64 random bits
  std::uint64_t words_drawn() const { return drawn_; }

 private:
  PhiloxKey key_{};
  PhiloxCounter counter_{};   // counter_[0] is the block index
  PhiloxCounter block_{};     // the current block's output
  unsigned used_ = 4;         // words of block_ already handed out
  std::uint64_t drawn_ = 0;
};

}  // namespace springbok
