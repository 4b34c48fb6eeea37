// Tests of skills/hold_ball/hold_ball_mdp.cc and chaser.cc: the MDP conformance suite, the action
// set, the start sampler, S+ / S- by hand-built states, the chaser's target and commands, the
// chaser's reaction inside the model successor, feature mirror symmetry and the failure risk
// against Monte Carlo.
#include "skills/hold_ball/hold_ball_mdp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "librl/mdp_check.h"
#include "libsim/geometry.h"
#include "libsim/step.h"
#include "skills/hold_ball/chaser.h"
#include "tests/skills/common/sampler_corners.h"

namespace stormer::skills {
namespace {

HoldBallMdp Mdp(HoldBallMdpSettings s = {}) { return HoldBallMdp(sim::Params{}, s); }

HoldBallState Make(const HoldBallMdp& mdp, sim::Vec2 ball, sim::Vec2 ball_vel, sim::Vec2 opp,
                   double opp_body = 0.0, int t = 0) {
  HoldBallState s = mdp.Reset(1);
  s.player.pos = {0.0, 0.0};
  s.player.body = 0.0;
  s.player.body_pending = 0.0;
  s.ball.pos = ball;
  s.ball.vel = ball_vel;
  s.opponent.pos = opp;
  s.opponent.vel = {0.0, 0.0};
  s.opponent.body = opp_body;
  s.opponent.body_pending = opp_body;
  s.t = t;
  return s;
}

TEST(HoldBallMdpTest, PassesTheMdpConformanceSuite) {
  for (bool dashes : {false, true}) {
    HoldBallMdpSettings s;
    s.dashes = dashes;
    const std::vector<std::string> problems =
        rl::CheckMdp(Mdp(s), {.episodes = 4, .max_steps = 10});
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
}

TEST(HoldBallMdpTest, ActionsAreTheKickGridDashesAndExactKicks) {
  HoldBallMdpSettings grid;
  grid.exact_actions = false;
  EXPECT_EQ(Mdp(grid).NumActions(), 536);
  EXPECT_EQ(Mdp().NumActions(), 543);
  HoldBallMdpSettings s;
  s.dashes = true;
  const HoldBallMdp mdp = Mdp(s);
  EXPECT_EQ(mdp.NumActions(), 545);
  EXPECT_EQ(mdp.FirstExactAction(), 538);
  const HoldBallState st = Make(mdp, {0.5, 0.2}, {0.3, -0.1}, {-3.0, 0.0});
  EXPECT_EQ(mdp.ActionCommand(st, 499).type, sim::CommandType::kKick);
  EXPECT_EQ(mdp.ActionCommand(st, 535).type, sim::CommandType::kTurn);
  EXPECT_EQ(mdp.ActionCommand(st, 536).type, sim::CommandType::kDash);
  EXPECT_DOUBLE_EQ(mdp.ActionCommand(st, 536).left.power, 50.0);
  EXPECT_DOUBLE_EQ(mdp.ActionCommand(st, 537).left.power, 100.0);
  // The exact stop leaves the ball at rest (model); the placing kicks put it 0.6 / 0.85 m from
  // the holder on the side away from the opponent (at -x here: the ball goes to +x).
  HoldBallState next;
  mdp.Successor(st, 538, &next);
  EXPECT_LT(next.ball.vel.R(), 1e-9);
  mdp.Successor(st, 539, &next);
  EXPECT_NEAR((next.ball.pos - (st.player.pos + st.player.vel)).R(), 0.6, 1e-9);
  EXPECT_GT(next.ball.pos.x, 0.5);
  EXPECT_NEAR(next.ball.pos.y, 0.0, 1e-9);
  mdp.Successor(st, 542, &next);
  EXPECT_NEAR((next.ball.pos - st.player.pos).R(), 0.85, 1e-9);
}

TEST(HoldBallMdpTest, StartStatesMatchTheSampler) {
  const HoldBallMdp mdp = Mdp();
  const sim::Params p;
  const double touch = p.player_size + p.ball_size;
  for (uint64_t seed = 1; seed <= 2000; ++seed) {
    const HoldBallState s = mdp.Reset(seed);
    const double r = ((s.ball.pos - s.player.pos).R() - touch) / p.kickable_margin;
    ASSERT_GE(r, 0.1 - 1e-12);
    ASSERT_LE(r, 0.9 + 1e-12);
    const double d = (s.opponent.pos - s.player.pos).R();
    ASSERT_GE(d, 2.0 - 1e-12);
    ASSERT_LE(d, 5.0 + 1e-12);
    ASSERT_GT((s.ball.pos - s.opponent.pos).R(), mdp.KickableRadius(s.opponent) + 0.2);
    ASSERT_EQ(s.ball.vel.R2(), 0.0);
    ASSERT_EQ(s.player.vel.R2(), 0.0);
    ASSERT_EQ(s.opponent.vel.R2(), 0.0);
    ASSERT_EQ(s.terminal, rl::Terminal::kNone);
    ASSERT_EQ(s.t, 0);
  }
  const HoldBallState a = mdp.Reset(5), b = mdp.Reset(5), c = mdp.Reset(6);
  EXPECT_EQ(a.opponent.pos, b.opponent.pos);
  EXPECT_NE(a.opponent.pos, c.opponent.pos);
}

TEST(HoldBallMdpTest, SuccessAndFailureByHand) {
  const HoldBallMdp mdp = Mdp();
  const sim::Command turn = sim::Command::Turn(0.0);
  HoldBallState next;
  // Safe: ball at rest close by, opponent far.
  mdp.Apply(Make(mdp, {0.5, 0.0}, {0, 0}, {4.0, 0.0}), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kNone);
  EXPECT_EQ(next.t, 1);
  // The same one cycle before t_max: S+.
  mdp.Apply(Make(mdp, {0.5, 0.0}, {0, 0}, {4.0, 0.0}, 0.0, 29), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kSuccess);
  // The ball rolls out of the holder's area: S-.
  mdp.Apply(Make(mdp, {1.0, 0.0}, {0.5, 0.0}, {-4.0, 0.0}), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kFailure);
  // The ball comes within the opponent's kickable radius: S-, even at t_max.
  mdp.Apply(Make(mdp, {0.9, 0.0}, {0, 0}, {1.9, 0.0}, sim::kPi, 29), turn, false, 0, &next);
  EXPECT_EQ(next.terminal, rl::Terminal::kFailure);
}

TEST(ChaserTest, TargetsAndCommands) {
  const sim::Params p;
  const HoldBallMdp mdp = Mdp();
  HoldBallState s = Make(mdp, {0.5, 0.0}, {0, 0}, {5.0, 0.0}, 0.0);
  // A resting ball: the target is the ball; facing away it turns (by the full error), facing
  // it, it dashes 100.
  EXPECT_EQ(ChaserTarget(p, s.opponent, s.ball), s.ball.pos);
  sim::Command c = ChaserCommand(p, s.opponent, s.ball);
  EXPECT_EQ(c.type, sim::CommandType::kTurn);
  EXPECT_NEAR(std::fabs(c.dir), 180.0, 1e-9);
  s.opponent.body = sim::kPi - sim::Deg2Rad(5.0);
  c = ChaserCommand(p, s.opponent, s.ball);
  EXPECT_EQ(c.type, sim::CommandType::kDash);
  EXPECT_DOUBLE_EQ(c.left.power, 100.0);
  // A ball rolling away along +y: the target lies ahead on its path.
  s.ball.vel = {0.0, 1.5};
  const sim::Vec2 target = ChaserTarget(p, s.opponent, s.ball);
  EXPECT_NEAR(target.x, 0.5, 1e-12);
  EXPECT_GT(target.y, 3.0);
  // A moving chaser turns with the inertia compensated.
  s.ball.vel = {0.0, 0.0};
  s.opponent.body = sim::kPi / 2;
  s.opponent.vel = {0.0, 0.5};
  c = ChaserCommand(p, s.opponent, s.ball);
  EXPECT_EQ(c.type, sim::CommandType::kTurn);
  const double err =
      sim::Rad2Deg(sim::NormalizeAngle((s.ball.pos - s.opponent.pos).Th() - s.opponent.body));
  EXPECT_NEAR(c.dir, std::clamp(err * (1.0 + 5.0 * 0.5), -180.0, 180.0), 1e-9);
}

TEST(HoldBallMdpTest, ModelSuccessorHoldsTheChasersReaction) {
  const sim::Params p;
  const HoldBallMdp mdp = Mdp();
  const HoldBallState s = mdp.Reset(9);
  HoldBallState next;
  mdp.Successor(s, 300, &next);
  sim::WorldState w = mdp.ToWorld(s);
  const sim::Command commands[2] = {mdp.ActionCommand(s, 300),
                                    ChaserCommand(p, s.opponent, s.ball)};
  sim::Step(p, &w, std::span<const sim::Command>(commands, 2), {.noise = false, .referee = false});
  EXPECT_EQ(next.opponent.pos, w.players[1].pos);
  EXPECT_EQ(next.opponent.body, w.players[1].body);
  EXPECT_EQ(next.ball.pos, w.ball.pos);
}

TEST(HoldBallMdpTest, MirroredStatesHaveTheSameFeatures) {
  const HoldBallMdp mdp = Mdp();
  ASSERT_EQ(mdp.NumFeatures(), 11);
  rl::Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    HoldBallState s = Make(mdp, {rng.Uniform(-1, 1), rng.Uniform(-1, 1)},
                           {rng.Uniform(-1, 1), rng.Uniform(-1, 1)},
                           {rng.Uniform(-5, 5), rng.Uniform(-5, 5)}, 0.0, i % 30);
    s.player.body = rng.Uniform(-3, 3);
    s.opponent.vel = {rng.Uniform(-1, 1), rng.Uniform(-1, 1)};
    s.opponent.body = rng.Uniform(-3, 3);
    HoldBallState m = s;
    m.player.body = -s.player.body;
    m.ball.pos.y = -s.ball.pos.y;
    m.ball.vel.y = -s.ball.vel.y;
    m.opponent.pos.y = -s.opponent.pos.y;
    m.opponent.vel.y = -s.opponent.vel.y;
    m.opponent.body = -s.opponent.body;
    double f[11], g[11];
    mdp.Features(s, f);
    mdp.Features(m, g);
    for (int k = 0; k < 11; ++k) EXPECT_NEAR(f[k], g[k], 1e-12) << k;
    EXPECT_GE(f[5], 0.0);
    EXPECT_NEAR(f[8], (30.0 - i % 30) / 30.0, 1e-12);
  }
  EXPECT_EQ(mdp.FeatureNames().size(), 11u);
  EXPECT_EQ(mdp.InputScales().size(), 11u);
  HoldBallMdpSettings nine;
  nine.opponent_body = false;
  EXPECT_EQ(Mdp(nine).NumFeatures(), 9);
  EXPECT_EQ(Mdp(nine).FeatureNames().size(), 9u);
}

TEST(HoldBallMdpTest, FailureRiskMatchesMonteCarlo) {
  const HoldBallMdp mdp = Mdp();
  // A hard kick that leaves the ball near the edge of the holder's area.
  const HoldBallState s = Make(mdp, {0.55, 0.0}, {0, 0}, {-4.0, 0.0}, 0.0);
  const sim::Command kick = sim::Command::Kick(20.0, 0.0);
  HoldBallState model;
  mdp.Apply(s, kick, false, 0, &model);
  ASSERT_EQ(model.terminal, rl::Terminal::kNone);
  int fails = 0;
  const int n = 4000;
  rl::Rng rng(3);
  for (int i = 0; i < n; ++i) {
    HoldBallState out;
    mdp.Apply(s, kick, true, rng.NextU64(), &out);
    fails += out.terminal == rl::Terminal::kFailure ? 1 : 0;
  }
  EXPECT_GT(fails, 0);
  EXPECT_NEAR(mdp.FailureRisk(model), static_cast<double>(fails) / n, 0.08);
  // The same kick on the last cycle: the model says S+ (t_max survived), priced at P(S-).
  HoldBallState last = s;
  last.t = 29;
  mdp.Apply(last, kick, false, 0, &model);
  ASSERT_EQ(model.terminal, rl::Terminal::kSuccess);
  EXPECT_EQ(mdp.FailureRisk(model), 0.0);
  EXPECT_NEAR(mdp.TerminalCost(model), static_cast<double>(fails) / n, 0.08);
  // A ball at rest well inside: no risk.
  mdp.Apply(Make(mdp, {0.5, 0.0}, {0, 0}, {4.0, 0.0}), sim::Command::Turn(0.0), false, 0, &model);
  EXPECT_EQ(mdp.FailureRisk(model), 0.0);
}

// The start sampler finishes at every corner of the parameter ranges. It could give up only
// where the opponent's reach (player_size + ball_size + kickable_margin) covered the holder's
// whole kickable ring from 2-5 m away, which not even the largest sizes and margin do.
TEST(HoldBallMdpTest, StartSamplerFinishesAtEveryParameterCorner) {
  const std::vector<std::string> threw = testing::SampleAtEveryCorner(
      "hold-ball", [](const sim::Params& p) { return HoldBallMdp(p, HoldBallMdpSettings{}); },
      [](const HoldBallMdp& mdp, uint64_t seed) { return mdp.Reset(seed); },
      [](const HoldBallState& s) {
        return testing::Finite(s.ball) && testing::Finite(s.player) && testing::Finite(s.opponent);
      });
  EXPECT_TRUE(threw.empty()) << threw.front();
}

// Settings under which the opponent reaches every ball the holder could have (a clearance
// beyond any distance the start ranges give) end the sampler with its one-line error instead
// of an endless loop.
TEST(HoldBallMdpTest, StartSamplerGivesUpWhenTheOpponentReachesEveryBall) {
  HoldBallMdpSettings settings;
  settings.start_opp_clearance = 20.0;
  const HoldBallMdp mdp(sim::Params{}, settings);
  try {
    mdp.Reset(1);
    ADD_FAILURE() << "no StartStateError";
  } catch (const StartStateError& e) {
    EXPECT_EQ(std::string(e.what()),
              "hold-ball start sampler: no start state in 100000 draws (the ball within [0.1, "
              "0.9] x kickable_margin = 0.7 m of the holder's touching distance 0.385 m must "
              "lie farther than the opponent's kickable radius 1.085 m + start_opp_clearance "
              "20 m from an opponent 2 to 5 m away)");
  }
}

}  // namespace
}  // namespace stormer::skills
