// Tests of libsim/rng.h/.cc (PHYSICS.md §13, ARCHITECTURE.md "Habits"): seeding by (seed,
// stream), a known-answer check against the reference splitmix64 / xoshiro256** algorithms, the
// mapping from bits to uniform doubles, the narrow-range rule, Bernoulli, UnitCircle, and copies.
//
// The statistical checks use fixed seeds and 6-sigma bounds, so they are deterministic and
// cannot be flaky; they fail only if the distribution is wrong.
#include "libsim/rng.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "libsim/geometry.h"

namespace stormer::sim {
namespace {

constexpr int kDraws = 200000;

std::vector<uint64_t> Sequence(Rng rng, int n) {
  std::vector<uint64_t> v(n);
  for (uint64_t& x : v) x = rng.NextU64();
  return v;
}

TEST(RngTest, SameSeedAndStreamGiveTheSameSequence) {
  EXPECT_EQ(Sequence(Rng(42, 3), 1000), Sequence(Rng(42, 3), 1000));
  EXPECT_EQ(Sequence(Rng(0, 0), 1000), Sequence(Rng(), 1000));  // the defaults are (0, 0)
}

TEST(RngTest, DifferentStreamOrSeedGivesADifferentSequence) {
  const std::vector<uint64_t> base = Sequence(Rng(42, 3), 64);
  for (uint64_t stream : {0ull, 1ull, 2ull, 4ull, 0x2B2ull}) {
    SCOPED_TRACE(stream);
    const std::vector<uint64_t> other = Sequence(Rng(42, stream), 64);
    int equal = 0;
    for (int i = 0; i < 64; ++i) equal += base[i] == other[i];
    EXPECT_EQ(equal, 0);
  }
  for (uint64_t seed : {0ull, 41ull, 43ull, 42ull << 32}) {
    SCOPED_TRACE(seed);
    const std::vector<uint64_t> other = Sequence(Rng(seed, 3), 64);
    int equal = 0;
    for (int i = 0; i < 64; ++i) equal += base[i] == other[i];
    EXPECT_EQ(equal, 0);
  }
  EXPECT_FALSE(Rng(1, 0) == Rng(2, 0));
  EXPECT_FALSE(Rng(1, 0) == Rng(1, 1));
}

TEST(RngTest, SeedInPlaceEqualsAFreshGenerator) {
  Rng r(7, 7);
  for (int i = 0; i < 10; ++i) r.NextU64();
  r.Seed(99, 5);
  EXPECT_TRUE(r == Rng(99, 5));
  r.Seed(99);
  EXPECT_TRUE(r == Rng(99, 0));
}

TEST(RngTest, KnownAnswerAgainstReferenceSplitMixAndXoshiro) {
  // Seed() feeds x = seed ^ (stream * C + D) to splitmix64; with stream 0 and seed = D the
  // splitmix64 state starts at 0, whose first four outputs are the published reference values.
  Rng r(0x8CB92BA72F3D8DD7ULL, 0);
  EXPECT_EQ(r.state()[0], 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(r.state()[1], 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(r.state()[2], 0x06C45D188009454FULL);
  EXPECT_EQ(r.state()[3], 0xF88BB8A8724C81ECULL);
  // xoshiro256** outputs from that state (computed with Blackman & Vigna's reference code).
  EXPECT_EQ(r.NextU64(), 0x99EC5F36CB75F2B4ULL);
  EXPECT_EQ(r.NextU64(), 0xBF6E1F784956452AULL);
  EXPECT_EQ(r.NextU64(), 0x1A5F849D4933E6E0ULL);
}

TEST(RngTest, Uniform01MapsTheTop53Bits) {
  Rng a(5, 1);
  Rng b(5, 1);
  for (int i = 0; i < 100; ++i) {
    const uint64_t bits = a.NextU64();
    EXPECT_EQ(b.Uniform01(), static_cast<double>(bits >> 11) / 9007199254740992.0);
  }
}

TEST(RngTest, Uniform01RangeMeanAndVariance) {
  Rng r(2024, 0);
  double sum = 0.0, sum_sq = 0.0, lo = 1.0, hi = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = r.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::fmin(lo, u);
    hi = std::fmax(hi, u);
    sum += u;
    sum_sq += (u - 0.5) * (u - 0.5);
  }
  const double n = kDraws;
  // Mean 1/2, sd 1/sqrt(12): 6 sigma of the mean = 6 * 0.2887 / sqrt(n).
  EXPECT_NEAR(sum / n, 0.5, 6.0 * std::sqrt(1.0 / 12.0 / n));
  // E (u - 1/2)^2 = 1/12 with Var = 1/80 - 1/144 = 1/180.
  EXPECT_NEAR(sum_sq / n, 1.0 / 12.0, 6.0 * std::sqrt(1.0 / 180.0 / n));
  // The extremes come within a few expected gaps (1/n) of the ends.
  EXPECT_LT(lo, 20.0 / n);
  EXPECT_GT(hi, 1.0 - 20.0 / n);
}

TEST(RngTest, UniformRangeAndMean) {
  Rng r(11, 2);
  const double lo = -3.0, hi = 5.0;
  double sum = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = r.Uniform(lo, hi);
    ASSERT_GE(u, lo);
    ASSERT_LT(u, hi);
    sum += u;
  }
  EXPECT_NEAR(sum / kDraws, 1.0, 6.0 * (hi - lo) * std::sqrt(1.0 / 12.0 / kDraws));
}

TEST(RngTest, NarrowRangeReturnsTheMidpointAndDrawsNothing) {
  Rng r(3, 3);
  r.NextU64();
  const Rng before = r;
  EXPECT_EQ(r.Uniform(1.0, 1.0), 1.0);
  EXPECT_EQ(r.Uniform(0.0, 5e-11), 2.5e-11);
  EXPECT_EQ(r.Uniform(-0.0, 0.0), 0.0);       // e.g. turn noise U[-r, r] with player_rand 0
  EXPECT_EQ(r.Uniform(5e-11, 0.0), 2.5e-11);  // reversed, still narrower than 1e-10
  EXPECT_TRUE(r == before) << "a narrow-range draw advanced the generator";
  // The next draw is the one that would have come without the narrow calls.
  Rng fresh = before;
  EXPECT_EQ(r.NextU64(), fresh.NextU64());
}

TEST(RngTest, RangeOfExactly1em10Draws) {
  Rng r(3, 4);
  const Rng before = r;
  const double u = r.Uniform(0.0, 1e-10);  // hi - lo == 1e-10 is not narrower than 1e-10
  EXPECT_FALSE(r == before);
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1e-10);
}

TEST(RngTest, BernoulliRate) {
  for (double p : {0.05, 0.3, 0.5, 0.9}) {
    SCOPED_TRACE(p);
    Rng r(77, static_cast<uint64_t>(p * 100));
    int hits = 0;
    for (int i = 0; i < kDraws; ++i) hits += r.Bernoulli(p);
    EXPECT_NEAR(static_cast<double>(hits) / kDraws, p, 6.0 * std::sqrt(p * (1 - p) / kDraws));
  }
  Rng r(78, 0);
  for (int i = 0; i < 10000; ++i) {
    ASSERT_FALSE(r.Bernoulli(0.0));
    ASSERT_TRUE(r.Bernoulli(1.0));
  }
}

TEST(RngTest, UnitCircleGivesUnitVectorsWithUniformAngle) {
  constexpr int kBins = 12;
  constexpr int kN = 120000;
  std::array<int, kBins> bins{};
  Rng r(9, 9);
  double sum_c = 0.0, sum_s = 0.0;
  for (int i = 0; i < kN; ++i) {
    double c = 2.0, s = 2.0;
    r.UnitCircle(&c, &s);
    ASSERT_NEAR(c * c + s * s, 1.0, 1e-14);
    sum_c += c;
    sum_s += s;
    const double phi = std::atan2(s, c);  // [-pi, pi]
    int b = static_cast<int>((phi + kPi) / kTwoPi * kBins);
    if (b == kBins) b = kBins - 1;
    bins[b]++;
  }
  // Chi-square with 11 degrees of freedom: mean 11, sd 4.7; 60 is beyond the 1e-7 quantile.
  const double expected = static_cast<double>(kN) / kBins;
  double chi2 = 0.0;
  for (int n : bins) chi2 += (n - expected) * (n - expected) / expected;
  EXPECT_LT(chi2, 60.0);
  // E cos = E sin = 0, Var = 1/2 each.
  EXPECT_NEAR(sum_c / kN, 0.0, 6.0 * std::sqrt(0.5 / kN));
  EXPECT_NEAR(sum_s / kN, 0.0, 6.0 * std::sqrt(0.5 / kN));
}

TEST(RngTest, UnitCircleQuadrantsAreBalanced) {
  // A sign error in the rejection sampler would empty quadrants; check all four get ~1/4.
  std::array<int, 4> quadrant{};
  Rng r(10, 1);
  constexpr int kN = 40000;
  for (int i = 0; i < kN; ++i) {
    double c, s;
    r.UnitCircle(&c, &s);
    quadrant[(c < 0 ? 1 : 0) + (s < 0 ? 2 : 0)]++;
  }
  for (int q : quadrant)
    EXPECT_NEAR(q / static_cast<double>(kN), 0.25, 6.0 * std::sqrt(0.1875 / kN));
}

TEST(RngTest, CopyingCopiesTheFuture) {
  Rng a(123, 4);
  for (int i = 0; i < 17; ++i) a.NextU64();
  Rng b = a;
  EXPECT_TRUE(a == b);
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(a.NextU64(), b.NextU64());
    ASSERT_EQ(a.Uniform01(), b.Uniform01());
  }
  // Independent afterwards: advancing one does not move the other.
  const Rng snapshot = b;
  a.NextU64();
  EXPECT_TRUE(b == snapshot);
  EXPECT_FALSE(a == b);
}

TEST(RngTest, StateIsNeverAllZero) {
  for (uint64_t seed = 0; seed < 1000; ++seed) {
    const Rng r(seed, seed % 7);
    const uint64_t* s = r.state();
    ASSERT_NE(s[0] | s[1] | s[2] | s[3], 0u) << seed;
  }
}

}  // namespace
}  // namespace stormer::sim
