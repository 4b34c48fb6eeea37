// Toy MDPs with known optimal values for the librl tests (no soccer): a 1-D corridor (optionally
// stochastic, optionally with several value nets) and a 2-D point navigation task with many
// actions (exercises the parallel lookahead, multi-net routing and noisy steps).
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "librl/mdp.h"
#include "librl/net.h"
#include "librl/rng.h"

namespace stormer::rl::testing {

// Corridor of cells 0 .. length-1; the goal S+ is cell `length`, the failure S- is cell -1.
// Actions: 0 = left, 1 = stay, 2 = right. A move is executed with probability success_prob in the
// real (noisy) step, otherwise the agent stays; the model always executes it.
struct CorridorState {
  int pos = 0;
};

class Corridor {
 public:
  using State = CorridorState;
  struct Options {
    int length = 8;             // Non-terminal cells.
    double step_cost = 0.05;    // c_step.
    double success_prob = 1.0;  // Probability that the real step executes the move.
    int num_nets = 1;           // Value nets: net index = pos % num_nets.
    int max_steps = 0;          // 0: 3 * length.
  };

  Corridor() : Corridor(Options{}) {}
  explicit Corridor(const Options& options) : o_(options) {}

  State Reset(uint64_t seed) const {
    Rng rng(seed, 7);
    return State{rng.UniformInt(o_.length)};
  }
  int NumActions() const { return 3; }
  void Successor(const State& s, int a, State* out) const { out->pos = s.pos + (a - 1); }
  void Step(const State& s, int a, Rng* rng, State* out) const {
    const bool executed = rng->Bernoulli(o_.success_prob);
    out->pos = executed ? s.pos + (a - 1) : s.pos;
  }
  Terminal Classify(const State& s) const {
    if (s.pos >= o_.length) return Terminal::kSuccess;
    if (s.pos < 0) return Terminal::kFailure;
    return Terminal::kNone;
  }
  double StepCost() const { return o_.step_cost; }
  int MaxSteps() const { return o_.max_steps > 0 ? o_.max_steps : 3 * o_.length; }
  int NumFeatures() const { return 1; }
  void Features(const State& s, double* out) const { out[0] = s.pos; }
  int NumNets() const { return o_.num_nets; }
  int NetIndex(const State& s) const {
    const int m = s.pos % o_.num_nets;
    return m < 0 ? m + o_.num_nets : m;
  }

  // Optimal expected cost-to-go from cell pos: with d = length - pos steps to the goal and move
  // probability p, J(d) = (d - p) c / p (J(1) = (1-p) c / p; each further cell adds c / p).
  // p = 1 gives (d - 1) c, the noise-free model's value.
  double OptimalCost(int pos, double p) const {
    const double d = o_.length - pos;
    return (d - p) * o_.step_cost / p;
  }
  // Value under the noise-free model (what RTDP with model lookahead learns).
  double ModelCost(int pos) const { return OptimalCost(pos, 1.0); }

  const Options& options() const { return o_; }

  // A value net for this MDP: 1 - 8 tanh - 1 linear, input scaled by 1 / length. (A linear
  // output fits the exactly linear optimal J down to 0; a logistic output approaches 0 only
  // slowly because its derivative o (1 - o) vanishes there.)
  Net MakeNet(uint64_t seed, int hidden = 8) const {
    Net net = Net::Mlp(1, {hidden}, 1, Activation::kTanh, Activation::kLinear);
    net.SetInputScale(0, 1.0 / o_.length);
    Rng rng(seed, 99);
    net.InitUniform(0.5, &rng);
    return net;
  }
  std::vector<Net> MakeNets(uint64_t seed, int hidden = 8) const {
    std::vector<Net> nets;
    for (int k = 0; k < o_.num_nets; ++k) nets.push_back(MakeNet(seed + k, hidden));
    return nets;
  }

 private:
  Options o_;
};

// Point navigation in the box [-1, 1]^2: reach the disc of radius 0.2 around the origin (S+)
// without leaving the box (S-). 96 actions = moves of 0.15 in directions 360 * a / 96 degrees; the
// real step adds uniform noise of +-0.03 per coordinate. Two value nets (x < 0 and x >= 0).
struct PointState {
  double x = 0.0;
  double y = 0.0;
};

class PointNav {
 public:
  using State = PointState;
  static constexpr int kActions = 96;
  static constexpr double kStep = 0.15;
  static constexpr double kNoise = 0.03;
  static constexpr double kGoalRadius = 0.2;

  PointNav() {
    for (int a = 0; a < kActions; ++a) {
      const double angle = 2.0 * std::numbers::pi * a / kActions;
      dx_.push_back(kStep * std::cos(angle));
      dy_.push_back(kStep * std::sin(angle));
    }
  }

  State Reset(uint64_t seed) const {
    Rng rng(seed, 11);
    State s;
    s.x = rng.Uniform(-0.95, 0.95);
    s.y = rng.Uniform(-0.95, 0.95);
    return s;
  }
  int NumActions() const { return kActions; }
  void Successor(const State& s, int a, State* out) const {
    out->x = s.x + dx_[a];
    out->y = s.y + dy_[a];
  }
  void Step(const State& s, int a, Rng* rng, State* out) const {
    out->x = s.x + dx_[a] + rng->Uniform(-kNoise, kNoise);
    out->y = s.y + dy_[a] + rng->Uniform(-kNoise, kNoise);
  }
  Terminal Classify(const State& s) const {
    if (s.x * s.x + s.y * s.y < kGoalRadius * kGoalRadius) return Terminal::kSuccess;
    if (std::abs(s.x) > 1.0 || std::abs(s.y) > 1.0) return Terminal::kFailure;
    return Terminal::kNone;
  }
  double StepCost() const { return 0.02; }
  int MaxSteps() const { return 30; }
  int NumFeatures() const { return 2; }
  void Features(const State& s, double* out) const {
    out[0] = s.x;
    out[1] = s.y;
  }
  int NumNets() const { return 2; }
  int NetIndex(const State& s) const { return s.x < 0.0 ? 0 : 1; }

  std::vector<Net> MakeNets(uint64_t seed) const {
    std::vector<Net> nets;
    for (int k = 0; k < 2; ++k) {
      Net net = Net::Mlp(2, {12}, 1, Activation::kTanh, Activation::kLogistic);
      Rng rng(seed, 100 + k);
      net.InitUniform(0.5, &rng);
      nets.push_back(net);
    }
    return nets;
  }

 private:
  std::vector<double> dx_;
  std::vector<double> dy_;
};

// Sets the OpenMP thread count for the lifetime of the object. Accuracy tests run with one thread:
// on a loaded machine a spinning OpenMP team can slow tiny parallel regions by orders of
// magnitude, and the thread-identity tests prove that more threads give the same bits anyway.
class ScopedThreads {
 public:
  explicit ScopedThreads(int threads) : saved_(omp_get_max_threads()) {
    omp_set_num_threads(threads);
  }
  ~ScopedThreads() { omp_set_num_threads(saved_); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int saved_;
};

static_assert(Mdp<Corridor> && MultiNetMdp<Corridor>);
static_assert(Mdp<PointNav> && MultiNetMdp<PointNav>);

// Largest |J(pos) - expected(pos)| over all cells of a corridor.
template <typename ValueFn, typename ExpectedFn>
double MaxCorridorError(const Corridor& mdp, ValueFn value, ExpectedFn expected) {
  double worst = 0.0;
  for (int pos = 0; pos < mdp.options().length; ++pos) {
    worst = std::max(worst, std::abs(value(pos) - expected(pos)));
  }
  return worst;
}

}  // namespace stormer::rl::testing
