// The simulator's random number generator (PHYSICS.md §13).
//
// The server draws from a clock-seeded std::mt19937 through std:: distributions, which are
// implementation-defined; bit-exact server noise is neither possible nor wanted. We use our own
// generator (xoshiro256**, seeded from (seed, stream) by splitmix64) and our own mapping from
// bits to uniform doubles, so a seed gives the same numbers on every standard library. Its
// whole state is four words and lives inside WorldState, so copying a world copies its future.
#pragma once

#include <cmath>
#include <cstdint>

namespace stormer::sim {

/// xoshiro256** with a splitmix64 seeder; 32 bytes of state, trivially copyable.
class Rng {
 public:
  /// Seeds from a seed and a stream number (independent streams for the same seed).
  explicit Rng(uint64_t seed = 0, uint64_t stream = 0) { Seed(seed, stream); }

  /// Re-seeds in place.
  void Seed(uint64_t seed, uint64_t stream = 0);

  /// The next 64 random bits.
  uint64_t NextU64() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

  /// Uniform in [lo, hi). Like the server, a range narrower than 1e-10 returns its midpoint
  /// and draws nothing.
  double Uniform(double lo, double hi) {
    if (hi - lo < 1e-10 && lo - hi < 1e-10) return 0.5 * (lo + hi);
    return lo + (hi - lo) * Uniform01();
  }

  /// True with probability p.
  bool Bernoulli(double p) { return Uniform01() < p; }

  /// A uniformly distributed direction as a unit vector (cos phi, sin phi), phi ~ U[-pi, pi),
  /// by rejection from the square (no trigonometry on the hot path).
  void UnitCircle(double* c, double* s) {
    for (;;) {
      const double x = 2.0 * Uniform01() - 1.0;
      const double y = 2.0 * Uniform01() - 1.0;
      const double r2 = x * x + y * y;
      if (r2 > 1.0 || r2 < 1e-12) continue;
      const double inv = 1.0 / std::sqrt(r2);
      *c = x * inv;
      *s = y * inv;
      return;
    }
  }

  /// The raw state, for hashing and serialisation.
  const uint64_t* state() const { return s_; }
  bool operator==(const Rng& o) const {
    return s_[0] == o.s_[0] && s_[1] == o.s_[1] && s_[2] == o.s_[2] && s_[3] == o.s_[3];
  }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

}  // namespace stormer::sim
