// Tests of skills/go_to_position/go_to_position_mdp.cc: the MDP conformance suite, the command
// grid, the start sampler, S+ / S- (collisions) / timeout, features and their mirror symmetry,
// the collision risk of model successors.
#include "skills/go_to_position/go_to_position_mdp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "librl/mdp_check.h"
#include "libsim/geometry.h"
#include "skills/common/move_eval.h"
#include "tests/skills/common/sampler_corners.h"

namespace stormer::skills {
namespace {

GoToPositionState Make(const GoToPositionMdp& mdp, sim::Vec2 pos, double body, sim::Vec2 vel,
                       sim::Vec2 target, bool opponent = false, sim::Vec2 opp = {}) {
  GoToPositionState s = mdp.Reset(2);
  s.player.pos = pos;
  s.player.body = body;
  s.player.body_pending = body;
  s.player.vel = vel;
  s.target = target;
  s.has_opponent = opponent;
  s.opponent.pos = opp;
  s.opponent.vel = {};
  s.collided = false;
  s.failure_risk = 0.0;
  s.t = 0;
  return s;
}

class FixedPolicy : public MovePolicy<GoToPositionState> {
 public:
  explicit FixedPolicy(sim::Command c) : c_(c) {}
  sim::Command Act(const GoToPositionState&) override { return c_; }
  std::unique_ptr<MovePolicy<GoToPositionState>> Clone() const override {
    return std::make_unique<FixedPolicy>(c_);
  }
  std::string Name() const override { return "fixed"; }

