// Tests of librl/lookahead.h: q values against hand computation (terminal conventions, net
// routing, tie-break), noisy samples, serial vs parallel identity, and no allocation after warm-up.
#include "librl/lookahead.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <stdexcept>
#include <vector>

#include "tests/librl/alloc_counter.h"
#include "tests/librl/toy_mdps.h"

namespace stormer::rl {
namespace {

using testing::Corridor;
using testing::PointNav;

// A 1-input linear net computing J(pos) = slope * pos + offset exactly.
Net LinearNet(double slope, double offset) {
  Net net({1, 1}, {Activation::kLinear});
  net.mutable_weights(0)(0, 0) = slope;
  net.mutable_bias(0)[0] = offset;
  return net;
}

TEST(Lookahead, QValuesWithTerminalSuccessors) {
  Corridor::Options o;
  o.length = 4;
  o.step_cost = 0.05;
  const Corridor mdp(o);
  const std::vector<Net> nets{LinearNet(-0.1, 0.4)};  // J(pos) = 0.4 - 0.1 pos
  Lookahead<Corridor> look(&mdp, LookaheadSettings{});
  // pos 3: left -> 2 (0.05 + 0.2), stay -> 3 (0.05 + 0.1), right -> goal (0).
  EXPECT_EQ(look.Evaluate(nets, {3}), 2);
  EXPECT_DOUBLE_EQ(look.q()[0], 0.05 + (0.4 - 0.2));
  EXPECT_DOUBLE_EQ(look.q()[1], 0.05 + (0.4 - 0.3));
  EXPECT_EQ(look.q()[2], 0.0);
  EXPECT_EQ(look.best_q(), 0.0);
  // pos 0: left -> failure (1).
  EXPECT_EQ(look.Evaluate(nets, {0}), 2);
  EXPECT_EQ(look.q()[0], 1.0);
  EXPECT_DOUBLE_EQ(look.q()[2], 0.05 + 0.3);
  EXPECT_EQ(look.successor(2).pos, 1);
  // The Brainstormers-code convention charges c_step on terminal transitions as well.
  LookaheadSettings charge;
  charge.charge_step_on_terminal = true;
  Lookahead<Corridor> charged(&mdp, charge);
  charged.Evaluate(nets, {3});
  EXPECT_EQ(charged.q()[2], 0.05);
  charged.Evaluate(nets, {0});
  EXPECT_EQ(charged.q()[0], 1.05);
  // Value of states.
  EXPECT_DOUBLE_EQ(look.Value(nets, {1}), 0.3);
  EXPECT_EQ(look.Value(nets, {4}), 0.0);
  EXPECT_EQ(look.Value(nets, {-1}), 1.0);
  EXPECT_EQ(look.model_calls(), 6);
}

// The corridor whose model successor in cell 0 carries a 0.25 risk that the real step fails.
class RiskyCorridor : public Corridor {
 public:
  using Corridor::Corridor;
  double FailureRisk(const State& s) const { return s.pos == 0 ? 0.25 : 0.0; }
};
static_assert(FailureRiskMdp<RiskyCorridor>);
static_assert(!FailureRiskMdp<Corridor>);

TEST(Lookahead, FailureRiskMixesTheFailureIntoQ) {
  Corridor::Options o;
  o.length = 4;
  o.step_cost = 0.05;
  const RiskyCorridor mdp(o);
  const std::vector<Net> nets{LinearNet(-0.1, 0.4)};  // J(pos) = 0.4 - 0.1 pos
  Lookahead<RiskyCorridor> look(&mdp, LookaheadSettings{});
  look.Evaluate(nets, {1});
  // left -> 0: 0.25 * 1 + 0.75 * (0.05 + 0.4); stay and right carry no risk.
  EXPECT_DOUBLE_EQ(look.q()[0], 0.25 * 1.0 + 0.75 * (0.05 + 0.4));
  EXPECT_DOUBLE_EQ(look.q()[1], 0.05 + 0.3);
  EXPECT_DOUBLE_EQ(look.q()[2], 0.05 + 0.2);
  // With the step charged on terminal transitions the failure branch costs 1 + c_step.
  LookaheadSettings charge;
  charge.charge_step_on_terminal = true;
  Lookahead<RiskyCorridor> charged(&mdp, charge);
  charged.Evaluate(nets, {1});
  EXPECT_DOUBLE_EQ(charged.q()[0], 0.25 * 1.05 + 0.75 * (0.05 + 0.4));
  // Noisy samples are real transitions: no risk is added to them.
  LookaheadSettings noisy;
  noisy.noisy_samples = 2;
  Lookahead<RiskyCorridor> sampled(&mdp, noisy);
  sampled.Evaluate(nets, {1}, 7);
  for (int j = 0; j < 2; ++j) {
    if (sampled.successor(0, j).pos != 0) continue;
    // Both samples moved (success_prob 1): q = c_step + J(0).
    EXPECT_DOUBLE_EQ(sampled.q()[0], 0.05 + 0.4);
  }
}

TEST(Lookahead, TiesGoToTheLowestAction) {
  const Corridor mdp;
  const std::vector<Net> nets{LinearNet(0.0, 0.3)};  // constant J
  Lookahead<Corridor> look(&mdp, LookaheadSettings{});
  EXPECT_EQ(look.Evaluate(nets, {2}), 0);
  EXPECT_EQ(look.q()[0], look.q()[2]);
}

TEST(Lookahead, RoutesSuccessorsToTheirNets) {
  Corridor::Options o;
  o.num_nets = 2;
  const Corridor mdp(o);
  const std::vector<Net> nets{LinearNet(0.0, 0.3), LinearNet(0.0, 0.6)};  // even / odd cells
  Lookahead<Corridor> look(&mdp, LookaheadSettings{});
  EXPECT_EQ(look.Evaluate(nets, {2}), 1);  // stay in the even cell (net 0)
  EXPECT_DOUBLE_EQ(look.q()[0], 0.05 + 0.6);
  EXPECT_DOUBLE_EQ(look.q()[1], 0.05 + 0.3);
  EXPECT_DOUBLE_EQ(look.q()[2], 0.05 + 0.6);
  EXPECT_EQ(look.Evaluate(nets, {3}), 0);  // both neighbours are even
}

TEST(Lookahead, NoisySamplesAverageTheDocumentedDraws) {
  Corridor::Options o;
  o.success_prob = 0.5;
  const Corridor mdp(o);
  const std::vector<Net> nets{LinearNet(-0.02, 0.5)};
  LookaheadSettings s;
  s.noisy_samples = 6;
  Lookahead<Corridor> look(&mdp, s);
  const uint64_t seed = 77;
  look.Evaluate(nets, {3}, seed);
  for (int a = 0; a < 3; ++a) {
    double sum = 0.0;
    for (int k = 0; k < 6; ++k) {
      Rng rng(DeriveSeed(seed, a, k), kLookaheadSampleStream);
      const int pos = rng.Bernoulli(0.5) ? 3 + (a - 1) : 3;
      sum += 0.05 + (0.5 - 0.02 * pos);
    }
    EXPECT_DOUBLE_EQ(look.q()[a], sum / 6) << a;
  }
  EXPECT_EQ(look.model_calls(), 18);
}

TEST(Lookahead, CheckValueNets) {
  const PointNav mdp;
  EXPECT_NO_THROW(CheckValueNets(mdp, mdp.MakeNets(1)));
  std::vector<Net> one = mdp.MakeNets(1);
  one.pop_back();
  EXPECT_THROW(CheckValueNets(mdp, one), std::invalid_argument);
  std::vector<Net> wrong{Net::Mlp(3, {4}, 1, Activation::kTanh, Activation::kLogistic),
                         Net::Mlp(2, {4}, 1, Activation::kTanh, Activation::kLogistic)};
  EXPECT_THROW(CheckValueNets(mdp, wrong), std::invalid_argument);
  std::vector<Net> two_out{Net::Mlp(2, {4}, 2, Activation::kTanh, Activation::kLogistic),
                           Net::Mlp(2, {4}, 1, Activation::kTanh, Activation::kLogistic)};
  EXPECT_THROW(CheckValueNets(mdp, two_out), std::invalid_argument);
}

TEST(Lookahead, ParallelEqualsSerialBitwise) {
  const PointNav mdp;
  const std::vector<Net> nets = mdp.MakeNets(3);
  LookaheadSettings serial_settings;
  serial_settings.min_parallel_candidates = 1 << 30;
  LookaheadSettings parallel_settings;
  parallel_settings.min_parallel_candidates = 1;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  Lookahead<PointNav> serial(&mdp, serial_settings);
  Lookahead<PointNav> parallel(&mdp, parallel_settings);
  for (uint64_t seed = 0; seed < 50; ++seed) {
    const PointNav::State s = mdp.Reset(seed);
    if (mdp.Classify(s) != Terminal::kNone) continue;
    ASSERT_EQ(serial.Evaluate(nets, s), parallel.Evaluate(nets, s));
    for (int a = 0; a < mdp.NumActions(); ++a) ASSERT_EQ(serial.q()[a], parallel.q()[a]);
  }
  omp_set_num_threads(saved);
}

TEST(Lookahead, EvaluateDoesNotAllocateAfterWarmUp) {
  const PointNav mdp;
  const std::vector<Net> nets = mdp.MakeNets(4);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  for (int min_parallel : {1 << 30, 1}) {  // serial and parallel paths
    LookaheadSettings s;
    s.min_parallel_candidates = min_parallel;
    Lookahead<PointNav> look(&mdp, s);
    const PointNav::State state{0.5, -0.3};
    look.Evaluate(nets, state);  // warm-up: buffers and the OpenMP team
    const long before = AllocationCount();
    for (int i = 0; i < 20; ++i) look.Evaluate(nets, state);
    EXPECT_EQ(AllocationCount(), before) << "min_parallel_candidates " << min_parallel;
  }
  omp_set_num_threads(saved);
}

}  // namespace
}  // namespace stormer::rl
