// Tests of skills/dribble/dribble_baseline.cc: the exact kick for a departure velocity, and the
// kick-ahead-and-follow baseline's success on held-out starts.
#include "skills/dribble/dribble_baseline.h"

#include <gtest/gtest.h>

#include "librl/eval.h"
#include "skills/common/move_eval.h"

namespace stormer::skills {
namespace {

TEST(BaselineDribblePolicyTest, KickForVelocityHitsTheVelocity) {
  const DribbleMdp mdp(sim::Params{}, DribbleMdpSettings{});
  DribbleState s = mdp.Reset(3);
  s.ball.pos = s.player.pos + sim::Vec2{0.6, 0.2};
  s.ball.vel = {0.1, -0.1};
  const sim::Vec2 u{0.5, 0.1};
  const auto kick = KickForVelocity(mdp.params(), s.player, s.ball, u);
  ASSERT_TRUE(kick.has_value());
  DribbleState next;
  mdp.Apply(s, *kick, false, 0, &next);
  EXPECT_NEAR(next.ball.vel.x, u.x * mdp.params().ball_decay, 1e-9);
  EXPECT_NEAR(next.ball.vel.y, u.y * mdp.params().ball_decay, 1e-9);
  s.ball.pos = s.player.pos + sim::Vec2{3.0, 0.0};
  EXPECT_FALSE(KickForVelocity(mdp.params(), s.player, s.ball, u).has_value());
}

TEST(BaselineDribblePolicyTest, ReachesTheTargetWithTheBall) {
  const DribbleMdp mdp(sim::Params{}, DribbleMdpSettings{});
  BaselineDribblePolicy baseline(&mdp);
  EXPECT_EQ(baseline.Name(), "baseline");
  const MoveEvalResult r = EvaluateMovePolicy(mdp, baseline, rl::HeldOutStarts(mdp, 0, 200));
  EXPECT_GE(r.summary.rate, 0.9);
  EXPECT_LE(r.summary.mean_steps, 30.0);
}

}  // namespace
}  // namespace stormer::skills
