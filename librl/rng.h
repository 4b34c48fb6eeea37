// Deterministic pseudo-random numbers for librl.
//
// xoshiro256** (Blackman & Vigna, "Scrambled linear pseudorandom number generators", 2018/2021)
// seeded through splitmix64 (Steele, Lea & Flood 2014) from a (seed, stream) pair, plus our own
// mappings from 64-bit words to uniform doubles, bounded integers and Bernoulli draws. We never use
// the std:: distributions (their output differs between standard libraries) nor Eigen's Random()
// (built on std::rand), so a given (seed, stream) yields the same numbers on every platform.
//
// Trainers derive independent generators from counters (seed, cycle, trial, ...) with DeriveSeed,
// which keeps results independent of thread scheduling and makes a resumed run identical to an
// uninterrupted one.
#pragma once

#include <array>
#include <cstdint>

namespace stormer::rl {

// One step of splitmix64: advances *state by the golden-ratio increment and returns a
// well-mixed 64-bit word.
uint64_t SplitMix64(uint64_t* state);

// A stateless 64-bit mixing function (the splitmix64 finaliser applied to x + golden ratio).
// Bijective, so distinct inputs give distinct outputs.
uint64_t Mix64(uint64_t x);

// Derives a child seed from a parent seed and up to three counters (e.g. cycle, trial, step).
// Different argument tuples give (with overwhelming probability) unrelated seeds; the result does
// not depend on anything but the arguments.
uint64_t DeriveSeed(uint64_t seed, uint64_t a, uint64_t b = 0, uint64_t c = 0);

// xoshiro256** generator. Copyable value type; copy it to fork an identical stream.
class Rng {
 public:
  // The raw generator state (four 64-bit words, never all zero).
  using StateWords = std::array<uint64_t, 4>;

  // Seeds the generator from (seed, stream): generators with the same seed and different streams
  // are independent for all practical purposes.
  explicit Rng(uint64_t seed, uint64_t stream = 0);

  // Builds a generator from raw state words (for checkpoints and known-answer tests). An all-zero
  // state is replaced by the state of Rng(0, 0), since xoshiro cannot leave it.
  static Rng FromState(const StateWords& state);

  // Next raw 64-bit output.
  uint64_t NextU64();

  // Uniform double in [0, 1) with 53 random bits: (NextU64() >> 11) * 2^-53.
  double Uniform();

  // Uniform double in [lo, hi) (lo + (hi - lo) * Uniform(); hi itself is not excluded exactly
  // when rounding makes lo + (hi - lo) * u == hi, which can happen only for u close to 1).
  double Uniform(double lo, double hi);

  // Uniform integer in [0, n) without modulo bias (rejection of the low remainder). n must be
  // >= 1; n == 1 returns 0 but still consumes one draw.
  uint64_t UniformInt(uint64_t n);

  // Uniform int in [0, n), n >= 1 (convenience overload for action indices).
  int UniformInt(int n);

  // True with probability p (Uniform() < p): p <= 0 is never, p >= 1 always. Consumes exactly one
  // draw whatever p is, so the stream position does not depend on p.
  bool Bernoulli(double p);

  // The current raw state (to save in a checkpoint).
  const StateWords& state() const { return s_; }

  // Replaces the raw state (from a checkpoint); all-zero is handled as in FromState.
  void set_state(const StateWords& state);

 private:
  Rng() = default;
  StateWords s_{};
};

}  // namespace stormer::rl
