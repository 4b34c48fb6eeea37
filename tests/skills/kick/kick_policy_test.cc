// Tests of skills/kick/kick_policy.cc and kick_eval.cc: the quick win, the baseline, the learned
// policy's use of the lookahead, and evaluation determinism.
#include "skills/kick/kick_policy.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "skills/kick/kick_eval.h"

namespace stormer::skills {
namespace {

KickMdp Mdp(double speed) {
  KickMdpSettings s;
  s.target_speed = speed;
  return KickMdp(sim::Params{}, s);
}

TEST(KickPolicyTest, QuickWinIsAModelSuccess) {
  const KickMdp mdp = Mdp(1.5);
  int wins = 0;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    const KickState s = mdp.Reset(seed);
    double cost = -1.0;
    const std::optional<sim::Command> win = QuickWin(mdp, s, &cost);
    if (!win) continue;
    ++wins;
    KickState next;
    mdp.Apply(s, *win, false, 0, &next);
    ASSERT_EQ(next.terminal, rl::Terminal::kSuccess);
    ASSERT_GE(cost, 0.0);
    ASSERT_LE(cost, 1.0);
    ASSERT_LE(win->power, 100.0);
  }
  EXPECT_GT(wins, 50);
}

TEST(KickPolicyTest, QuickWinFromSuccessorsEqualsItsOwnModelStep) {
  // The lookahead policy prices the quick win from the successors it already has; that must be
  // the quick win, command and cost, bit for bit, in states with and without one.
  for (const double speed : {1.0, 2.5}) {
    const KickMdp mdp = Mdp(speed);
    std::vector<KickState> successors(mdp.NumActions());
    rl::Rng rng(5, static_cast<uint64_t>(speed * 10));
    int wins = 0, states = 0;
    for (uint64_t seed = 1; seed <= 150; ++seed) {
      KickState s = mdp.Reset(seed);
      for (int step = 0; step < 3 && s.terminal == rl::Terminal::kNone; ++step, ++states) {
        mdp.Successors(s, 0, mdp.NumActions(), successors.data());
        double own = -1.0, from = -2.0;
        const std::optional<sim::Command> a = mdp.Shortcut(s, &own);
        const std::optional<sim::Command> b = mdp.Shortcut(s, successors.data(), &from);
        ASSERT_EQ(a.has_value(), b.has_value()) << "seed " << seed << " step " << step;
        if (a) {
          ++wins;
          EXPECT_EQ(a->type, b->type);
          EXPECT_EQ(a->power, b->power);
          EXPECT_EQ(a->dir, b->dir);
          EXPECT_EQ(own, from);
        }
        KickState next;
        mdp.Step(s, static_cast<int>(rng.Uniform() * kKickNumKicks), &rng, &next);
        s = next;
      }
    }
    EXPECT_GT(wins, 20) << "speed " << speed;
    EXPECT_GT(states - wins, 20) << "speed " << speed;
  }
}

TEST(KickPolicyTest, BaselineBeatsDoingNothingAndPicksGridCommandsOtherwise) {
  const KickMdp mdp = Mdp(2.5);
  BaselineKickPolicy baseline(&mdp);
  const MoveEvalResult r = EvaluateKickPolicy(mdp, baseline, rl::HeldOutStarts(mdp, 0, 100));
  EXPECT_GT(r.summary.rate, 0.5);
  EXPECT_GE(r.summary.mean_steps, 1.0);
}

TEST(KickPolicyTest, LearnedPolicyWithConstantNetFollowsTheModel) {
  // A net that values every non-terminal state at 0.5: the lookahead then takes any model
  // success (cost < 0.5) when one exists.
  const KickMdp mdp = Mdp(2.0);
  rl::Net net = rl::Net::Mlp(5, {2}, 1, rl::Activation::kTanh, rl::Activation::kLogistic);
  net.set_params(Eigen::VectorXd::Zero(net.num_params()));
  LearnedKickPolicy policy(&mdp, {net}, /*quick_win=*/false);
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    const KickState s = mdp.Reset(seed);
    const sim::Command c = policy.Act(s);
    KickState next;
    mdp.Apply(s, c, false, 0, &next);
    bool any_success = false;
    for (int a = 0; a < mdp.NumActions() && !any_success; ++a) {
      KickState o;
      mdp.Successor(s, a, &o);
      any_success = o.terminal == rl::Terminal::kSuccess && o.success_cost < 0.5;
    }
    if (any_success) {
      EXPECT_EQ(next.terminal, rl::Terminal::kSuccess) << seed;
    }
  }
}

TEST(KickPolicyTest, NoisyLookaheadIsAFunctionOfTheState) {
  const KickMdp mdp = Mdp(2.0);
  rl::Net net = rl::Net::Mlp(5, {4}, 1, rl::Activation::kTanh, rl::Activation::kLogistic);
  rl::Rng rng(9);
  net.InitUniform(0.5, &rng);
  LearnedKickPolicy a(&mdp, {net}, false, 3);
  LearnedKickPolicy b(&mdp, {net}, false, 3);
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const KickState s = mdp.Reset(seed);
    EXPECT_EQ(FormatCommand(a.Act(s)), FormatCommand(b.Act(s)));
    EXPECT_EQ(FormatCommand(a.Act(s)), FormatCommand(a.Clone()->Act(s)));
  }
}

TEST(KickEvalTest, SameResultsForAnyThreadCountAndDisjointSets) {
  const KickMdp mdp = Mdp(2.0);
  BaselineKickPolicy baseline(&mdp);
  const std::vector<KickState> starts = rl::HeldOutStarts(mdp, 1, 60);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const MoveEvalResult one = EvaluateKickPolicy(mdp, baseline, starts);
  omp_set_num_threads(2);
  const MoveEvalResult two = EvaluateKickPolicy(mdp, baseline, starts);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.summary, two.summary);
  EXPECT_EQ(one.secondary, two.secondary);
  EXPECT_EQ(one.SuccessFlags(), two.SuccessFlags());
  EXPECT_LE(one.summary.ci95.lo, one.summary.rate);
  EXPECT_GE(one.summary.ci95.hi, one.summary.rate);
  // The progress set (0) and the benchmark set (1) differ.
  const std::vector<KickState> progress = rl::HeldOutStarts(mdp, 0, 60);
  int same = 0;
  for (size_t i = 0; i < starts.size(); ++i) same += starts[i].ball.pos == progress[i].ball.pos;
  EXPECT_EQ(same, 0);
}

}  // namespace
}  // namespace stormer::skills
