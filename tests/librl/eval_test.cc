// Tests of librl/eval.cc and the greedy evaluation of eval.h: Wilson intervals against values
// computed by hand from the formula of METHODS.md 7, SuccessStats, McNemar's exact test against
// exact binomial sums, greedy episodes on the corridor, and thread-count independence.
#include "librl/eval.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <stdexcept>
#include <vector>

#include "tests/librl/toy_mdps.h"

namespace stormer::rl {
namespace {

using testing::Corridor;
using testing::PointNav;

TEST(Wilson, HandComputedValues) {
  // k = 950, n = 1000, z = 1.96: p = 0.95, z^2 = 3.8416, 1 + z^2/n = 1.0038416,
  // centre = (0.95 + 0.0019208) / 1.0038416 = 0.948277896...,
  // half = 1.96 * sqrt(0.0000475 + 0.0000009604) / 1.0038416 = 0.013592031...
  // -> [0.934685864, 0.961869927].
  const Interval a = WilsonInterval(950, 1000);
  EXPECT_NEAR(a.lo, 0.934685864, 1e-8);
  EXPECT_NEAR(a.hi, 0.961869927, 1e-8);
  // k = 0, n = 10: centre = 0.19208 / 1.38416 = 0.138770..., half the same -> [0, 0.277540169].
  const Interval b = WilsonInterval(0, 10);
  EXPECT_EQ(b.lo, 0.0);
  EXPECT_NEAR(b.hi, 0.277540169, 1e-8);
  // k = n = 10: the mirror image -> [0.722459831, 1].
  const Interval c = WilsonInterval(10, 10);
  EXPECT_NEAR(c.lo, 0.722459831, 1e-8);
  EXPECT_EQ(c.hi, 1.0);
  // k = 1, n = 2: centre 0.5, half = 1.96 * sqrt(0.125 + 0.9604/4 ... ) -> [0.094528655,
  // 0.905471345].
  const Interval d = WilsonInterval(1, 2);
  EXPECT_NEAR(d.lo, 0.094528655, 1e-8);
  EXPECT_NEAR(d.hi, 0.905471345, 1e-8);
  // n = 1000 at p = 0.5 gives about +-3.1 points (METHODS.md 7).
  const Interval e = WilsonInterval(500, 1000);
  EXPECT_NEAR((e.hi - e.lo) / 2, 0.031, 0.0005);
  EXPECT_EQ(WilsonInterval(0, 0).lo, 0.0);
  EXPECT_EQ(WilsonInterval(0, 0).hi, 1.0);
  EXPECT_THROW(WilsonInterval(5, 4), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(-1, 4), std::invalid_argument);
}

TEST(Wilson, AllOrNoneHaveExactEndpointsAndContainTheRate) {
  for (int n = 1; n <= 3000; ++n) {
    EXPECT_EQ(WilsonInterval(n, n).hi, 1.0) << n;
    EXPECT_EQ(WilsonInterval(0, n).lo, 0.0) << n;
    for (int k : {1, n / 2, n - 1}) {
      if (k < 0 || k > n) continue;
      const Interval i = WilsonInterval(k, n);
      const double p = static_cast<double>(k) / n;
      EXPECT_LE(i.lo, p) << k << "/" << n;
      EXPECT_GE(i.hi, p) << k << "/" << n;
    }
  }
}

TEST(SuccessStats, CountsRateAndMeanSteps) {
  SuccessStats s;
  s.Add(true, 4);
  s.Add(false, 20);
  s.Add(true, 6);
  s.Add(true, 8);
  EXPECT_EQ(s.n(), 4);
  EXPECT_EQ(s.successes(), 3);
  EXPECT_DOUBLE_EQ(s.rate(), 0.75);
  EXPECT_DOUBLE_EQ(s.mean_success_steps(), 6.0);
  SuccessStats t;
  t.Add(false, 3);
  s.Merge(t);
  EXPECT_EQ(s.n(), 5);
  EXPECT_DOUBLE_EQ(s.rate(), 0.6);
  EXPECT_EQ(s.Wilson().lo, WilsonInterval(3, 5).lo);
  EXPECT_EQ(SuccessStats().rate(), 0.0);
}

TEST(McNemar, ExactBinomialValues) {
  // 2 * P(X <= min(b,c)), X ~ Bin(b + c, 1/2).
  EXPECT_NEAR(McNemarExactP(0, 5), 2.0 / 32.0, 1e-12);
  EXPECT_NEAR(McNemarExactP(9, 1), 2.0 * 11.0 / 1024.0, 1e-12);
  EXPECT_NEAR(McNemarExactP(3, 12), 2.0 * (1 + 15 + 105 + 455) / 32768.0, 1e-12);
  EXPECT_EQ(McNemarExactP(5, 5), 1.0);
  EXPECT_EQ(McNemarExactP(0, 0), 1.0);
  // Large counts (sum of C(900, i), i <= 400, over 2^899, computed with exact integers).
  EXPECT_NEAR(McNemarExactP(400, 500), 0.0009564441369189461, 1e-12);
  const std::vector<bool> a{true, true, false, true, false, true};
  const std::vector<bool> b{true, false, false, false, true, false};
  const McNemarResult r = McNemar(a, b);
  EXPECT_EQ(r.only_a, 3);
  EXPECT_EQ(r.only_b, 1);
  EXPECT_NEAR(r.p_value, 2.0 * 5.0 / 16.0, 1e-12);
  EXPECT_THROW(McNemar(a, {true}), std::invalid_argument);
}

// A linear net with J(pos) = slope * pos + offset.
std::vector<Net> LinearValue(double slope, double offset) {
  Net net({1, 1}, {Activation::kLinear});
  net.mutable_weights(0)(0, 0) = slope;
  net.mutable_bias(0)[0] = offset;
  return {net};
}

TEST(RunGreedyEpisodes, OptimalValueSolvesTheCorridor) {
  const Corridor mdp;  // length 8, c 0.05
  const double c = mdp.StepCost();
  const std::vector<Net> nets = LinearValue(-c, c * 7);  // the optimal J
  std::vector<Corridor::State> starts;
  std::vector<uint64_t> seeds;
  for (int pos = 0; pos < 8; ++pos) {
    starts.push_back({pos});
    seeds.push_back(1000000 + pos);
  }
  const std::vector<EpisodeResult> r = RunGreedyEpisodes(mdp, nets, starts, seeds, EvalSettings{});
  ASSERT_EQ(r.size(), 8u);
  for (int pos = 0; pos < 8; ++pos) {
    EXPECT_TRUE(r[pos].success());
    EXPECT_EQ(r[pos].steps, 8 - pos);
    EXPECT_NEAR(r[pos].cost, c * (7 - pos), 1e-12);
  }
  const SuccessStats s = Summarize(r);
  EXPECT_EQ(s.successes(), 8);
  EXPECT_DOUBLE_EQ(s.mean_success_steps(), 4.5);
}

TEST(RunGreedyEpisodes, TimeoutsCountAsFailures) {
  const Corridor mdp;
  // J increasing towards the goal: from cells 0..6 the policy walks to cell 0 and stays there
  // (at cell 0, staying costs 0.05 + 0.1 < 1 for falling off; only cell 7 sees the goal).
  const std::vector<Net> nets = LinearValue(0.1, 0.1);
  const std::vector<Corridor::State> starts{{0}, {2}, {4}, {6}};
  const std::vector<uint64_t> seeds{1, 2, 3, 4};
  const std::vector<EpisodeResult> r = RunGreedyEpisodes(mdp, nets, starts, seeds, EvalSettings{});
  for (const EpisodeResult& e : r) {
    EXPECT_EQ(e.outcome, Terminal::kNone);
    EXPECT_EQ(e.steps, mdp.MaxSteps());
  }
  EXPECT_EQ(Summarize(r).rate(), 0.0);
  EvalSettings short_run;
  short_run.max_steps = 3;
  EXPECT_EQ(RunGreedyEpisodes(mdp, nets, starts, seeds, short_run)[0].steps, 3);
  // From cell 7 the goal is one step away.
  const std::vector<EpisodeResult> near = RunGreedyEpisodes(mdp, nets, {{7}}, {9}, EvalSettings{});
  EXPECT_TRUE(near[0].success());
  EXPECT_EQ(near[0].steps, 1);
}

TEST(RunGreedyEpisodes, IdenticalForAnyThreadCount) {
  const PointNav mdp;
  const std::vector<Net> nets = mdp.MakeNets(8);
  std::vector<uint64_t> seeds;
  for (uint64_t i = 0; i < 64; ++i) seeds.push_back(1000000 + i);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::vector<EpisodeResult> one = RunGreedyEpisodes(mdp, nets, seeds, EvalSettings{});
  omp_set_num_threads(2);
  const std::vector<EpisodeResult> two = RunGreedyEpisodes(mdp, nets, seeds, EvalSettings{});
  omp_set_num_threads(saved);
  ASSERT_EQ(one.size(), two.size());
  int successes = 0;
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].outcome, two[i].outcome);
    EXPECT_EQ(one[i].steps, two[i].steps);
    EXPECT_EQ(one[i].cost, two[i].cost);
    successes += one[i].success() ? 1 : 0;
  }
  EXPECT_EQ(Summarize(one).successes(), successes);
  const std::vector<Corridor::State> starts{{1}};
  EXPECT_THROW(RunGreedyEpisodes(Corridor(), LinearValue(0, 0), starts, {}, EvalSettings{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace stormer::rl
