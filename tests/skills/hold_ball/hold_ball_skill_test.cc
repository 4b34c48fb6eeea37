// Tests of skills/hold_ball/hold_ball_skill.cc and the learned policy over the hold-ball MDP:
// frame invariance, the value of a lost ball, evaluation determinism for 1 and 2 OpenMP threads
// and a one-cycle RTDP smoke training.
#include "skills/hold_ball/hold_ball_skill.h"

#include <gtest/gtest.h>
#include <omp.h>

#include "librl/eval.h"
#include "librl/rtdp.h"
#include "libsim/geometry.h"
#include "skills/common/move_eval.h"
#include "skills/common/move_policy.h"

namespace stormer::skills {
namespace {

sim::WorldState World(sim::Vec2 shift, double rotate, double body, sim::Vec2 ball,
                      sim::Vec2 ball_vel, sim::Vec2 opp, double opp_body, sim::Vec2 opp_vel) {
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 1);
  w.AddPlayer(p, sim::Side::kLeft, 1, shift, sim::NormalizeAngle(body + rotate));
  w.AddPlayer(p, sim::Side::kRight, 1, shift + opp.Rotated(rotate),
              sim::NormalizeAngle(opp_body + rotate));
  w.players[1].vel = opp_vel.Rotated(rotate);
  w.ball.pos = shift + ball.Rotated(rotate);
  w.ball.vel = ball_vel.Rotated(rotate);
  return w;
}

TEST(HoldBallSkillTest, SameSituationRotatedAndShiftedGivesTheSameCommand) {
  const HoldBallMdp mdp(sim::Params{}, HoldBallMdpSettings{});
  HoldBallSkill skill(sim::Params{}, HoldBallMdpSettings{}, MakeValueNets(mdp, {8}, 0.5, 3));
  rl::Rng rng(11);
  for (int i = 0; i < 20; ++i) {
    const sim::Vec2 ball = sim::Vec2::Polar(rng.Uniform(0.5, 0.9), rng.Uniform(-3.0, 3.0));
    const sim::Vec2 bv = sim::Vec2::Polar(rng.Uniform(0.0, 0.3), rng.Uniform(-3.0, 3.0));
    const sim::Vec2 opp = sim::Vec2::Polar(rng.Uniform(2.5, 4.0), rng.Uniform(-3.0, 3.0));
    const sim::Vec2 ov = sim::Vec2::Polar(rng.Uniform(0.0, 0.5), rng.Uniform(-3.0, 3.0));
    const double body = rng.Uniform(-3.0, 3.0), ob = rng.Uniform(-3.0, 3.0);
    const sim::WorldState a = World({0, 0}, 0.0, body, ball, bv, opp, ob, ov);
    const sim::WorldState b = World({-20, 9}, -2.1, body, ball, bv, opp, ob, ov);
    const sim::Command ca = skill.Command(a, 0, 1, i);
    const sim::Command cb = skill.Command(b, 0, 1, i);
    EXPECT_EQ(ca.type, cb.type) << i;
    EXPECT_NEAR(ca.power, cb.power, 1e-6) << i;
    EXPECT_NEAR(ca.dir, cb.dir, 1e-6) << i;
    EXPECT_NEAR(skill.Value(a, 0, 1, i), skill.Value(b, 0, 1, i), 1e-9);
  }
  // The ball at the opponent's feet is lost: value 1.
  const sim::WorldState lost = World({0, 0}, 0.0, 0.0, {0.9, 0}, {0, 0}, {1.5, 0}, 0.0, {0, 0});
  EXPECT_EQ(skill.Value(lost, 0, 1), 1.0);
}

TEST(HoldBallSkillTest, EvaluationIsIdenticalForOneAndTwoThreads) {
  const HoldBallMdp mdp(sim::Params{}, HoldBallMdpSettings{});
  const LookaheadPolicy<HoldBallMdp> policy(&mdp, MakeValueNets(mdp, {8}, 0.5, 5));
  const auto starts = rl::HeldOutStarts(mdp, 0, 12);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const MoveEvalResult one = EvaluateMovePolicy(mdp, policy, starts);
  omp_set_num_threads(2);
  const MoveEvalResult two = EvaluateMovePolicy(mdp, policy, starts);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.summary, two.summary);
  EXPECT_EQ(one.SuccessFlags(), two.SuccessFlags());
}

TEST(HoldBallSkillTest, OneShortRtdpCycleTrains) {
  const HoldBallMdp mdp(sim::Params{}, HoldBallMdpSettings{});
  const std::vector<rl::Net> fresh = MakeValueNets(mdp, {8}, 0.5, 7);
  rl::RtdpSettings rs;
  rs.seed = 3;
  rs.trials_per_cycle = 5;
  rs.backprop.learning_rate = 0.1;
  rl::Rtdp<HoldBallMdp> rtdp(&mdp, fresh, rs);
  const rl::RtdpCycleStats st = rtdp.RunCycle();
  EXPECT_EQ(st.trials, 5);
  EXPECT_GT(st.updates, 0);
  EXPECT_EQ(st.successes + st.failures + st.timeouts, 5);
  const double x[11] = {0.6, 0.2, 0.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.5, 1.0, 0.0};
  Eigen::Map<const Eigen::VectorXd> in(x, 11);
  rl::NetWorkspace ws;
  EXPECT_NE(fresh[0].Value(in, &ws), rtdp.nets()[0].Value(in, &ws));
}

}  // namespace
}  // namespace stormer::skills
