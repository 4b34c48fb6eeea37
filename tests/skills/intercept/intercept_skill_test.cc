// Tests of skills/intercept/intercept_skill.cc: the frame (the ball at the origin rolling along
// +x), frame invariance of the command and value, terminal values, determinism of the learned
// policy's evaluation for 1 and 2 OpenMP threads, and a smoke RTDP cycle on the MDP.
#include "skills/intercept/intercept_skill.h"

#include <gtest/gtest.h>
#include <omp.h>

#include "librl/eval.h"
#include "librl/rtdp.h"
#include "libsim/geometry.h"
#include "skills/common/move_eval.h"

namespace stormer::skills {
namespace {

std::vector<rl::Net> Nets(const InterceptMdp& mdp, uint64_t seed) {
  return MakeValueNets(mdp, {12}, 0.5, seed);
}

// A world with one player and the ball, the situation rotated by `angle` about the origin and
// shifted by `shift`.
sim::WorldState World(double angle, sim::Vec2 shift) {
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 9);
  w.AddPlayer(p, sim::Side::kLeft, 1, sim::Vec2{-3.0, 4.0}.Rotated(angle) + shift, 0.4 + angle);
  w.players[0].vel = sim::Vec2{0.2, -0.1}.Rotated(angle);
  w.ball.pos = sim::Vec2{1.0, 0.5}.Rotated(angle) + shift;
  w.ball.vel = sim::Vec2{1.2, 0.3}.Rotated(angle);
  return w;
}

TEST(InterceptSkillTest, TheFramePutsTheBallAtTheOriginRollingAlongX) {
  const sim::Params p;
  InterceptSkill skill(p, Nets(InterceptMdp(p), 1));
  const InterceptState s = skill.ToMdpState(World(0.7, {10.0, -5.0}), 0);
  EXPECT_NEAR(s.ball.pos.R(), 0.0, 1e-12);
  EXPECT_NEAR(s.ball.vel.y, 0.0, 1e-12);
  EXPECT_GT(s.ball.vel.x, 0.0);
  EXPECT_NEAR(s.ball.vel.x, sim::Vec2(1.2, 0.3).R(), 1e-12);
  EXPECT_NEAR((s.player.pos - s.ball.pos).R(), sim::Vec2(-4.0, 3.5).R(), 1e-12);
}

TEST(InterceptSkillTest, CommandAndValueAreInvariantUnderRotationAndShift) {
  const sim::Params p;
  const InterceptMdp mdp(p);
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    InterceptSkill skill(p, Nets(mdp, seed));
    const sim::WorldState base = World(0.0, {0.0, 0.0});
    const sim::Command c0 = skill.Command(base, 0);
    const double v0 = skill.Value(base, 0);
    for (double angle : {0.5, -2.0, 3.0}) {
      const sim::WorldState w = World(angle, {20.0, -7.0});
      const sim::Command c = skill.Command(w, 0);
      EXPECT_EQ(c.type, c0.type);
      EXPECT_NEAR(c.dir, c0.dir, 1e-9);
      EXPECT_NEAR(c.left.power, c0.left.power, 1e-9);
      EXPECT_NEAR(skill.Value(w, 0), v0, 1e-9);
    }
  }
}

TEST(InterceptSkillTest, ValueIsZeroWhenTheBallIsSafelyKickable) {
  const sim::Params p;
  InterceptSkill skill(p, Nets(InterceptMdp(p), 2));
  sim::WorldState w = World(0.0, {});
  w.ball.pos = w.players[0].pos + sim::Vec2{0.5, 0.2};
  EXPECT_EQ(skill.Value(w, 0), 0.0);
  const double v = skill.Value(World(0.0, {}), 0);
  EXPECT_GT(v, 0.0);
  EXPECT_LT(v, 1.0);
}

TEST(InterceptSkillTest, LearnedEvaluationIsIdenticalForOneAndTwoThreads) {
  const sim::Params p;
  const InterceptMdp mdp(p);
  const LookaheadPolicy<InterceptMdp> policy(&mdp, Nets(mdp, 3));
  const std::vector<InterceptState> starts = rl::HeldOutStarts(mdp, 0, 24);
  omp_set_num_threads(1);
  const MoveEvalResult one = EvaluateMovePolicy(mdp, policy, starts);
  omp_set_num_threads(2);
  const MoveEvalResult two = EvaluateMovePolicy(mdp, policy, starts);
  EXPECT_EQ(one.summary, two.summary);
  for (size_t i = 0; i < starts.size(); ++i) {
    ASSERT_EQ(one.episodes[i].success, two.episodes[i].success);
    ASSERT_EQ(one.episodes[i].cycles, two.episodes[i].cycles);
  }
}

TEST(InterceptSkillTest, OneSmokeRtdpCycleUpdatesTheNet) {
  const sim::Params p;
  const InterceptMdp mdp(p);
  const std::vector<rl::Net> fresh = Nets(mdp, 4);
  rl::RtdpSettings settings{.seed = 5, .trials_per_cycle = 3};
  settings.backprop.learning_rate = 0.1;
  settings.timeout_target = 1.0;
  rl::Rtdp<InterceptMdp> rtdp(&mdp, fresh, settings);
  const rl::RtdpCycleStats stats = rtdp.RunCycle();
  EXPECT_EQ(stats.trials, 3);
  EXPECT_GT(stats.updates, 0);
  EXPECT_NE(rtdp.nets()[0].params(), fresh[0].params());
  EXPECT_TRUE(rtdp.nets()[0].params().allFinite());
}

}  // namespace
}  // namespace stormer::skills
