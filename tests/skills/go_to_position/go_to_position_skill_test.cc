// Tests of skills/go_to_position/go_to_position_baseline.cc and go_to_position_skill.cc: the
// baseline's success on held-out starts (with and without an opponent near the line), its
// waypoint, frame invariance of the skill, and determinism of evaluation for 1 and 2 threads.
#include "skills/go_to_position/go_to_position_skill.h"

#include <gtest/gtest.h>
#include <omp.h>

#include "librl/eval.h"
#include "libsim/geometry.h"
#include "skills/common/move_eval.h"
#include "skills/go_to_position/go_to_position_baseline.h"

namespace stormer::skills {
namespace {

TEST(GoToPositionBaselineTest, ReachesTheTargetOnHeldOutStartsForAnyThreadCount) {
  const GoToPositionMdp mdp(sim::Params{});
  const GoToPositionBaselinePolicy baseline(&mdp);
  EXPECT_EQ(baseline.Name(), "baseline");
  const std::vector<GoToPositionState> starts = rl::HeldOutStarts(mdp, 0, 300);
  omp_set_num_threads(1);
  const MoveEvalResult one = EvaluateMovePolicy(mdp, baseline, starts);
  omp_set_num_threads(2);
  const MoveEvalResult two = EvaluateMovePolicy(mdp, baseline, starts);
  EXPECT_GE(one.summary.rate, 0.97);
  EXPECT_EQ(one.summary, two.summary);
  int with = 0, with_ok = 0;
  for (size_t i = 0; i < starts.size(); ++i) {
    ASSERT_EQ(one.episodes[i].cycles, two.episodes[i].cycles);
    if (starts[i].has_opponent) {
      ++with;
      with_ok += one.episodes[i].success ? 1 : 0;
    }
  }
  EXPECT_GT(with, 100);
  EXPECT_GE(with_ok, 0.95 * with);
}

TEST(GoToPositionBaselineTest, AimsBesideAnOpponentOnTheLine) {
  const GoToPositionMdp mdp(sim::Params{});
  GoToPositionState s = mdp.Reset(3);
  s.player.pos = {0.0, 0.0};
  s.player.body = 0.0;
  s.target = {6.0, 0.0};
  s.has_opponent = true;
  s.opponent.pos = {3.0, 0.3};
  const GoToPositionBaselinePolicy baseline(&mdp);
  bool waypoint = false;
  const sim::Vec2 aim = baseline.AimPoint(s, &waypoint);
  EXPECT_TRUE(waypoint);
  EXPECT_NEAR(aim.x, 3.0, 1e-12);
  EXPECT_NEAR(aim.y, 0.3 - 1.2, 1e-12);  // on the side away from the opponent
  s.opponent.pos = {3.0, 1.5};           // beside the way: straight to the target
  EXPECT_EQ(baseline.AimPoint(s, &waypoint), s.target);
  EXPECT_FALSE(waypoint);
}

sim::WorldState World(double angle, sim::Vec2 shift) {
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 4);
  w.AddPlayer(p, sim::Side::kLeft, 1, sim::Vec2{1.0, 2.0}.Rotated(angle) + shift, 2.0 + angle);
  w.AddPlayer(p, sim::Side::kRight, 1, sim::Vec2{3.0, 2.4}.Rotated(angle) + shift, 0.0);
  w.players[0].vel = sim::Vec2{0.1, 0.2}.Rotated(angle);
  return w;
}

TEST(GoToPositionSkillTest, CommandAndValueAreInvariantUnderRotationAndShift) {
  const sim::Params p;
  const GoToPositionMdp mdp(p);
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    GoToPositionSkill skill(p, MakeValueNets(mdp, {12}, 0.5, seed));
    const sim::Vec2 target{6.0, 2.0};
    const sim::WorldState base = World(0.0, {});
    const sim::Command c0 = skill.Command(base, 0, target, 1);
    const double v0 = skill.Value(base, 0, target, 1);
    const GoToPositionState s0 = skill.ToMdpState(base, 0, target, 1);
    EXPECT_NEAR(s0.target.y, 0.0, 1e-12);
    EXPECT_NEAR(s0.target.x, 5.0, 1e-12);
    EXPECT_TRUE(s0.has_opponent);
    for (double angle : {1.0, -2.5}) {
      const sim::Vec2 shift{-12.0, 8.0};
      const sim::WorldState w = World(angle, shift);
      const sim::Vec2 t = target.Rotated(angle) + shift;
      const sim::Command c = skill.Command(w, 0, t, 1);
      EXPECT_EQ(c.type, c0.type);
      EXPECT_NEAR(c.dir, c0.dir, 1e-9);
      EXPECT_NEAR(c.left.power, c0.left.power, 1e-9);
      EXPECT_NEAR(skill.Value(w, 0, t, 1), v0, 1e-9);
    }
    EXPECT_FALSE(skill.ToMdpState(base, 0, target, -1).has_opponent);
    EXPECT_EQ(skill.Value(base, 0, base.players[0].pos + sim::Vec2{0.5, 0.0}, -1), 0.0);
  }
}

TEST(GoToPositionSkillTest, LearnedEvaluationIsIdenticalForOneAndTwoThreads) {
  const GoToPositionMdp mdp(sim::Params{});
  const LookaheadPolicy<GoToPositionMdp> policy(&mdp, MakeValueNets(mdp, {12}, 0.5, 7));
  const std::vector<GoToPositionState> starts = rl::HeldOutStarts(mdp, 0, 24);
  omp_set_num_threads(1);
  const MoveEvalResult one = EvaluateMovePolicy(mdp, policy, starts);
  omp_set_num_threads(2);
  const MoveEvalResult two = EvaluateMovePolicy(mdp, policy, starts);
  EXPECT_EQ(one.summary, two.summary);
  for (size_t i = 0; i < starts.size(); ++i) {
    ASSERT_EQ(one.episodes[i].cycles, two.episodes[i].cycles);
  }
}

}  // namespace
}  // namespace stormer::skills
