// Tests of skills/dribble/dribble_mdp.cc: the MDP conformance suite, the 88 commands, the start
// sampler (and the training curriculum), S+ / S- by hand-built states, and feature mirroring.
#include "skills/dribble/dribble_mdp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "librl/mdp_check.h"
#include "libsim/geometry.h"
#include "tests/skills/common/sampler_corners.h"

namespace stormer::skills {
namespace {

DribbleMdp Mdp(DribbleMdpSettings s = {}) { return DribbleMdp(sim::Params{}, s); }

DribbleState Make(const DribbleMdp& mdp, sim::Vec2 player, sim::Vec2 ball, sim::Vec2 ball_vel,
                  double body = 0.0) {
  DribbleState s = mdp.Reset(1);
  s.player.pos = player;
  s.player.vel = {0.0, 0.0};
  s.player.body = body;
  s.player.body_pending = body;
  s.ball.pos = ball;
  s.ball.vel = ball_vel;
  return s;
}

TEST(DribbleMdpTest, PassesTheMdpConformanceSuite) {
  const std::vector<std::string> problems = rl::CheckMdp(Mdp(), {.episodes = 10});
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(DribbleMdpTest, CommandsAreDashesTurnsAndWeakKicks) {
  EXPECT_EQ(Mdp().NumActions(), 88);
  for (int a = 0; a < 4; ++a) {
    EXPECT_EQ(DribbleActionCommand(a).type, sim::CommandType::kDash);
    EXPECT_DOUBLE_EQ(DribbleActionCommand(a).left.power, 40.0 + 20.0 * a);
  }
  EXPECT_EQ(DribbleActionCommand(4).type, sim::CommandType::kTurn);
  EXPECT_DOUBLE_EQ(DribbleActionCommand(4).dir, -180.0);
  EXPECT_DOUBLE_EQ(DribbleActionCommand(15).dir, 150.0);
  EXPECT_EQ(DribbleActionCommand(16).type, sim::CommandType::kKick);
  EXPECT_DOUBLE_EQ(DribbleActionCommand(16).power, 10.0);
  EXPECT_DOUBLE_EQ(DribbleActionCommand(18).power, 30.0);
  EXPECT_DOUBLE_EQ(DribbleActionCommand(16).dir, -180.0);
  EXPECT_DOUBLE_EQ(DribbleActionCommand(87).dir, -180.0 + 15.0 * 23);
}

TEST(DribbleMdpTest, StartStatesMatchTheSampler) {
  const DribbleMdp mdp = Mdp();
  const sim::Params p;
  const double touch = p.player_size + p.ball_size;
  for (uint64_t seed = 1; seed <= 2000; ++seed) {
    const DribbleState s = mdp.Reset(seed);
    ASSERT_EQ(s.target, (sim::Vec2{8.0, 0.0}));
    ASSERT_LE(std::fabs(s.player.body), sim::kPi / 2 + 1e-12);
    ASSERT_LE(s.player.vel.R(), 0.6 + 1e-12);
    if (s.player.vel.R() > 1e-9) {
      ASSERT_NEAR(sim::NormalizeAngle(s.player.vel.Th() - s.player.body), 0.0, 1e-9);
    }
    const double r = ((s.ball.pos - s.player.pos).R() - touch) / p.kickable_margin;
    ASSERT_GE(r, 0.1 - 1e-12);
    ASSERT_LE(r, 0.9 + 1e-12);
    ASSERT_EQ(s.ball.vel.R2(), 0.0);
    ASSERT_EQ(s.terminal, rl::Terminal::kNone);
  }
  DribbleMdpSettings curriculum;
  curriculum.start_target_min = 1.5;
  const DribbleMdp train = Mdp(curriculum);
  double lo = 8.0;
  for (uint64_t seed = 1; seed <= 500; ++seed) {
    const double x = train.Reset(seed).target.x;
    ASSERT_GE(x, 1.5);
    ASSERT_LE(x, 8.0);
    lo = std::min(lo, x);
  }
  EXPECT_LT(lo, 2.0);
  // Broad training starts: the ball anywhere within 2 m, moving; terminal states classified.
  DribbleMdpSettings broad;
  broad.start_broad = true;
  const DribbleMdp wide = Mdp(broad);
  double far = 0.0;
  for (uint64_t seed = 1; seed <= 500; ++seed) {
    const DribbleState s = wide.Reset(seed);
    const double d = (s.ball.pos - s.player.pos).R();
    ASSERT_LE(d, 2.0 + 1e-12);
    ASSERT_LE(s.ball.vel.R(), 1.0 + 1e-12);
    ASSERT_EQ(s.terminal, wide.ClassifyWorld(s.ball, s.player, s.target));
    far = std::max(far, d);
  }
  EXPECT_GT(far, 1.5);
}

TEST(DribbleMdpTest, SuccessAndFailureByHand) {
  const DribbleMdp mdp = Mdp();
  const sim::Command turn = sim::Command::Turn(0.0);
  DribbleState next;
  // Near the target with the ball: S+.
  mdp.Apply(Make(mdp, {7.5, 0.0}, {8.0, 0.0}, {0, 0}), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kSuccess);
  // Near the target without the ball (2 m away): not terminal.
  mdp.Apply(Make(mdp, {7.5, 0.0}, {9.5, 0.0}, {0, 0}), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kNone);
  // The ball beyond 2.5 m: S-.
  mdp.Apply(Make(mdp, {0.0, 0.0}, {2.4, 0.0}, {0.5, 0}), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kFailure);
  // The ball out of the pitch: S-.
  DribbleState out = Make(mdp, {0.0, 33.5}, {0.0, 33.9}, {0.0, 0.5});
  mdp.Apply(out, turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kFailure);
}

TEST(DribbleMdpTest, MirroredStatesHaveTheSameFeatures) {
  const DribbleMdp mdp = Mdp();
  rl::Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    DribbleState s = Make(mdp, {rng.Uniform(-3, 6), rng.Uniform(-3, 3)},
                          {rng.Uniform(-3, 6), rng.Uniform(-3, 3)},
                          {rng.Uniform(-1, 1), rng.Uniform(-1, 1)}, rng.Uniform(-3, 3));
    s.player.vel = {rng.Uniform(-1, 1), rng.Uniform(-1, 1)};
    DribbleState m = s;
    m.player.pos.y = -s.player.pos.y;
    m.player.vel.y = -s.player.vel.y;
    m.player.body = -s.player.body;
    m.ball.pos.y = -s.ball.pos.y;
    m.ball.vel.y = -s.ball.vel.y;
    double f[8], g[8];
    mdp.Features(s, f);
    mdp.Features(m, g);
    for (int k = 0; k < 8; ++k) EXPECT_NEAR(f[k], g[k], 1e-9) << k;
    EXPECT_GE(f[1], 0.0);
    EXPECT_NEAR(f[0], (s.target - s.player.pos).R(), 1e-12);
  }
  EXPECT_EQ(mdp.FeatureNames().size(), 8u);
  EXPECT_EQ(mdp.InputScales().size(), 8u);
}

// The start sampler (the test sets' and training's broad one) finishes at every corner of the
// parameter ranges with finite starts.
TEST(DribbleMdpTest, StartSamplerFinishesAtEveryParameterCorner) {
  for (bool broad : {false, true}) {
    DribbleMdpSettings settings;
    settings.start_broad = broad;
    const std::vector<std::string> threw = testing::SampleAtEveryCorner(
        "dribble", [&](const sim::Params& p) { return DribbleMdp(p, settings); },
        [](const DribbleMdp& mdp, uint64_t seed) { return mdp.Reset(seed); },
        [](const DribbleState& s) { return testing::Finite(s.ball) && testing::Finite(s.player); });
    EXPECT_TRUE(threw.empty()) << threw.front();
  }
}

}  // namespace
}  // namespace stormer::skills
