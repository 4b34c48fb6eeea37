// Implementation of the librl generator: splitmix64 seeding and xoshiro256** (see rng.h).
#include "librl/rng.h"

namespace stormer::rl {
namespace {

constexpr uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

uint64_t SplitMix64(uint64_t* state) {
  *state += kGolden;
  uint64_t z = *state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

uint64_t Mix64(uint64_t x) { return SplitMix64(&x); }

uint64_t DeriveSeed(uint64_t seed, uint64_t a, uint64_t b, uint64_t c) {
  // A chained hash: each stage mixes the previous result with one counter; the distinct
  // per-position constants keep (a, b) and (b, a) apart.
  uint64_t h = Mix64(seed ^ 0x243F6A8885A308D3ULL);
  h = Mix64(h ^ Mix64(a + 0x13198A2E03707344ULL));
  h = Mix64(h ^ Mix64(b + 0xA4093822299F31D0ULL));
  h = Mix64(h ^ Mix64(c + 0x082EFA98EC4E6C89ULL));
  return h;
}

Rng::Rng(uint64_t seed, uint64_t stream) {
  uint64_t sm = Mix64(seed) ^ Mix64(Mix64(stream) + 0xD1B54A32D192ED03ULL);
  for (uint64_t& word : s_) word = SplitMix64(&sm);
  if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) s_[0] = 1;
}

Rng Rng::FromState(const StateWords& state) {
  Rng rng;
  rng.set_state(state);
  return rng;
}

void Rng::set_state(const StateWords& state) {
  if ((state[0] | state[1] | state[2] | state[3]) == 0) {
    s_ = Rng(0, 0).s_;
  } else {
    s_ = state;
  }
}

uint64_t Rng::NextU64() {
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

double Rng::Uniform() {
  constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;  // 2^-53, exact
  return static_cast<double>(NextU64() >> 11) * kTwoPowMinus53;
}

double Rng::Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

uint64_t Rng::UniformInt(uint64_t n) {
  // Reject the lowest (2^64 mod n) raw values; the rest is a whole number of copies of [0, n).
  const uint64_t threshold = (0 - n) % n;
  for (;;) {
    const uint64_t r = NextU64();
    if (r >= threshold) return r % n;
  }
}

int Rng::UniformInt(int n) { return static_cast<int>(UniformInt(static_cast<uint64_t>(n))); }

bool Rng::Bernoulli(double p) { return Uniform() < p; }

}  // namespace stormer::rl
