// The counter-based generator and the project's distributions: known-answer
// values pin Philox and the key layout; moments check the distributions.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <vector>

#include "body/distributions.hpp"
#include "body/random.hpp"

namespace springbok {
namespace {

// Random123's known-answer vectors for philox4x64_R(10, ctr, key)
TEST(Philox, MatchesRandom123KnownAnswers) {
  EXPECT_EQ(philox4x64({0, 0, 0, 0}, {0, 0}),
            (PhiloxCounter{0x16554d9eca36314cULL, 0xdb20fe9d672d0fdcULL, 0xd7e772cee186176bULL, 0x7e68b68aec7ba23bULL}));
  const std::uint64_t f = ~0ULL;
  EXPECT_EQ(philox4x64({f, f, f, f}, {f, f}),
            (PhiloxCounter{0x87b092c3013fe90bULL, 0x438c3c67be8d0224ULL, 0x9cc7d7c69cd777b6ULL, 0xa09caebf594f0ba0ULL}));
  EXPECT_EQ(philox4x64({0x243f6a8885a308d3ULL, 0x13198a2e03707344ULL, 0xa4093822299f31d0ULL, 0x082efa98ec4e6c89ULL},
                       {0x452821e638d01377ULL, 0xbe5466cf34e90c6cULL}),
            (PhiloxCounter{0xa528f45403e61d95ULL, 0x38c72dbd566e9788ULL, 0xa5a1610e72fd18b5ULL, 0x57bd43b5e52b7fe6ULL}));
}

TEST(Philox, WideMultiplyIsExact) {
  EXPECT_EQ(multiply_wide(~0ULL, ~0ULL).hi, ~0ULL - 1);
  EXPECT_EQ(multiply_wide(~0ULL, ~0ULL).lo, 1u);
  EXPECT_EQ(multiply_wide(1ULL << 63, 4).hi, 2u);
  EXPECT_EQ(multiply_wide(1ULL << 63, 4).lo, 0u);
  EXPECT_EQ(multiply_wide(0x123456789abcdefULL, 0xfedcba987654321ULL).hi, 0x121fa00ad77d74ULL);
  EXPECT_EQ(multiply_wide(0x123456789abcdefULL, 0xfedcba987654321ULL).lo, 0x22236d88fe5618cfULL);
}

// The key layout: word w of key (seed, island, generation, individual, stream)
// is word w % 4 of philox4x64({w / 4, individual, generation, island}, {seed, stream}).
TEST(Rng, DrawsArePhiloxBlocksOfTheKey) {
  Rng rng({42, 3, 7, 11, Stream::mutation});
  for (std::uint64_t block = 0; block < 3; ++block) {
    const PhiloxCounter expected =
        philox4x64({block, 11, 7, 3}, {42, static_cast<std::uint64_t>(Stream::mutation)});
    for (int w = 0; w < 4; ++w) EXPECT_EQ(rng.next(), expected[w]);
  }
  EXPECT_EQ(rng.words_drawn(), 12u);
}

TEST(Rng, FixedKeyGivesFixedValues) {
  // pinned: a change here changes every run's genomes
  Rng rng({1, 0, 0, 0, Stream::initial});
  const std::array<std::uint64_t, 4> first{rng.next(), rng.next(), rng.next(), rng.next()};
  EXPECT_EQ(first, (std::array<std::uint64_t, 4>{0x66387239d96c2992ULL, 0x6e3eeb840de668faULL, 0xb50319d6b017259bULL,
                                                     0x0143e22d19a96a8dULL}));
  Rng u({2024, 1, 2, 3, Stream::selection});
  EXPECT_EQ(uniform01(u), 0x1.ab040f827ca02p-1);
  EXPECT_EQ(uniform_below(u, 1000), 343u);
  EXPECT_EQ(normal(u), 0x1.0586dc9b28b3cp+1);
}

TEST(Rng, EveryKeyFieldChangesTheStream) {
  const RngKey base{5, 1, 2, 3, Stream::crossover};
  std::set<std::uint64_t> firsts;
  for (RngKey key : {base, RngKey{6, 1, 2, 3, Stream::crossover}, RngKey{5, 2, 2, 3, Stream::crossover},
                     RngKey{5, 1, 3, 3, Stream::crossover}, RngKey{5, 1, 2, 4, Stream::crossover},
                     RngKey{5, 1, 2, 3, Stream::mutation}}) {
    Rng rng(key);
    firsts.insert(rng.next());
  }
  EXPECT_EQ(firsts.size(), 6u);
}

TEST(Distributions, Uniform01MomentsAndRange) {
  Rng rng({7, 0, 0, 0, Stream::initial});
  const int n = 200000;
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.005);       // sd of the mean: 0.00065
  EXPECT_NEAR(var, 1.0 / 12.0, 0.002);
  EXPECT_LT(lo, 1e-4);
  EXPECT_GT(hi, 1.0 - 1e-4);
}

TEST(Distributions, UniformRealNeverReturnsItsUpperBound) {
  Rng rng({7, 0, 0, 0, Stream::initial});
  const double hi = std::nextafter(1.0, 2.0);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(uniform_real(rng, 1.0, hi), 1.0);
  EXPECT_EQ(uniform_real(rng, 3.0, 3.0), 3.0);
  for (int i = 0; i < 10000; ++i) {
    const double v = uniform_real(rng, -2.0, 5.0);
    ASSERT_GE(v, -2.0);
    ASSERT_LT(v, 5.0);
  }
}

TEST(Distributions, UniformBelowIsUnbiased) {
  Rng rng({8, 0, 0, 0, Stream::initial});
  const int n = 6, draws = 120000;
  std::array<int, 6> counts{};
  for (int i = 0; i < draws; ++i) {
    const auto v = uniform_below(rng, n);
    ASSERT_LT(v, 6u);
    ++counts[v];
  }
  double chi2 = 0;
  for (int c : counts) chi2 += (c - draws / 6.0) * (c - draws / 6.0) / (draws / 6.0);
  EXPECT_LT(chi2, 20.5);  // 5 degrees of freedom: p < 0.001
  EXPECT_EQ(uniform_below(rng, 1), 0u);

  // a bound just above 2^63: modulo reduction would put two thirds of the
  // draws below 2^62 (and in the top half hardly any); unbiased, it is half
  const std::uint64_t big = (1ULL << 63) + 1;
  int top_half = 0;
  for (int i = 0; i < 20000; ++i) top_half += uniform_below(rng, big) >= (big >> 1);
  EXPECT_NEAR(top_half / 20000.0, 0.5, 0.02);
}

TEST(Distributions, UniformIntCoversItsClosedRange) {
  Rng rng({9, 0, 0, 0, Stream::initial});
  std::set<std::int64_t> seen;
  for (int i = 0; i < 2000; ++i) {
    const auto v = uniform_int(rng, -3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 7u);
}

TEST(Distributions, NormalMoments) {
  Rng rng({10, 0, 0, 0, Stream::mutation});
  const int n = 200000;
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = normal(rng);
    m1 += z;
    m2 += z * z;
    m3 += z * z * z;
    m4 += z * z * z * z;
  }
  m1 /= n, m2 /= n, m3 /= n, m4 /= n;
  EXPECT_NEAR(m1, 0.0, 0.01);   // sd 0.0022
  EXPECT_NEAR(m2, 1.0, 0.02);   // sd 0.0032
  EXPECT_NEAR(m3, 0.0, 0.05);   // sd 0.0055
  EXPECT_NEAR(m4, 3.0, 0.1);    // sd 0.022
}

TEST(Distributions, BernoulliRate) {
  Rng rng({11, 0, 0, 0, Stream::crossover});
  int hits = 0;
  for (int i = 0; i < 100000; ++i) hits += bernoulli(rng, 0.3);
  EXPECT_NEAR(hits / 100000.0, 0.3, 0.006);
  EXPECT_FALSE(bernoulli(rng, 0.0));
  EXPECT_TRUE(bernoulli(rng, 1.0));
}

TEST(Distributions, ShuffleIsAUniformPermutation) {
  Rng rng({12, 0, 0, 0, Stream::migration});
  std::map<std::vector<int>, int> counts;
  const int draws = 60000;
  for (int i = 0; i < draws; ++i) {
    std::vector<int> v{0, 1, 2};
    shuffle(v, rng);
    ++counts[v];
  }
  ASSERT_EQ(counts.size(), 6u);
  for (const auto& [perm, c] : counts) EXPECT_NEAR(c / double(draws), 1.0 / 6.0, 0.01);
  std::vector<int> big(100);
  std::iota(big.begin(), big.end(), 0);
  shuffle(big, rng);
  std::vector<int> sorted = big;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 100; ++i) EXPECT_EQ(sorted[i], i);
}

}  // namespace
}  // namespace springbok
