// Tests of librl/det_math.h against libm (an independent reference) and for exact symmetry.
#include "librl/det_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace stormer::rl {
namespace {

TEST(DetMath, ExpMatchesLibmToTwoUlpOnTheActivationRange) {
  double worst = 0.0;
  for (int i = -400000; i <= 400000; ++i) {
    const double x = i * 1e-4;  // [-40, 40]
    const double ref = std::exp(x);
    worst = std::max(worst, std::fabs(DetExp(x) - ref) / ref);
  }
  EXPECT_LT(worst, 4.5e-16) << worst;
  EXPECT_EQ(DetExp(0.0), 1.0);
}

TEST(DetMath, TanhAndLogisticMatchLibm) {
  double worst_tanh = 0.0, worst_logistic = 0.0;
  for (int i = -160000; i <= 160000; ++i) {
    const double z = i * 1e-4;  // [-16, 16]
    if (std::fabs(z) <= 7.0)
      worst_tanh = std::max(worst_tanh, std::fabs(DetTanh(z) - std::tanh(z)));
    worst_logistic =
        std::max(worst_logistic, std::fabs(DetLogistic(z) - 1.0 / (1.0 + std::exp(-z))));
  }
  EXPECT_LT(worst_tanh, 4e-16) << worst_tanh;
  EXPECT_LT(worst_logistic, 4e-16) << worst_logistic;
}

TEST(DetMath, TanhIsOddAndBounded) {
  for (double z : {1e-300, 1e-12, 0.1, 0.5, 1.0, 3.0, 7.0}) {
    EXPECT_EQ(DetTanh(-z), -DetTanh(z));
    EXPECT_LT(std::fabs(DetTanh(z)), 1.0);
  }
  EXPECT_EQ(DetTanh(0.0), 0.0);
}

}  // namespace
}  // namespace stormer::rl

// The bits of DetExp, DetTanh and DetLogistic over their range, pinned: a rewrite of the
// polynomial or of the 2^k construction (e.g. to let loops vectorise) must not change one bit,
// or every net output, trained weight and benchmark count would move.
TEST(DetMath, BitsArePinned) {
  uint64_t h = 0xcbf29ce484222325ULL;
  auto mix = [&h](double v) {
    uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    h ^= b;
    h *= 0x100000001b3ULL;
  };
  for (int i = 0; i <= 100000; ++i) {
    const double x = -40.0 + 80.0 * i / 100000.0;
    mix(stormer::rl::DetExp(x));
    mix(stormer::rl::DetTanh(x * 0.25));
    mix(stormer::rl::DetLogistic(x * 0.5));
  }
  EXPECT_EQ(h, 0xc1a5b298d5dd21a0ULL);
}
