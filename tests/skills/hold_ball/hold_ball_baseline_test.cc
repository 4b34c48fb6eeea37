// Tests of skills/hold_ball/hold_ball_baseline.cc: the score prefers the ball away from the
// opponent, the baseline survives often on held-out starts, and pricing the noise (the MDP's
// failure risk) makes it hold more.
#include "skills/hold_ball/hold_ball_baseline.h"

#include <gtest/gtest.h>

#include "librl/eval.h"
#include "skills/common/move_eval.h"

namespace stormer::skills {
namespace {

TEST(BaselineHoldBallPolicyTest, ScorePrefersTheFarSide) {
  const HoldBallMdp mdp(sim::Params{}, HoldBallMdpSettings{});
  HoldBallState s = mdp.Reset(1);
  s.player.pos = {0, 0};
  s.opponent.pos = {2.0, 0.0};
  s.ball.vel = {0, 0};
  s.ball.pos = {-0.7, 0.0};
  const double far = HoldBallScore(mdp, s, 0.15);
  s.ball.pos = {0.7, 0.0};
  const double near = HoldBallScore(mdp, s, 0.15);
  EXPECT_GT(far, near);
  // Outside one's own area (minus the margin) scores below zero.
  s.ball.pos = {-1.0, 0.0};
  EXPECT_LT(HoldBallScore(mdp, s, 0.15), 0.0);
}

TEST(BaselineHoldBallPolicyTest, SurvivesOftenOnHeldOutStarts) {
  const HoldBallMdp mdp(sim::Params{}, HoldBallMdpSettings{});
  BaselineHoldBallPolicy baseline(&mdp, {.candidates = 2});
  EXPECT_EQ(baseline.Name(), "baseline");
  const MoveEvalResult r = EvaluateMovePolicy(mdp, baseline, rl::HeldOutStarts(mdp, 0, 30));
  EXPECT_GE(r.summary.rate, 0.3);
}

// The noise-blind search (risk_weight 0) loses balls that the risk-priced one keeps: on the same
// starts of the calibration set 2, the default holds more (1000 starts: 568 against 745).
TEST(BaselineHoldBallPolicyTest, PricingTheNoiseHoldsMore) {
  const HoldBallMdp mdp(sim::LoadPreset("v19"), HoldBallMdpSettings{});
  const auto starts = rl::HeldOutStarts(mdp, 2, 60);
  const BaselineHoldBallPolicy priced(&mdp);
  const BaselineHoldBallPolicy blind(&mdp, {.risk_weight = 0.0});
  EXPECT_EQ(HoldBallBaselineSettings{}.risk_weight, 30.0);
  const int64_t held = EvaluateMovePolicy(mdp, priced, starts).summary.successes;
  const int64_t held_blind = EvaluateMovePolicy(mdp, blind, starts).summary.successes;
  EXPECT_GT(held, held_blind + 3) << held << " vs " << held_blind;
}

}  // namespace
}  // namespace stormer::skills
