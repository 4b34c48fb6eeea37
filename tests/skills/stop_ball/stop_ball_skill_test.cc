// Tests of skills/stop_ball/stop_ball_skill.cc and the learned policy over the stop-ball MDP:
// frame invariance of the skill, the value on terminal situations, evaluation determinism for 1
// and 2 OpenMP threads, and a one-cycle RTDP smoke training.
#include "skills/stop_ball/stop_ball_skill.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "librl/eval.h"
#include "librl/rtdp.h"
#include "libsim/geometry.h"
#include "skills/common/move_eval.h"
#include "skills/common/move_policy.h"

namespace stormer::skills {
namespace {

sim::WorldState World(sim::Vec2 player, double body, sim::Vec2 ball_rel, sim::Vec2 ball_vel,
                      double rotate) {
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 1);
  w.AddPlayer(p, sim::Side::kLeft, 1, player, sim::NormalizeAngle(body + rotate));
  w.ball.pos = player + ball_rel.Rotated(rotate);
  w.ball.vel = ball_vel.Rotated(rotate);
  return w;
}

TEST(StopBallSkillTest, SameSituationRotatedAndShiftedGivesTheSameCommand) {
  const StopBallMdp mdp(sim::Params{}, StopBallMdpSettings{});
  StopBallSkill skill(sim::Params{}, StopBallMdpSettings{}, MakeValueNets(mdp, {8}, 0.5, 3));
  rl::Rng rng(11);
  for (int i = 0; i < 30; ++i) {
    const sim::Vec2 rel = sim::Vec2::Polar(rng.Uniform(0.5, 1.0), rng.Uniform(-3.0, 3.0));
    const sim::Vec2 vel = sim::Vec2::Polar(rng.Uniform(0.2, 2.0), rng.Uniform(-3.0, 3.0));
    const double body = rng.Uniform(-3.0, 3.0);
    const sim::Command a = skill.Command(World({0.0, 0.0}, body, rel, vel, 0.0), 0);
    const sim::Command b = skill.Command(World({12.0, -7.0}, body, rel, vel, 1.234), 0);
    EXPECT_EQ(a.type, b.type) << i;
    EXPECT_NEAR(a.power, b.power, 1e-6) << i;
    EXPECT_NEAR(a.dir, b.dir, 1e-6) << i;
    EXPECT_NEAR(skill.Value(World({0.0, 0.0}, body, rel, vel, 0.0), 0),
                skill.Value(World({12.0, -7.0}, body, rel, vel, 1.234), 0), 1e-9);
  }
  // A ball far away is S-: value 1.
  EXPECT_EQ(skill.Value(World({0, 0}, 0.0, {3.0, 0.0}, {0.0, 0.0}, 0.0), 0), 1.0);
  // A resting ball close by is S+: value 0.
  EXPECT_EQ(skill.Value(World({0, 0}, 0.0, {0.5, 0.0}, {0.0, 0.0}, 0.0), 0), 0.0);
}

TEST(StopBallSkillTest, EvaluationIsIdenticalForOneAndTwoThreads) {
  const StopBallMdp mdp(sim::Params{}, StopBallMdpSettings{});
  const LookaheadPolicy<StopBallMdp> policy(&mdp, MakeValueNets(mdp, {8}, 0.5, 5));
  const auto starts = rl::HeldOutStarts(mdp, 0, 40);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const MoveEvalResult one = EvaluateMovePolicy(mdp, policy, starts);
  omp_set_num_threads(2);
  const MoveEvalResult two = EvaluateMovePolicy(mdp, policy, starts);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.summary, two.summary);
  EXPECT_EQ(one.SuccessFlags(), two.SuccessFlags());
}

TEST(StopBallSkillTest, OneShortRtdpCycleTrains) {
  const StopBallMdp mdp(sim::Params{}, StopBallMdpSettings{});
  const std::vector<rl::Net> fresh = MakeValueNets(mdp, {8}, 0.5, 7);
  rl::RtdpSettings rs;
  rs.seed = 3;
  rs.trials_per_cycle = 20;
  rs.backprop.learning_rate = 0.3;
  rs.timeout_target = 1.0;
  rl::Rtdp<StopBallMdp> rtdp(&mdp, fresh, rs);
  const rl::RtdpCycleStats st = rtdp.RunCycle();
  EXPECT_EQ(st.trials, 20);
  EXPECT_GT(st.updates, 0);
  EXPECT_EQ(st.successes + st.failures + st.timeouts, 20);
  double before[6] = {0.6, 0.2, 0.1, 0.0, 0.0, 0.0};
  Eigen::Map<const Eigen::VectorXd> x(before, 6);
  rl::NetWorkspace ws;
  EXPECT_NE(fresh[0].Value(x, &ws), rtdp.nets()[0].Value(x, &ws));
}

}  // namespace
}  // namespace stormer::skills
