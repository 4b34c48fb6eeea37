// Tests of skills/intercept/intercept_baseline.cc and intercept_analytic.cc: the analytic
// estimate on hand-made cases, the controller, and the baseline's success on held-out starts
// (deterministic for 1 and 2 OpenMP threads).
#include "skills/intercept/intercept_baseline.h"

#include <gtest/gtest.h>
#include <omp.h>

#include "librl/eval.h"
#include "libsim/geometry.h"
#include "skills/common/move_eval.h"
#include "skills/intercept/intercept_analytic.h"

namespace stormer::skills {
namespace {

TEST(InterceptAnalyticTest, RunningStraightToARestingBall) {
  const sim::Params p;
  sim::WorldState w;
  w.AddPlayer(p, sim::Side::kLeft, 1, {0.0, 0.0}, 0.0);
  const sim::Player& pl = w.players[0];
  // Dash 100 from rest: speeds 0.6, 0.84, 0.936, ... (accel 0.6, decay 0.4); positions 0.6,
  // 1.44, 2.376, ...: within r = 0.935 of a point 2.0 m ahead after 2 cycles (2 - 1.44 < 0.935).
  double time = 0.0;
  EXPECT_EQ(InterceptPlayerCycles(p, pl, {2.0, 0.0}, 0.935, 1.0, 50, &time), 2);
  EXPECT_GT(time, 1.0);
  EXPECT_LE(time, 2.0);
  EXPECT_EQ(InterceptPlayerCycles(p, pl, {0.5, 0.0}, 0.935, 1.0, 50), 0);
  // Behind the player: a turn first (180 deg at rest), then the same run.
  EXPECT_EQ(InterceptPlayerCycles(p, pl, {-2.0, 0.0}, 0.935, 1.0, 50), 3);
  const InterceptControl c = InterceptControlTowards(pl, {-2.0, 0.0}, 0.935, 1.0);
  EXPECT_TRUE(c.turn);
  EXPECT_NEAR(std::fabs(c.moment), 180.0, 1e-9);
  EXPECT_FALSE(InterceptControlTowards(pl, {5.0, 0.1}, 0.935, 1.0).turn);
  // A cap below the need: cap + 1.
  EXPECT_EQ(InterceptPlayerCycles(p, pl, {20.0, 0.0}, 0.935, 1.0, 5), 6);
}

TEST(InterceptAnalyticTest, TheEstimateMeetsARollingBall) {
  const sim::Params p;
  sim::WorldState w;
  w.AddPlayer(p, sim::Side::kLeft, 1, {10.0, 0.0}, sim::kPi);
  sim::Ball ball;
  ball.vel = {1.0, 0.0};  // rolling straight at the player, who runs towards it
  const InterceptEstimate e = EstimateIntercept(p, ball, w.players[0], 0.935, 1.0, 100);
  ASSERT_TRUE(e.found);
  EXPECT_GE(e.cycles, 4);
  EXPECT_LE(e.cycles, 6);
  EXPECT_LE(e.player_cycles, e.cycles);
  EXPECT_GT(e.point.x, 3.0);
  EXPECT_LT(e.point.x, 7.0);
  // Out of range within 3 cycles.
  EXPECT_FALSE(EstimateIntercept(p, ball, w.players[0], 0.935, 1.0, 3).found);
}

TEST(InterceptBaselineTest, SucceedsOnHeldOutStartsForAnyThreadCount) {
  const InterceptMdp mdp(sim::Params{});
  const InterceptBaselinePolicy baseline(&mdp);
  EXPECT_EQ(baseline.Name(), "baseline");
  const std::vector<InterceptState> starts = rl::HeldOutStarts(mdp, 0, 200);
  omp_set_num_threads(1);
  const MoveEvalResult one = EvaluateMovePolicy(mdp, baseline, starts);
  omp_set_num_threads(2);
  const MoveEvalResult two = EvaluateMovePolicy(mdp, baseline, starts);
  EXPECT_GE(one.summary.rate, 0.98);
  EXPECT_GT(one.summary.mean_steps, 5.0);
  EXPECT_LT(one.summary.mean_steps, 30.0);
  EXPECT_EQ(one.summary, two.summary);
  for (size_t i = 0; i < starts.size(); ++i) {
    ASSERT_EQ(one.episodes[i].cycles, two.episodes[i].cycles);
  }
}

TEST(InterceptBaselineTest, TakesTheOneStepSuccessWhenThereIsOne) {
  const InterceptMdp mdp(sim::Params{});
  InterceptState s = mdp.Reset(5);
  s.player.pos = {-1.5, 0.0};
  s.player.vel = {};
  s.player.body = 0.0;
  s.ball.pos = {0.0, 0.0};
  s.ball.vel = {};
  InterceptBaselinePolicy baseline(&mdp);
  const sim::Command c = baseline.Act(s);
  InterceptState next;
  mdp.Apply(s, c, false, 0, &next);
  EXPECT_EQ(mdp.Classify(next), rl::Terminal::kSuccess);
}

}  // namespace
}  // namespace stormer::skills
