// Tests of skills/intercept/intercept_mdp.cc: the MDP conformance suite, the command grid, the
// start sampler, S+ / S- / timeout, features and their mirror symmetry, the analytic value bound.
#include "skills/intercept/intercept_mdp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "librl/mdp_check.h"
#include "libsim/geometry.h"
#include "skills/common/move_eval.h"
#include "tests/skills/common/sampler_corners.h"

namespace stormer::skills {
namespace {

// A state with the player at `pos` (body `body` rad, velocity `vel`) and the ball at `ball`
// rolling with `ball_vel`.
InterceptState Make(const InterceptMdp& mdp, sim::Vec2 pos, double body, sim::Vec2 vel,
                    sim::Vec2 ball, sim::Vec2 ball_vel) {
  InterceptState s = mdp.Reset(1);
  s.player.pos = pos;
  s.player.body = body;
  s.player.body_pending = body;
  s.player.vel = vel;
  s.ball.pos = ball;
  s.ball.vel = ball_vel;
  s.ball.accel = {};
  s.t = 0;
  return s;
}

// Always the same command (for timeout tests).
class FixedPolicy : public MovePolicy<InterceptState> {
 public:
  explicit FixedPolicy(sim::Command c) : c_(c) {}
  sim::Command Act(const InterceptState&) override { return c_; }
  std::unique_ptr<MovePolicy<InterceptState>> Clone() const override {
    return std::make_unique<FixedPolicy>(c_);
  }
  std::string Name() const override { return "fixed"; }

