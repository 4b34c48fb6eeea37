// Tests of librl/rng.cc: known answers of splitmix64 and xoshiro256**, determinism, streams, and
// the bit-to-number mappings.
#include "librl/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace stormer::rl {
namespace {

TEST(SplitMix64, KnownAnswers) {
  // Reference values of splitmix64 seeded with 0 (Vigna's splitmix64.c).
  uint64_t state = 0;
  EXPECT_EQ(SplitMix64(&state), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(SplitMix64(&state), 0x6E789E6AA1B965F4ULL);
}

TEST(Rng, XoshiroKnownAnswers) {
  // xoshiro256** from the state {1, 2, 3, 4} (first output rotl(2 * 5, 7) * 9 = 11520).
  Rng rng = Rng::FromState({1, 2, 3, 4});
  EXPECT_EQ(rng.NextU64(), 11520u);
  EXPECT_EQ(rng.NextU64(), 0u);
  EXPECT_EQ(rng.NextU64(), 1509978240u);
  EXPECT_EQ(rng.NextU64(), 1215971899390074240u);
}

TEST(Rng, SameSeedAndStreamSameSequence) {
  Rng a(42, 3);
  Rng b(42, 3);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.NextU64(), b.NextU64());
}

TEST(Rng, StreamsAndSeedsDiffer) {
  std::set<uint64_t> firsts;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    for (uint64_t stream = 0; stream < 10; ++stream) firsts.insert(Rng(seed, stream).NextU64());
  }
  EXPECT_EQ(firsts.size(), 100u);
}

TEST(Rng, StateRoundTrip) {
  Rng a(7, 1);
  for (int i = 0; i < 5; ++i) a.NextU64();
  Rng b = Rng::FromState(a.state());
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.NextU64(), b.NextU64());
  // The all-zero state is invalid for xoshiro and replaced by Rng(0, 0).
  Rng zero = Rng::FromState({0, 0, 0, 0});
  Rng ref(0, 0);
  EXPECT_EQ(zero.NextU64(), ref.NextU64());
}

TEST(Rng, UniformHas53BitGranularityAndRange) {
  Rng rng(1);
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double scaled = u * 9007199254740992.0;  // 2^53
    ASSERT_EQ(scaled, std::floor(scaled));
    sum += u;
  }
  // Mean of U[0,1): standard error sqrt(1/12/n) = 6.5e-4; 6 sigma.
  EXPECT_NEAR(sum / n, 0.5, 0.004);
  // The mapping is (x >> 11) * 2^-53.
  Rng a(5);
  Rng b(5);
  EXPECT_EQ(a.Uniform(), static_cast<double>(b.NextU64() >> 11) / 9007199254740992.0);
}

TEST(Rng, UniformRange) {
  Rng rng(2);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.Uniform(-3.0, 5.0);
    ASSERT_GE(u, -3.0);
    ASSERT_LT(u, 5.0);
  }
}

TEST(Rng, UniformIntIsInRangeAndUnbiased) {
  Rng rng(3);
  const int n = 7;
  const int draws = 70000;
  std::vector<int> counts(n, 0);
  for (int i = 0; i < draws; ++i) {
    const int k = rng.UniformInt(n);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, n);
    ++counts[k];
  }
  // Chi-square with 6 degrees of freedom; P(chi2 > 22.46) = 0.001.
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - 10000.0) * (c - 10000.0) / 10000.0;
  EXPECT_LT(chi2, 22.46);
  EXPECT_EQ(rng.UniformInt(1), 0);
  // A bound near 2^64 exercises the rejection branch without bias towards small values.
  Rng big(4);
  const uint64_t bound = (1ULL << 63) + (1ULL << 62);
  int low = 0;
  for (int i = 0; i < 10000; ++i) {
    const uint64_t v = big.UniformInt(bound);
    ASSERT_LT(v, bound);
    if (v < bound / 2) ++low;
  }
  EXPECT_NEAR(low / 10000.0, 0.5, 0.03);
}

TEST(Rng, BernoulliRateAndDrawCount) {
  Rng rng(4);
  int hits = 0;
  for (int i = 0; i < 100000; ++i) hits += rng.Bernoulli(0.3) ? 1 : 0;
  EXPECT_NEAR(hits / 100000.0, 0.3, 0.006);  // ~4 standard errors.
  // Bernoulli consumes exactly one draw whatever p is.
  Rng a(9);
  Rng b(9);
  EXPECT_FALSE(a.Bernoulli(0.0));
  EXPECT_TRUE(b.Bernoulli(1.0));
  EXPECT_EQ(a.NextU64(), b.NextU64());
}

TEST(DeriveSeed, DependsOnEveryArgumentAndOrder) {
  const uint64_t base = DeriveSeed(1, 2, 3, 4);
  EXPECT_EQ(base, DeriveSeed(1, 2, 3, 4));
  EXPECT_NE(base, DeriveSeed(0, 2, 3, 4));
  EXPECT_NE(base, DeriveSeed(1, 0, 3, 4));
  EXPECT_NE(base, DeriveSeed(1, 2, 0, 4));
  EXPECT_NE(base, DeriveSeed(1, 2, 3, 0));
  EXPECT_NE(DeriveSeed(1, 2, 3), DeriveSeed(1, 3, 2));
  std::set<uint64_t> seen;
  for (uint64_t c = 0; c < 100; ++c) {
    for (uint64_t t = 0; t < 100; ++t) seen.insert(DeriveSeed(17, c, t));
  }
  EXPECT_EQ(seen.size(), 10000u);
}

}  // namespace
}  // namespace stormer::rl