 private:
  sim::Command c_;
};

TEST(GoToPositionMdpTest, PassesTheMdpConformanceSuite) {
  const GoToPositionMdp mdp(sim::Params{});
  const std::vector<std::string> problems = rl::CheckMdp(mdp, {.episodes = 12});
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(GoToPositionMdpTest, CommandGridIs73TurnsAnd4Dashes) {
  const GoToPositionMdp mdp(sim::Params{});
  EXPECT_EQ(mdp.NumActions(), 77);
  EXPECT_DOUBLE_EQ(GoToPositionActionCommand(0).dir, -179.99);
  EXPECT_DOUBLE_EQ(GoToPositionActionCommand(72).dir, 179.99);
  EXPECT_DOUBLE_EQ(GoToPositionActionCommand(37).dir, 5.0);
  EXPECT_EQ(GoToPositionActionCommand(76).type, sim::CommandType::kDash);
  EXPECT_DOUBLE_EQ(GoToPositionActionCommand(76).left.power, 100.0);
  EXPECT_DOUBLE_EQ(GoToPositionActionCommand(73).left.power, 40.0);
}

TEST(GoToPositionMdpTest, StartStatesFollowTheSampler) {
  const GoToPositionMdp mdp(sim::Params{});
  const GoToPositionMdpSettings& c = mdp.settings();
  int with = 0;
  for (uint64_t seed = 1; seed <= 4000; ++seed) {
    const GoToPositionState s = mdp.Reset(seed);
    ASSERT_EQ(s.player.pos, (sim::Vec2{0.0, 0.0}));
    ASSERT_EQ(s.target.y, 0.0);
    ASSERT_GT(s.target.x, c.tolerance);
    ASSERT_LE(s.target.x, c.start_max_distance);
    ASSERT_LE(s.player.vel.R(), c.start_speed_max + 1e-12);
    ASSERT_EQ(mdp.Classify(s), rl::Terminal::kNone);
    if (!s.has_opponent) continue;
    ++with;
    const double f = s.opponent.pos.x / s.target.x;
    ASSERT_GE(f, c.obstacle_min_fraction - 1e-12);
    ASSERT_LE(f, c.obstacle_max_fraction + 1e-12);
    ASSERT_LE(std::fabs(s.opponent.pos.y), c.obstacle_max_offset);
    ASSERT_GE(s.opponent.pos.R(), c.obstacle_min_distance);
    ASSERT_EQ(s.opponent.vel.R2(), 0.0);
  }
  EXPECT_NEAR(with / 4000.0, 0.5, 0.04);  // a few short targets leave no room for one
  const GoToPositionState a = mdp.Reset(9), b = mdp.Reset(9);
  EXPECT_EQ(a.target, b.target);
  EXPECT_EQ(a.opponent.pos, b.opponent.pos);
}

TEST(GoToPositionMdpTest, SuccessFailureAndTimeout) {
  const GoToPositionMdp mdp(sim::Params{});
  EXPECT_EQ(mdp.Classify(Make(mdp, {0.0, 0.0}, 0.0, {}, {0.999, 0.0})), rl::Terminal::kSuccess);
  EXPECT_EQ(mdp.Classify(Make(mdp, {0.0, 0.0}, 0.0, {}, {1.001, 0.0})), rl::Terminal::kNone);
  EXPECT_EQ(mdp.Classify(Make(mdp, {0.0, 0.0}, 0.0, {}, {5.0, 0.0}, true, {0.29, 0.0})),
            rl::Terminal::kFailure);
  // Dashing straight into an opponent 1 m ahead: libsim's collision, S-.
  FixedPolicy dash(sim::Command::Dash(100.0));
  const MoveEpisode hit =
      RunMoveEpisode(mdp, &dash, Make(mdp, {0.0, 0.0}, 0.0, {}, {5.0, 0.0}, true, {1.2, 0.0}), 3);
  EXPECT_FALSE(hit.success);
  EXPECT_LE(hit.cycles, 3);
  // The same run without the opponent reaches the target.
  const MoveEpisode run = RunMoveEpisode(mdp, &dash, Make(mdp, {0.0, 0.0}, 0.0, {}, {5.0, 0.0}), 3);
  EXPECT_TRUE(run.success);
  // Standing still times out after t_max = 50.
  FixedPolicy wait(sim::Command::Turn(0.0));
  const MoveEpisode idle =
      RunMoveEpisode(mdp, &wait, Make(mdp, {0.0, 0.0}, 0.0, {}, {5.0, 0.0}), 4);
  EXPECT_FALSE(idle.success);
  EXPECT_EQ(idle.cycles, 50);
}

TEST(GoToPositionMdpTest, FeaturesAreMirrorSymmetricAndEncodeTheObstacle) {
  const GoToPositionMdp mdp(sim::Params{});
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    GoToPositionState s = mdp.Reset(seed);
    s.target = sim::Vec2::Polar(s.target.R(), 0.7 * static_cast<double>(seed));
    if (s.has_opponent) s.opponent.pos = s.opponent.pos.Rotated(0.7 * static_cast<double>(seed));
    GoToPositionState m = s;
    m.player.vel.y = -m.player.vel.y;
    m.player.body = sim::NormalizeAngle(-m.player.body);
    m.target.y = -m.target.y;
    m.opponent.pos.y = -m.opponent.pos.y;
    double f[8], g[8];
    mdp.Features(s, f);
    mdp.Features(m, g);
    for (int i = 0; i < 8; ++i) ASSERT_NEAR(f[i], g[i], 1e-9) << seed << " " << i;
    ASSERT_LE(f[0], 5.0);
    ASSERT_GE(f[1], 0.0);
  }
  double f[8];
  mdp.Features(Make(mdp, {0.0, 0.0}, 0.0, {}, {7.0, 0.0}), f);
  EXPECT_DOUBLE_EQ(f[0], 5.0);  // clamped
  EXPECT_DOUBLE_EQ(f[4], 3.0);
  EXPECT_DOUBLE_EQ(f[5], 3.0);
  EXPECT_DOUBLE_EQ(f[6], 0.0);
  EXPECT_DOUBLE_EQ(f[7], sim::kPi / 2);
  // Body facing the target (angle 0, no mirroring), opponent 2 m ahead, 0.5 m left.
  mdp.Features(Make(mdp, {0.0, 0.0}, 0.0, {}, {4.0, 0.0}, true, {2.0, 0.5}), f);
  EXPECT_NEAR(f[4], std::hypot(2.0, 0.5), 1e-12);
  EXPECT_NEAR(f[5], 0.5, 1e-12);
  EXPECT_NEAR(f[7], std::atan2(0.5, 2.0), 1e-12);
  // An opponent 2.5 m beside the segment is no obstacle.
  mdp.Features(Make(mdp, {0.0, 0.0}, 0.0, {}, {4.0, 0.0}, true, {2.0, 2.5}), f);
  EXPECT_DOUBLE_EQ(f[4], 3.0);
  EXPECT_EQ(mdp.InputScales().size(), 8u);
  EXPECT_EQ(mdp.FeatureNames().size(), 8u);
}

TEST(GoToPositionMdpTest, ModelSuccessorsPriceTheCollisionRisk) {
  const GoToPositionMdp mdp(sim::Params{});
  GoToPositionState next;
  // Running fast at an opponent 1.5 m ahead: after one dash the next cycle's collision cannot
  // be avoided (risk 1) or at least the model successor is close to it.
  const GoToPositionState close =
      Make(mdp, {0.0, 0.0}, 0.0, {0.4, 0.0}, {6.0, 0.0}, true, {1.9, 0.0});
  mdp.Successor(close, 76, &next);
  ASSERT_EQ(mdp.Classify(next), rl::Terminal::kNone);
  EXPECT_EQ(mdp.FailureRisk(next), 1.0);
  // Far from the opponent: no risk.
  const GoToPositionState far =
      Make(mdp, {0.0, 0.0}, 0.0, {0.4, 0.0}, {6.0, 0.0}, true, {5.0, 3.0});
  mdp.Successor(far, 76, &next);
  EXPECT_EQ(mdp.FailureRisk(next), 0.0);
  // Noisy steps never carry a risk.
  rl::Rng rng(1);
  mdp.Step(close, 76, &rng, &next);
  EXPECT_EQ(next.failure_risk, 0.0);
}

// The start sampler finishes at every corner of the parameter ranges (its draws do not depend
// on the parameters).
TEST(GoToPositionMdpTest, StartSamplerFinishesAtEveryParameterCorner) {
  const std::vector<std::string> threw = testing::SampleAtEveryCorner(
      "go-to-position", [](const sim::Params& p) { return GoToPositionMdp(p); },
      [](const GoToPositionMdp& mdp, uint64_t seed) { return mdp.Reset(seed); },
      [](const GoToPositionState& s) {
        return testing::Finite(s.player) && testing::Finite(s.opponent) &&
               testing::Finite(s.target);
      });
  EXPECT_TRUE(threw.empty()) << threw.front();
}

// Settings that leave no target distance beyond the tolerance end the sampler with its one-line
// error instead of an endless loop.
TEST(GoToPositionMdpTest, StartSamplerGivesUpWhenNoTargetIsFartherThanTheTolerance) {
  GoToPositionMdpSettings s;
  s.tolerance = s.start_max_distance;
  const GoToPositionMdp mdp(sim::Params{}, s);
  try {
    mdp.Reset(1);
    ADD_FAILURE() << "no StartStateError";
  } catch (const StartStateError& e) {
    EXPECT_EQ(std::string(e.what()),
              "go-to-position start sampler: no target distance in 100000 draws (U[0, "
              "start_max_distance = 8] m must exceed tolerance = 8 m)");
  }
}

}  // namespace
}  // namespace stormer::skills
