// Tests of libsim/geometry.h: the trigonometry memo gives exactly Vec2::Th and Vec2::Rotated.
#include "libsim/geometry.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "libsim/rng.h"

namespace stormer::sim {
namespace {

uint64_t Bits(double v) {
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

TEST(TrigMemo, GivesExactlyThAndRotatedWithRepeatedAndSignedZeroKeys) {
  TrigMemo memo;
  Rng rng(5, 5);
  Vec2 v{1.0, 2.0};
  double a = 0.3;
  for (int i = 0; i < 20000; ++i) {
    // Keys repeat often (the memo's case) and change sometimes, signed zeros included.
    const double u = rng.Uniform01();
    if (u < 0.3) v = {rng.Uniform(-5, 5), rng.Uniform(-5, 5)};
    if (u > 0.97) v = {rng.Uniform(-5, 5), rng.Uniform01() < 0.5 ? 0.0 : -0.0};
    if (rng.Uniform01() < 0.3) a = rng.Uniform(-7, 7);
    if (rng.Uniform01() < 0.01) a = rng.Uniform01() < 0.5 ? 0.0 : -0.0;
    ASSERT_EQ(Bits(memo.Th(v)), Bits(v.Th())) << i;
    const Vec2 w{rng.Uniform(-3, 3), rng.Uniform(-3, 3)};
    const Vec2 r = memo.Rotated(w, a);
    const Vec2 e = w.Rotated(a);
    ASSERT_EQ(Bits(r.x), Bits(e.x)) << i;
    ASSERT_EQ(Bits(r.y), Bits(e.y)) << i;
  }
  // atan2 tells -0 from +0: a memo keyed by value would return pi for -pi here.
  EXPECT_EQ(memo.Th({-1.0, 0.0}), (Vec2{-1.0, 0.0}).Th());
  EXPECT_EQ(memo.Th({-1.0, -0.0}), (Vec2{-1.0, -0.0}).Th());
  EXPECT_LT(memo.Th({-1.0, -0.0}), 0.0);
}

}  // namespace
}  // namespace stormer::sim
