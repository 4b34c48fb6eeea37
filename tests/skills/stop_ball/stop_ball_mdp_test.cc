// Tests of skills/stop_ball/stop_ball_mdp.cc: the MDP conformance suite, the action set, the
// start sampler, S+ / S- / timeout by hand-built states, feature mirror symmetry, the exact stop
// and settle kicks, and the noise pricing against Monte Carlo on the real noisy step.
#include "skills/stop_ball/stop_ball_mdp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "librl/mdp_check.h"
#include "libsim/geometry.h"
#include "skills/common/move_eval.h"
#include "tests/skills/common/sampler_corners.h"

namespace stormer::skills {
namespace {

StopBallMdp Mdp(StopBallMdpSettings s = {}) { return StopBallMdp(sim::Params{}, s); }

// A state with the player at the origin (body `body`), the ball at `pos` moving with `vel`.
StopBallState Make(const StopBallMdp& mdp, sim::Vec2 pos, sim::Vec2 vel, double body = 0.0) {
  StopBallState s = mdp.Reset(1);
  s.player.body = body;
  s.player.body_pending = body;
  s.ball.pos = pos;
  s.ball.vel = vel;
  return s;
}

class AlwaysTurn : public MovePolicy<StopBallState> {
 public:
  sim::Command Act(const StopBallState&) override { return sim::Command::Turn(10.0); }
  std::unique_ptr<MovePolicy<StopBallState>> Clone() const override {
    return std::make_unique<AlwaysTurn>();
  }
  std::string Name() const override { return "turn"; }
};

TEST(StopBallMdpTest, PassesTheMdpConformanceSuite) {
  for (bool exact : {true, false}) {
    StopBallMdpSettings s;
    s.exact_actions = exact;
    const std::vector<std::string> problems = rl::CheckMdp(Mdp(s), {.episodes = 10});
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
}

TEST(StopBallMdpTest, ActionsAreTheKickGridPlusStopAndSettle) {
  const StopBallMdp mdp = Mdp();
  EXPECT_EQ(mdp.NumActions(), 538);
  const StopBallState s = Make(mdp, {0.6, 0.2}, {-0.3, 0.1});
  EXPECT_EQ(mdp.ActionCommand(s, 0).type, sim::CommandType::kKick);
  EXPECT_DOUBLE_EQ(mdp.ActionCommand(s, 499).power, 100.0);
  EXPECT_EQ(mdp.ActionCommand(s, 500).type, sim::CommandType::kTurn);
  EXPECT_DOUBLE_EQ(mdp.ActionCommand(s, 535).dir, 170.0);
  // The exact stop leaves the ball at rest where it is (model).
  StopBallState next;
  mdp.Successor(s, kStopBallStopAction, &next);
  EXPECT_LT(next.ball.vel.R(), 1e-12);
  EXPECT_NEAR((next.ball.pos - s.ball.pos).R(), 0.0, 1e-12);
  EXPECT_EQ(next.terminal, rl::Terminal::kSuccess);
  // The settle kick rolls a resting ball near the edge inwards, slower than the S+ speed.
  const StopBallState edge = Make(mdp, {1.05, 0.0}, {0.0, 0.0});
  mdp.Successor(edge, kStopBallSettleAction, &next);
  EXPECT_LT(next.ball.pos.R(), 1.05 - 0.05);
  EXPECT_LT(next.ball.vel.R(), 0.1);
  StopBallMdpSettings grid_only;
  grid_only.exact_actions = false;
  EXPECT_EQ(Mdp(grid_only).NumActions(), 536);
}

TEST(StopBallMdpTest, StartStatesArriveFastAndCrossTheArea) {
  const StopBallMdp mdp = Mdp();
  const sim::Params p;
  const double touch = p.player_size + p.ball_size;
  double sum_cos = 0.0;
  for (uint64_t seed = 1; seed <= 2000; ++seed) {
    const StopBallState s = mdp.Reset(seed);
    const sim::Vec2 rel = s.ball.pos - s.player.pos;
    const double r = (rel.R() - touch) / p.kickable_margin;
    ASSERT_GE(r, 0.7 - 1e-12);
    ASSERT_LE(r, 1.0 + 1e-12);
    ASSERT_GE(s.ball.vel.R(), 1.0 - 1e-12);
    ASSERT_LE(s.ball.vel.R(), 2.7 + 1e-12);
    // Moving towards the player, its line passing within R_k - 0.15.
    ASSERT_LT(rel.x * s.ball.vel.x + rel.y * s.ball.vel.y, 0.0);
    const double impact = std::fabs(rel.x * s.ball.vel.y - rel.y * s.ball.vel.x) / s.ball.vel.R();
    ASSERT_LE(impact, mdp.SuccessRadius(s) + 1e-9);
    ASSERT_EQ(s.player.vel.R2(), 0.0);
    ASSERT_EQ(s.terminal, rl::Terminal::kNone);
    sum_cos += std::cos(s.player.body);
  }
  EXPECT_LT(std::fabs(sum_cos / 2000), 0.1);
  const StopBallState a = mdp.Reset(77), b = mdp.Reset(77), c = mdp.Reset(78);
  EXPECT_EQ(a.ball.pos, b.ball.pos);
  EXPECT_EQ(a.ball.vel, b.ball.vel);
  EXPECT_NE(a.ball.pos, c.ball.pos);
}

TEST(StopBallMdpTest, StartSpeedIsClippedToTheBallSpeedMax) {
  sim::Params p;
  p.ball_speed_max = 2.0;
  StopBallMdpSettings s;
  s.start_speed_min = 2.5;
  s.start_speed_max = 2.7;
  const StopBallMdp mdp(p, s);
  EXPECT_NEAR(mdp.Reset(3).ball.vel.R(), 2.0, 1e-12);
}

TEST(StopBallMdpTest, SuccessFailureAndTimeoutByHand) {
  const StopBallMdp mdp = Mdp();
  const sim::Command turn = sim::Command::Turn(0.0);
  StopBallState next;
  // Slow ball well inside: S+ (observed speed 0.05 x 0.94).
  mdp.Apply(Make(mdp, {0.5, 0.0}, {0.05, 0.0}), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kSuccess);
  // Too fast to count: not terminal while kickable.
  mdp.Apply(Make(mdp, {0.0, 0.5}, {0.0, 0.3}), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kNone);
  // Slow, but outside R_k - 0.15 (at rest at 1.0 m, R_k = 1.085): not terminal.
  mdp.Apply(Make(mdp, {1.0, 0.0}, {0.0, 0.0}), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kNone);
  // Leaves the kickable area: S-.
  mdp.Apply(Make(mdp, {1.0, 0.0}, {0.5, 0.0}), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kFailure);
  // The 0.5 variant counts the 0.3 ball as stopped.
  StopBallMdpSettings loose;
  loose.max_residual_speed = 0.5;
  const StopBallMdp mdp5 = Mdp(loose);
  mdp5.Apply(Make(mdp5, {0.0, 0.5}, {0.0, 0.3}), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kSuccess);
  EXPECT_EQ(StopBallTaskName(loose), "stop-ball-0.5");
  EXPECT_EQ(StopBallTaskName(StopBallMdpSettings{}), "stop-ball");
  // Timeout: the ball resting at 1.0 m never becomes S+ by turning; t_max = 10 cycles.
  AlwaysTurn policy;
  const MoveEvalResult r = EvaluateMovePolicy(mdp, policy, {Make(mdp, {1.0, 0.0}, {0.0, 0.0})});
  EXPECT_FALSE(r.episodes[0].success);
  EXPECT_EQ(r.episodes[0].cycles, 10);
}

TEST(StopBallMdpTest, MirroredStatesHaveTheSameFeatures) {
  const StopBallMdp mdp = Mdp();
  rl::Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    const double body = rng.Uniform(-3.0, 3.0);
    StopBallState s = Make(mdp, {rng.Uniform(-1, 1), rng.Uniform(-1, 1)},
                           {rng.Uniform(-2, 2), rng.Uniform(-2, 2)}, body);
    s.player.vel = {rng.Uniform(-0.2, 0.2), rng.Uniform(-0.2, 0.2)};
    StopBallState m = s;
    m.player.body = -body;
    m.ball.pos.y = -s.ball.pos.y;
    m.ball.vel.y = -s.ball.vel.y;
    m.player.vel.y = -s.player.vel.y;
    double f[6], g[6];
    mdp.Features(s, f);
    mdp.Features(m, g);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(f[k], g[k], 1e-12) << k;
    EXPECT_GE(f[1], 0.0);
  }
  EXPECT_EQ(mdp.FeatureNames().size(), 6u);
  EXPECT_EQ(mdp.InputScales().size(), 6u);
}

TEST(StopBallMdpTest, NoisePricingMatchesMonteCarlo) {
  const StopBallMdp mdp = Mdp();
  // A medium-fast ball stopped by one kick: the model says S+, the noise often says not.
  const StopBallState s = Make(mdp, {0.5, 0.1}, {-2.3, 0.0}, 0.0);
  StopBallState model;
  mdp.Successor(s, kStopBallStopAction, &model);
  ASSERT_EQ(model.terminal, rl::Terminal::kSuccess);
  const sim::Command kick = mdp.ActionCommand(s, kStopBallStopAction);
  const int n = 4000;
  int misses = 0;
  rl::Rng rng(9);
  for (int i = 0; i < n; ++i) {
    StopBallState out;
    mdp.Apply(s, kick, true, rng.NextU64(), &out);
    misses += out.terminal == rl::Terminal::kSuccess ? 0 : 1;
  }
  const double mc = static_cast<double>(misses) / n;
  EXPECT_GT(model.success_cost, 0.05);
  EXPECT_NEAR(mdp.TerminalCost(model), mc, 0.08);
  // A ball at rest deep inside: nothing can go wrong.
  StopBallState calm;
  mdp.Successor(Make(mdp, {0.4, 0.0}, {0.0, 0.0}), 510, &calm);
  EXPECT_EQ(calm.terminal, rl::Terminal::kSuccess);
  EXPECT_EQ(mdp.TerminalCost(calm), 0.0);
  // A fast ball skimming the edge: a failure risk, and Monte Carlo agrees.
  const StopBallState edge = Make(mdp, {0.0, 0.95}, {0.0, 0.12});
  StopBallState next;
  mdp.Successor(edge, 505, &next);  // a turn
  ASSERT_EQ(next.terminal, rl::Terminal::kNone);
  int fails = 0;
  for (int i = 0; i < n; ++i) {
    StopBallState out;
    mdp.Apply(edge, mdp.ActionCommand(edge, 505), true, rng.NextU64(), &out);
    fails += out.terminal == rl::Terminal::kFailure ? 1 : 0;
  }
  EXPECT_NEAR(mdp.FailureRisk(next), static_cast<double>(fails) / n, 0.08);
}

TEST(StopBallMdpTest, ShortcutFromSuccessorsEqualsItsOwnModelSteps) {
  const StopBallMdp mdp = Mdp();
  std::vector<StopBallState> successors(mdp.NumActions());
  int wins = 0;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    const StopBallState s = mdp.Reset(seed);
    mdp.Successors(s, 0, mdp.NumActions(), successors.data());
    double own = -1.0, from = -2.0;
    const std::optional<sim::Command> a = mdp.Shortcut(s, &own);
    const std::optional<sim::Command> b = mdp.Shortcut(s, successors.data(), &from);
    ASSERT_EQ(a.has_value(), b.has_value()) << "seed " << seed;
    if (!a) continue;
    ++wins;
    EXPECT_EQ(a->type, b->type);
    EXPECT_EQ(a->power, b->power);
    EXPECT_EQ(a->dir, b->dir);
    EXPECT_EQ(own, from);
  }
  EXPECT_GT(wins, 20);
  EXPECT_LT(wins, 300);
}

TEST(StopBallMdpTest, ShortcutIsAModelSuccess) {
  const StopBallMdp mdp = Mdp();
  double cost = -1.0;
  const StopBallState s = Make(mdp, {0.5, -0.2}, {0.2, 0.1}, 1.0);
  const std::optional<sim::Command> c = mdp.Shortcut(s, &cost);
  ASSERT_TRUE(c.has_value());
  StopBallState next;
  mdp.Apply(s, *c, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kSuccess);
  EXPECT_GE(cost, 0.0);
  EXPECT_LE(cost, 1.0);
  // Too fast to stop in one kick, passing by: no shortcut.
  EXPECT_FALSE(mdp.Shortcut(Make(mdp, {0.0, 1.0}, {-2.7, 0.0}, sim::kPi), &cost).has_value());
}

// The start sampler finishes at every corner of the parameter ranges with finite starts.
TEST(StopBallMdpTest, StartSamplerFinishesAtEveryParameterCorner) {
  const std::vector<std::string> threw = testing::SampleAtEveryCorner(
      "stop-ball", [](const sim::Params& p) { return StopBallMdp(p, StopBallMdpSettings{}); },
      [](const StopBallMdp& mdp, uint64_t seed) { return mdp.Reset(seed); },
      [](const StopBallState& s) { return testing::Finite(s.ball) && testing::Finite(s.player); });
  EXPECT_TRUE(threw.empty()) << threw.front();
}

}  // namespace
}  // namespace stormer::skills
