// Tests of skills/dribble/dribble_skill.cc and the learned policy over the dribble MDP: frame
// invariance, evaluation determinism for 1 and 2 OpenMP threads, and a one-cycle RTDP smoke
// training.
#include "skills/dribble/dribble_skill.h"

#include <gtest/gtest.h>
#include <omp.h>

#include "librl/eval.h"
#include "librl/rtdp.h"
#include "libsim/geometry.h"
#include "skills/common/move_eval.h"
#include "skills/common/move_policy.h"

namespace stormer::skills {
namespace {

sim::WorldState World(sim::Vec2 shift, double rotate, double body, sim::Vec2 vel, sim::Vec2 ball,
                      sim::Vec2 ball_vel) {
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 1);
  w.AddPlayer(p, sim::Side::kLeft, 1, shift, sim::NormalizeAngle(body + rotate));
  w.players[0].vel = vel.Rotated(rotate);
  w.ball.pos = shift + ball.Rotated(rotate);
  w.ball.vel = ball_vel.Rotated(rotate);
  return w;
}

TEST(DribbleSkillTest, SameSituationRotatedAndShiftedGivesTheSameCommand) {
  const DribbleMdp mdp(sim::Params{}, DribbleMdpSettings{});
  DribbleSkill skill(sim::Params{}, DribbleMdpSettings{}, MakeValueNets(mdp, {8}, 0.5, 3));
  rl::Rng rng(11);
  for (int i = 0; i < 30; ++i) {
    const sim::Vec2 ball = sim::Vec2::Polar(rng.Uniform(0.4, 1.0), rng.Uniform(-3.0, 3.0));
    const sim::Vec2 bv = sim::Vec2::Polar(rng.Uniform(0.0, 0.5), rng.Uniform(-3.0, 3.0));
    const sim::Vec2 vel = sim::Vec2::Polar(rng.Uniform(0.0, 0.5), rng.Uniform(-3.0, 3.0));
    const double body = rng.Uniform(-3.0, 3.0);
    // Direction 0 in the first world; the second is rotated by 0.8 rad with the direction.
    const sim::Command a = skill.Command(World({0, 0}, 0.0, body, vel, ball, bv), 0, 0.0);
    const sim::Command b = skill.Command(World({10, 4}, 0.8, body, vel, ball, bv), 0, 0.8);
    EXPECT_EQ(a.type, b.type) << i;
    EXPECT_NEAR(a.power, b.power, 1e-6) << i;
    EXPECT_NEAR(a.dir, b.dir, 1e-6) << i;
    EXPECT_NEAR(a.left.power, b.left.power, 1e-6) << i;
    EXPECT_NEAR(skill.Value(World({0, 0}, 0.0, body, vel, ball, bv), 0, 0.0),
                skill.Value(World({10, 4}, 0.8, body, vel, ball, bv), 0, 0.8), 1e-9);
  }
}

TEST(DribbleSkillTest, EvaluationIsIdenticalForOneAndTwoThreads) {
  const DribbleMdp mdp(sim::Params{}, DribbleMdpSettings{});
  const LookaheadPolicy<DribbleMdp> policy(&mdp, MakeValueNets(mdp, {8}, 0.5, 5));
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

TEST(DribbleSkillTest, OneShortRtdpCycleTrains) {
  const DribbleMdp mdp(sim::Params{}, DribbleMdpSettings{});
  const std::vector<rl::Net> fresh = MakeValueNets(mdp, {8}, 0.5, 7);
  rl::RtdpSettings rs;
  rs.seed = 3;
  rs.trials_per_cycle = 20;
  rs.backprop.learning_rate = 0.1;
  rl::Rtdp<DribbleMdp> rtdp(&mdp, fresh, rs);
  const rl::RtdpCycleStats st = rtdp.RunCycle();
  EXPECT_EQ(st.trials, 20);
  EXPECT_GT(st.updates, 0);
  const double x[8] = {6.0, 0.3, 0.2, 0.0, 0.5, 0.1, 0.0, 0.0};
  Eigen::Map<const Eigen::VectorXd> in(x, 8);
  rl::NetWorkspace ws;
  EXPECT_NE(fresh[0].Value(in, &ws), rtdp.nets()[0].Value(in, &ws));
}

}  // namespace
}  // namespace stormer::skills
