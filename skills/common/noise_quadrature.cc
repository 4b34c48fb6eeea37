// Noise quadrature tables; see noise_quadrature.h.
#include "skills/common/noise_quadrature.h"

#include <cmath>

#include "libsim/geometry.h"

namespace stormer::skills {
namespace {

QuadratureAngles MakeAngles() {
  QuadratureAngles t;
  for (int j = 0; j < kQuadratureAngles; ++j) {
    const double phi = sim::kTwoPi * (j + 0.5) / kQuadratureAngles;
    t.c[j] = std::cos(phi);
    t.s[j] = std::sin(phi);
  }
  return t;
}

NoisePairTable MakePairs() {
  NoisePairTable t;
  // g, the real root of x^5 = x + 1, gives the 4-D sequence alpha_i = 1 / g^i.
  constexpr double g = 1.1673039782614187;
  double alpha[4];
  double a = 1.0;
  for (int i = 0; i < 4; ++i) alpha[i] = (a /= g);
  for (int j = 0; j < kNoisePairPoints; ++j) {
    double f[4];
    for (int i = 0; i < 4; ++i) {
      const double v = 0.5 + alpha[i] * (j + 1);
      f[i] = v - std::floor(v);
    }
    t.kx[j] = f[0] * std::cos(sim::kTwoPi * f[1]);
    t.ky[j] = f[0] * std::sin(sim::kTwoPi * f[1]);
    t.mx[j] = f[2] * std::cos(sim::kTwoPi * f[3]);
    t.my[j] = f[2] * std::sin(sim::kTwoPi * f[3]);
  }
  return t;
}

}  // namespace

const QuadratureAngles& PolarQuadratureAngles() {
  static const QuadratureAngles table = MakeAngles();
  return table;
}

const NoisePairTable& NoisePairPoints() {
  static const NoisePairTable table = MakePairs();
  return table;
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
int NoisePairPointsOutsideRing(double cx, double cy, double a, double b, double lo, double hi) {
  const NoisePairTable& t = NoisePairPoints();
  const double lo2 = lo * lo;
  const double hi2 = hi * hi;
  int outside = 0;
  for (int j = 0; j < kNoisePairPoints; ++j) {
    const double x = cx + a * t.kx[j] + b * t.mx[j];
    const double y = cy + a * t.ky[j] + b * t.my[j];
    const double d2 = x * x + y * y;
    outside += (d2 < lo2) | (d2 > hi2);
  }
  return outside;
}

}  // namespace stormer::skills
