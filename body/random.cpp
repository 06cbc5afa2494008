#include "body/random.hpp"

namespace springbok {

namespace {

// Random123's constants: the multipliers, and the Weyl sequence (golden ratio
// and sqrt(3) - 1 in 64-bit fixed point) that bumps the key between rounds.
constexpr std::uint64_t kM0 = 0xD2E7470EE14C6C93ULL;
constexpr std::uint64_t kM1 = 0xCA5A826395121157ULL;
constexpr std::uint64_t kW0 = 0x9E3779B97F4A7C15ULL;
constexpr std::uint64_t kW1 = 0xBB67AE8584CAA73BULL;

PhiloxCounter round(const PhiloxCounter& c, const PhiloxKey& k) {
  const WideProduct p0 = multiply_wide(kM0, c[0]);
  const WideProduct p1 = multiply_wide(kM1, c[2]);
  return {p1.hi ^ c[1] ^ k[0], p1.lo, p0.hi ^ c[3] ^ k[1], p0.lo};
}

}  // namespace

PhiloxCounter philox4x64(PhiloxCounter counter, PhiloxKey key) {
  for (int r = 0; r < 10; ++r) {
    if (r > 0) {
      key[0] += kW0;
      key[1] += kW1;
    }
    counter = round(counter, key);
  }
  return counter;
}

Rng::Rng(const RngKey& key)
    : key_{key.seed, static_cast<std::uint64_t>(key.stream)},
      counter_{0, key.individual, key.generation, key.island} {}

std::uint64_t Rng::next() {
  if (used_ == 4) {
    block_ = philox4x64(counter_, key_);
    ++counter_[0];
    used_ = 0;
  }
  ++drawn_;
  return block_[used_++];
}

}  // namespace springbok
