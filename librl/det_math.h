// Deterministic exp, tanh and logistic for the nets' activations.
//
// libm's exp and tanh differ between implementations (and glibc picks FMA variants at run time
// by CPU), so a net evaluated with them may differ in the last bits from one machine to the next.
// These are plain double arithmetic in a fixed order (the build has -ffp-contract=off), so the
// same weights give the same outputs everywhere; they are also several times faster than
// std::tanh. Accuracy: relative error below 2e-16 for exp on [-40, 40], absolute error below
// 4e-16 for tanh and logistic, which is far below anything a value net can notice.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace stormer::rl {

/// 2^k for an integral double k with |k| <= 1022, from the exponent bits. Pure double and
/// 64-bit integer arithmetic (no float-to-int conversion that widens), so that loops over it
/// vectorise: k + 1.5 * 2^52 is exact and holds k in its low mantissa bits.
inline double DetPow2(double k) {
  constexpr double kMagic = 0x1.8p52;
  constexpr uint64_t kMagicBits = 0x4338000000000000ULL;  // the bits of kMagic
  const double m = k + kMagic;
  uint64_t bits;
  std::memcpy(&bits, &m, sizeof bits);
  bits = (bits - kMagicBits + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return scale;
}

/// e^x for |x| <= 40: x = k ln2 + r with |r| <= ln2/2, e^r by its degree-13 Taylor polynomial,
/// 2^k from the exponent bits. Branch-free, so that loops over it vectorise (the result is the
/// same in every SIMD lane width: only exact conversions and IEEE + - * /).
inline double DetExp(double x) {
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // high bits of ln 2 (exact k*kLn2Hi)
  constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi
  const double t = x * kLog2e;
  const double k = static_cast<double>(static_cast<int>(t + (t >= 0.0 ? 0.5 : -0.5)));
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  return p * DetPow2(k);
}

/// tanh(z) for |z| <= 20 (callers clip to +-7): 1 - 2/(e^{2|z|} + 1), sign restored.
inline double DetTanh(double z) {
  const double a = z < 0.0 ? -z : z;
  const double t = 1.0 - 2.0 / (DetExp(2.0 * a) + 1.0);
  return z < 0.0 ? -t : t;
}

/// The logistic 1/(1 + e^{-z}) for |z| <= 40 (callers clip to +-16).
inline double DetLogistic(double z) { return 1.0 / (1.0 + DetExp(-z)); }

}  // namespace stormer::rl