 private:
  sim::Command c_;
};

TEST(InterceptMdpTest, PassesTheMdpConformanceSuite) {
  const InterceptMdp mdp(sim::Params{});
  const std::vector<std::string> problems = rl::CheckMdp(mdp, {.episodes = 10});
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(InterceptMdpTest, CommandGridIs73TurnsAnd4Dashes) {
  const InterceptMdp mdp(sim::Params{});
  EXPECT_EQ(mdp.NumActions(), 77);
  EXPECT_EQ(InterceptActionCommand(0).type, sim::CommandType::kTurn);
  EXPECT_DOUBLE_EQ(InterceptActionCommand(0).dir, -179.99);
  EXPECT_DOUBLE_EQ(InterceptActionCommand(1).dir, -175.0);
  EXPECT_DOUBLE_EQ(InterceptActionCommand(36).dir, 0.0);
  EXPECT_DOUBLE_EQ(InterceptActionCommand(71).dir, 175.0);
  EXPECT_DOUBLE_EQ(InterceptActionCommand(72).dir, 179.99);
  for (int a = 73; a < 77; ++a) {
    const sim::Command c = InterceptActionCommand(a);
    EXPECT_EQ(c.type, sim::CommandType::kDash);
    EXPECT_DOUBLE_EQ(c.left.power, 40.0 + 20.0 * (a - 73));
    EXPECT_DOUBLE_EQ(c.left.dir, 0.0);
  }
}

TEST(InterceptMdpTest, StartStatesFollowTheSampler) {
  const InterceptMdp mdp(sim::Params{});
  const InterceptMdpSettings& c = mdp.settings();
  int easy = 0, aligned = 0, fast = 0;
  double max_ball_speed = 0.0;
  for (uint64_t seed = 1; seed <= 4000; ++seed) {
    const InterceptState s = mdp.Reset(seed);
    ASSERT_EQ(s.ball.pos, (sim::Vec2{0.0, 0.0}));
    ASSERT_EQ(s.ball.vel.y, 0.0);
    ASSERT_GE(s.ball.vel.x, 0.0);
    ASSERT_LE(s.ball.vel.x, c.v_range);
    max_ball_speed = std::max(max_ball_speed, s.ball.vel.x);
    const double d = s.player.pos.R();
    ASSERT_GE(d, c.start_min_distance - 1e-12);
    ASSERT_LE(std::fabs(s.player.pos.x), c.start_half_side);
    ASSERT_LE(std::fabs(s.player.pos.y), c.start_half_side);
    easy += std::fabs(d - c.start_min_distance) < 1e-9 ? 1 : 0;
    ASSERT_GE(s.player.body, 0.0);
    ASSERT_LE(s.player.body, sim::kPi);
    const double v = s.player.vel.R();
    ASSERT_LE(v, c.start_speed_max + 1e-12);
    if (v > c.start_align_speed) {
      ++fast;
      const double err = std::fabs(sim::NormalizeAngle(s.player.vel.Th() - s.player.body));
      ASSERT_LE(err, sim::Deg2Rad(c.start_align_deg) + 1e-9);
      aligned += 1;
    }
    ASSERT_EQ(mdp.Classify(s), rl::Terminal::kNone);
    ASSERT_EQ(s.t, 0);
  }
  EXPECT_GT(max_ball_speed, 0.99 * c.v_range);
  EXPECT_NEAR(easy / 4000.0, 0.1, 0.02);  // plus the rare starts pushed out from < 1.2 m
  EXPECT_GT(fast, 1000);
  EXPECT_EQ(aligned, fast);
  const InterceptState a = mdp.Reset(77), b = mdp.Reset(77), o = mdp.Reset(78);
  EXPECT_EQ(a.player.pos, b.player.pos);
  EXPECT_EQ(a.player.vel, b.player.vel);
  EXPECT_EQ(a.ball.vel, b.ball.vel);
  EXPECT_NE(a.player.pos, o.player.pos);
}

TEST(InterceptMdpTest, SuccessIsKickableWithTheSafetyMargin) {
  const InterceptMdp mdp(sim::Params{});
  const InterceptState s0 = mdp.Reset(3);
  const double r =
      s0.player.type.player_size + sim::Params{}.ball_size + s0.player.type.kickable_margin - 0.15;
  EXPECT_DOUBLE_EQ(mdp.SuccessRadius(s0.player), r);
  EXPECT_NEAR(r, 0.935, 1e-12);
  const sim::Vec2 ball{5.0, 3.0};
  EXPECT_EQ(mdp.Classify(Make(mdp, ball + sim::Vec2{r - 1e-6, 0.0}, 0.0, {}, ball, {})),
            rl::Terminal::kSuccess);
  EXPECT_EQ(mdp.Classify(Make(mdp, ball + sim::Vec2{0.0, -(r + 1e-6)}, 0.0, {}, ball, {})),
            rl::Terminal::kNone);
}

TEST(InterceptMdpTest, FailureIsTooFarOrTheBallOffThePitch) {
  const InterceptMdp mdp(sim::Params{});
  EXPECT_EQ(mdp.Classify(Make(mdp, {-30.05, 0.0}, 0.0, {}, {0.0, 0.0}, {})),
            rl::Terminal::kFailure);
  EXPECT_EQ(mdp.Classify(Make(mdp, {-29.95, 0.0}, 0.0, {}, {0.0, 0.0}, {})), rl::Terminal::kNone);
  EXPECT_EQ(mdp.Classify(Make(mdp, {50.0, 0.0}, 0.0, {}, {52.6, 0.0}, {})), rl::Terminal::kFailure);
  EXPECT_EQ(mdp.Classify(Make(mdp, {10.0, -31.0}, 0.0, {}, {10.0, -34.1}, {})),
            rl::Terminal::kFailure);
}

TEST(InterceptMdpTest, AStepReachesSuccessAndAPlayerStandingStillTimesOut) {
  const InterceptMdp mdp(sim::Params{});
  // The ball rolls into reach of a resting player: S+ after one cycle of waiting.
  InterceptState s = Make(mdp, {2.0, 0.0}, 0.0, {}, {0.0, 0.0}, {1.5, 0.0});
  InterceptState next;
  mdp.Apply(s, sim::Command::Turn(0.0), false, 0, &next);
  EXPECT_EQ(mdp.Classify(next), rl::Terminal::kSuccess);
  EXPECT_EQ(next.t, 1);
  // A resting ball 5 m away and a player that never moves: cut at t_max, a failure.
  FixedPolicy wait(sim::Command::Turn(0.0));
  const InterceptState far = Make(mdp, {-5.0, 0.0}, 0.0, {}, {0.0, 0.0}, {});
  const MoveEpisode e = RunMoveEpisode(mdp, &wait, far, 5);
  EXPECT_FALSE(e.success);
  EXPECT_EQ(e.cycles, mdp.MaxSteps());
  EXPECT_EQ(mdp.MaxSteps(), 100);
  // Running away from it ends in S- (distance > 30 m) before t_max.
  FixedPolicy away(sim::Command::Dash(100.0));
  const InterceptState flee = Make(mdp, {-5.0, 0.0}, sim::kPi, {}, {0.0, 0.0}, {});
  const MoveEpisode f = RunMoveEpisode(mdp, &away, flee, 6);
  EXPECT_FALSE(f.success);
  EXPECT_LT(f.cycles, mdp.MaxSteps());
}

TEST(InterceptMdpTest, FeaturesAreInvariantUnderMirroringRotationAndShift) {
  const InterceptMdp mdp(sim::Params{});
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    InterceptState s = mdp.Reset(seed);
    s.ball.vel = sim::Vec2::Polar(s.ball.vel.R(), 0.3 * static_cast<double>(seed));
    double f[6], g[6], h[6];
    mdp.Features(s, f);
    InterceptState m = s;  // mirrored about the x axis
    m.player.pos.y = -m.player.pos.y;
    m.player.vel.y = -m.player.vel.y;
    m.player.body = sim::NormalizeAngle(-m.player.body);
    m.ball.pos.y = -m.ball.pos.y;
    m.ball.vel.y = -m.ball.vel.y;
    mdp.Features(m, g);
    InterceptState r = s;  // rotated by 1 rad about (3, -2) and shifted
    const sim::Vec2 c{3.0, -2.0};
    r.player.pos = (s.player.pos - c).Rotated(1.0) + sim::Vec2{7.0, 1.0};
    r.ball.pos = (s.ball.pos - c).Rotated(1.0) + sim::Vec2{7.0, 1.0};
    r.player.vel = s.player.vel.Rotated(1.0);
    r.ball.vel = s.ball.vel.Rotated(1.0);
    r.player.body = sim::NormalizeAngle(s.player.body + 1.0);
    mdp.Features(r, h);
    for (int i = 0; i < 6; ++i) {
      ASSERT_NEAR(f[i], g[i], 1e-9) << "seed " << seed << " feature " << i;
      ASSERT_NEAR(f[i], h[i], 1e-9) << "seed " << seed << " feature " << i;
    }
    ASSERT_GE(f[1], 0.0);
    ASSERT_LE(f[1], sim::kPi);
  }
  EXPECT_EQ(mdp.FeatureNames().size(), 6u);
  EXPECT_EQ(mdp.InputScales(), (std::vector<double>{0.1, 0.5, 2.0, 2.0, 0.5, 0.5}));
}

TEST(InterceptMdpTest, FeaturesDescribeTheBallFrame) {
  const InterceptMdp mdp(sim::Params{});
  // Player at (-4, 0) facing +y, moving +y; ball at the origin rolling towards +x.
  const InterceptState s = Make(mdp, {-4.0, 0.0}, sim::kPi / 2, {0.0, 0.3}, {0.0, 0.0}, {1.0, 0.0});
  double f[6];
  mdp.Features(s, f);
  EXPECT_NEAR(f[0], 4.0, 1e-12);
  EXPECT_NEAR(f[1], sim::kPi / 2, 1e-12);
  // Frame x axis from ball to player = world -x; body is +90 deg from player->ball (+x), so no
  // mirroring: world +y becomes frame -y.
  EXPECT_NEAR(f[2], 0.0, 1e-12);
  EXPECT_NEAR(f[3], -0.3, 1e-12);
  EXPECT_NEAR(f[4], -1.0, 1e-12);
  EXPECT_NEAR(f[5], 0.0, 1e-12);
}

TEST(InterceptMdpTest, ValueBoundFollowsTheAnalyticIntercept) {
  InterceptMdpSettings on;
  on.analytic_bound = true;
  InterceptMdpSettings off = on;
  off.analytic_bound = false;
  const InterceptMdp with(sim::Params{}, on), without(sim::Params{}, off);
  // A resting ball 10.935 m straight ahead of a resting player facing it: 10 m to run, about
  // 11-12 cycles of dashing (1 m/cycle at full speed after the run-up).
  const InterceptState s = Make(with, {-10.935, 0.0}, 0.0, {}, {0.0, 0.0}, {});
  const double b = with.ValueBound(s);
  EXPECT_GT(b, 0.01 * 9.0);
  EXPECT_LT(b, 0.01 * 13.0);
  EXPECT_EQ(without.ValueBound(s), 1.0);
  // Facing away costs the turn: a higher bound.
  const InterceptState t = Make(with, {-10.935, 0.0}, sim::kPi, {}, {0.0, 0.0}, {});
  EXPECT_GT(with.ValueBound(t), b);
  // Unreachable within the horizon: no bound.
  InterceptMdpSettings short_horizon = on;
  short_horizon.bound_max_cycles = 5;
  EXPECT_EQ(InterceptMdp(sim::Params{}, short_horizon).ValueBound(s), 1.0);
}

// The start sampler finishes at every corner of the parameter ranges with finite starts.
TEST(InterceptMdpTest, StartSamplerFinishesAtEveryParameterCorner) {
  const std::vector<std::string> threw = testing::SampleAtEveryCorner(
      "intercept", [](const sim::Params& p) { return InterceptMdp(p, InterceptMdpSettings{}); },
      [](const InterceptMdp& mdp, uint64_t seed) { return mdp.Reset(seed); },
      [](const InterceptState& s) { return testing::Finite(s.ball) && testing::Finite(s.player); });
  EXPECT_TRUE(threw.empty()) << threw.front();
}

}  // namespace
}  // namespace stormer::skills
