// Tests of skills/stop_ball/stop_ball_baseline.cc: the minimum-norm point of two discs, and the
// baseline's success on held-out starts.
#include "skills/stop_ball/stop_ball_baseline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "librl/eval.h"
#include "librl/rng.h"
#include "skills/common/move_eval.h"

namespace stormer::skills {
namespace {

TEST(MinNormInDiscsTest, KnownCases) {
  sim::Vec2 p;
  // The origin in both.
  ASSERT_TRUE(MinNormInDiscs({0.5, 0.0}, 1.0, {-0.5, 0.0}, 1.0, &p));
  EXPECT_NEAR(p.R(), 0.0, 1e-12);
  // Disjoint.
  EXPECT_FALSE(MinNormInDiscs({3.0, 0.0}, 1.0, {-3.0, 0.0}, 1.0, &p));
  // Projection onto one disc lies in the other.
  ASSERT_TRUE(MinNormInDiscs({2.0, 0.0}, 1.0, {2.0, 0.0}, 5.0, &p));
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  // The answer is a crossing point: discs centred at (2, +-1) of radius 1.2 touch the x axis
  // region near x = 2 - sqrt(1.44 - 1).
  ASSERT_TRUE(MinNormInDiscs({2.0, 1.0}, 1.2, {2.0, -1.0}, 1.2, &p));
  EXPECT_NEAR(p.y, 0.0, 1e-9);
  EXPECT_NEAR(p.x, 2.0 - std::sqrt(1.44 - 1.0), 1e-9);
  // Against brute force on random discs.
  rl::Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const sim::Vec2 c1{rng.Uniform(-2, 2), rng.Uniform(-2, 2)};
    const sim::Vec2 c2{rng.Uniform(-2, 2), rng.Uniform(-2, 2)};
    const double r1 = rng.Uniform(0.1, 2.0), r2 = rng.Uniform(0.1, 2.0);
    double best = 1e9;
    for (int a = 0; a < 400; ++a) {
      for (int b = 0; b <= 100; ++b) {
        const sim::Vec2 q = c1 + sim::Vec2::Polar(r1 * b / 100.0, 2 * sim::kPi * a / 400);
        if ((q - c2).R() <= r2) best = std::min(best, q.R());
      }
    }
    const bool found = MinNormInDiscs(c1, r1, c2, r2, &p);
    if (best < 1e9) {
      ASSERT_TRUE(found) << i;
      EXPECT_LE(p.R(), best + 1e-9) << i;
      EXPECT_GE(p.R(), best - 0.05) << i;
      EXPECT_LE((p - c1).R(), r1 + 1e-9);
      EXPECT_LE((p - c2).R(), r2 + 1e-9);
    }
  }
}

TEST(BaselineStopBallPolicyTest, StopsMostArrivingBalls) {
  const StopBallMdp mdp(sim::Params{}, StopBallMdpSettings{});
  BaselineStopBallPolicy baseline(&mdp);
  EXPECT_EQ(baseline.Name(), "baseline");
  const MoveEvalResult r = EvaluateMovePolicy(mdp, baseline, rl::HeldOutStarts(mdp, 0, 300));
  EXPECT_GE(r.summary.rate, 0.95);
  EXPECT_LE(r.summary.mean_steps, 4.0);
}

TEST(BaselineStopBallPolicyTest, StopsASlowBallWithOneKick) {
  const StopBallMdp mdp(sim::Params{}, StopBallMdpSettings{});
  StopBallState s = mdp.Reset(4);
  s.ball.pos = {0.6, 0.1};
  s.ball.vel = {-0.4, 0.2};
  BaselineStopBallPolicy baseline(&mdp);
  StopBallState next;
  mdp.Apply(s, baseline.Act(s), false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kSuccess);
  EXPECT_LT(next.ball.vel.R(), 1e-9);
}

}  // namespace
}  // namespace stormer::skills
