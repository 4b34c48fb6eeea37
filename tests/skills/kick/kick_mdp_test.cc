// Tests of skills/kick/kick_mdp.cc: the MDP conformance suite, the action grid, the start
// sampler, S+ / S-, features and their mirror symmetry, the exact final kick and the kick-noise
// success probability (against Monte Carlo on the real noisy step).
#include "skills/kick/kick_mdp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "librl/mdp_check.h"
#include "tests/skills/common/sampler_corners.h"

namespace stormer::skills {
namespace {

KickMdp Mdp(double speed, KickEncoding enc = KickEncoding::kK5, sim::Params p = {}) {
  KickMdpSettings s;
  s.target_speed = speed;
  s.encoding = enc;
  return KickMdp(p, s);
}

// The fraction of n noisy applications of c from s that end classified `outcome`.
double NoisyRate(const KickMdp& mdp, const KickState& s, const sim::Command& c,
                 rl::Terminal outcome, int n, uint64_t seed) {
  int hits = 0;
  rl::Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    KickState out;
    mdp.Apply(s, c, true, rng.NextU64(), &out);
    hits += out.terminal == outcome ? 1 : 0;
  }
  return static_cast<double>(hits) / n;
}

TEST(KickMdpTest, PassesTheMdpConformanceSuite) {
  for (KickEncoding enc : {KickEncoding::kK5, KickEncoding::kK4}) {
    const KickMdp mdp = Mdp(2.5, enc);
    const std::vector<std::string> problems = rl::CheckMdp(mdp, {.episodes = 10});
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
}

TEST(KickMdpTest, ActionGridIsThePapers536PlusTheExactKick) {
  const KickMdp mdp = Mdp(2.5);
  EXPECT_EQ(mdp.NumActions(), 537);
  sim::Command c = KickActionCommand(0);
  EXPECT_EQ(c.type, sim::CommandType::kKick);
  EXPECT_DOUBLE_EQ(c.power, 20.0);
  EXPECT_DOUBLE_EQ(c.dir, -180.0);
  c = KickActionCommand(499);
  EXPECT_DOUBLE_EQ(c.power, 100.0);
  EXPECT_NEAR(c.dir, -180.0 + 3.6 * 99, 1e-12);
  c = KickActionCommand(500);
  EXPECT_EQ(c.type, sim::CommandType::kTurn);
  EXPECT_DOUBLE_EQ(c.dir, -180.0);
  EXPECT_DOUBLE_EQ(KickActionCommand(535).dir, 170.0);
  KickMdpSettings grid_only;
  grid_only.exact_final_kick = false;
  EXPECT_EQ(KickMdp(sim::Params{}, grid_only).NumActions(), 536);
}

TEST(KickMdpTest, StartStatesAreInTheKickableRingAndDeterministic) {
  const KickMdp mdp = Mdp(2.0);
  double sum_cos = 0.0;
  for (uint64_t seed = 1; seed <= 2000; ++seed) {
    const KickState s = mdp.Reset(seed);
    const double r = mdp.RelativeDistance(s);
    ASSERT_GE(r, 0.1);
    ASSERT_LE(r, 1.0);
    ASSERT_LE(s.ball.vel.R(), 0.6 + 1e-12);
    KickState next = s;
    next.ball.pos = s.ball.pos + s.ball.vel;
    ASSERT_GE(mdp.RelativeDistance(next), 0.1);
    ASSERT_LE(mdp.RelativeDistance(next), 1.0);
    ASSERT_EQ(s.player.vel.R2(), 0.0);
    ASSERT_EQ(s.terminal, rl::Terminal::kNone);
    sum_cos += std::cos(s.player.body);
  }
  EXPECT_LT(std::fabs(sum_cos / 2000), 0.1);  // body angle roughly uniform
  const KickState a = mdp.Reset(77), b = mdp.Reset(77), c = mdp.Reset(78);
  EXPECT_EQ(a.ball.pos, b.ball.pos);
  EXPECT_NE(a.ball.pos, c.ball.pos);
}

// The player at the origin facing +x, the ball 0.5 m ahead at rest.
KickState Ahead(const KickMdp& mdp) {
  KickState s = mdp.Reset(1);
  s.player.pos = {0, 0};
  s.player.vel = {0, 0};
  s.player.body = 0.0;
  s.player.body_pending = 0.0;
  s.ball.pos = {0.5, 0};
  s.ball.vel = {0, 0};
  return s;
}

TEST(KickMdpTest, SuccessNeedsSpeedAngleAndAClearPath) {
  const KickMdp mdp = Mdp(2.5);
  const KickState s = Ahead(mdp);
  EXPECT_TRUE(mdp.IsSuccess(s, {2.5, 0.0}));
  EXPECT_TRUE(mdp.IsSuccess(s, {2.59, 0.0}));
  EXPECT_FALSE(mdp.IsSuccess(s, {2.65, 0.0}));
  EXPECT_FALSE(mdp.IsSuccess(s, sim::Vec2::Polar(2.5, sim::Deg2Rad(6))));
  EXPECT_TRUE(mdp.IsSuccess(s, sim::Vec2::Polar(2.5, sim::Deg2Rad(4.9))));
  // A slow ball kicked forward from behind the player ends next to his body: not clear. (A fast
  // one jumps past him within the cycle; only the positions of the next 3 cycles are checked.)
  const KickMdp slow = Mdp(0.5);
  KickState behind = Ahead(slow);
  behind.ball.pos = {-0.6, 0.0};
  EXPECT_FALSE(slow.IsSuccess(behind, {0.5, 0.0}));
  behind.ball.pos = {-0.6, 1.0};
  EXPECT_TRUE(slow.IsSuccess(behind, {0.5, 0.0}));
}

// IsSuccess decides the angle by a tangent test where it is certain and by atan2 only near
// the tolerance: the answers are those of the plain atan2 test, at the boundary itself too
// (directions a few ulps either side of 5 degrees), in every quadrant and for other
// tolerances.
TEST(KickMdpTest, SuccessAngleTestEqualsTheAtan2Test) {
  for (const double tol : {5.0, 0.5, 30.0, 85.0}) {
    KickMdpSettings set;
    set.target_speed = 2.5;
    set.angle_tolerance_deg = tol;
    const KickMdp mdp(sim::Params{}, set);
    KickState s = Ahead(mdp);
    s.player.pos = {-5.0, 0.0};  // far behind the ball: every forward path is clear
    rl::Rng rng(17, static_cast<uint64_t>(tol * 10));
    int checked = 0;
    for (int i = 0; i < 200000; ++i) {
      double angle = sim::Deg2Rad(tol);
      if (i % 4 == 0) {
        angle = rng.Uniform(-sim::kPi, sim::kPi);
      } else {
        for (int k = static_cast<int>(rng.Uniform() * 8); k > 0; --k) {
          angle = std::nextafter(angle, i % 4 == 1 ? 0.0 : 4.0);
        }
        angle *= i % 8 < 4 ? 1.0 : -1.0;
      }
      const sim::Vec2 u = sim::Vec2::Polar(rng.Uniform(2.41, 2.59), angle);
      const bool reference = std::fabs(u.R() - 2.5) <= set.speed_tolerance &&
                             !(std::fabs(u.Th()) > sim::Deg2Rad(tol)) && (u.x > 0.0 || tol >= 90.0);
      if (u.x <= 0.0) continue;  // backwards: the clear-path test also decides
      ASSERT_EQ(mdp.IsSuccess(s, u), reference) << "tol " << tol << " angle " << angle;
      ++checked;
    }
    EXPECT_GT(checked, 100000);
  }
}

TEST(KickMdpTest, SuccessSpeedTestEqualsTheSquareRootTest) {
  // Target speeds and tolerances: the default, a narrow and an empty window, a window reaching
  // below 0, and a speed set after construction (set_target_speed recomputes the thresholds).
  struct Case {
    double target, tol, later_target;
  };
  for (const Case c : {Case{2.5, 0.1, -1.0}, Case{1.0, 1e-6, -1.0}, Case{2.0, 0.0, -1.0},
                       Case{0.05, 0.1, -1.0}, Case{2.5, 0.1, 1.3}}) {
    KickMdpSettings set;
    set.target_speed = c.target;
    set.speed_tolerance = c.tol;
    KickMdp mdp(sim::Params{}, set);
    if (c.later_target > 0.0) mdp.set_target_speed(c.later_target);
    const double target = c.later_target > 0.0 ? c.later_target : c.target;
    KickState s = Ahead(mdp);
    s.player.pos = {-5.0, 0.0};  // far behind the ball: every forward path is clear
    rl::Rng rng(23, static_cast<uint64_t>(target * 1000 + c.tol * 1e7));
    int inside = 0, outside = 0;
    for (int i = 0; i < 200000; ++i) {
      // Speeds a few ulps around either edge of the window (and anywhere, a quarter of them).
      double speed = i % 2 == 0 ? target - c.tol : target + c.tol;
      if (i % 4 == 3) {
        speed = rng.Uniform(0.0, 2.0 * (target + c.tol));
      } else {
        for (int k = static_cast<int>(rng.Uniform() * 8); k > 0; --k) {
          speed = std::nextafter(speed, i % 8 < 4 ? 0.0 : 10.0);
        }
      }
      const sim::Vec2 u = sim::Vec2::Polar(speed, rng.Uniform(-0.05, 0.05));
      if (!(u.x > 0.0)) continue;
      const bool reference = std::fabs(u.R() - target) <= c.tol;
      ASSERT_EQ(mdp.IsSuccess(s, u), reference)
          << "target " << target << " tol " << c.tol << " u " << u.x << "," << u.y;
      (reference ? inside : outside)++;
    }
    EXPECT_GT(outside, 1000);
    if (c.tol > 0.0) {
      EXPECT_GT(inside, 1000);
    }
  }
}

TEST(KickMdpTest, TransitionsClassifyLostBallAndSuccess) {
  const KickMdp mdp = Mdp(2.5);
  const KickState s = Ahead(mdp);
  KickState out;
  // Kick 100 straight ahead from 0.5 m: u = 2.589 (PHYSICS.md §14.1), within 0.1 of 2.5.
  mdp.Apply(s, sim::Command::Kick(100, 0), false, 0, &out);
  EXPECT_TRUE(out.kicked);
  EXPECT_NEAR(out.u.x, 2.5891071, 1e-6);
  EXPECT_EQ(out.terminal, rl::Terminal::kSuccess);
  // The same kick at power 60 leaves the ball too slow and out of reach: failure.
  mdp.Apply(s, sim::Command::Kick(60, 0), false, 0, &out);
  EXPECT_EQ(out.terminal, rl::Terminal::kFailure);
  // A turn keeps the resting ball: not terminal, time advances.
  mdp.Apply(s, sim::Command::Turn(30), false, 0, &out);
  EXPECT_EQ(out.terminal, rl::Terminal::kNone);
  EXPECT_EQ(out.t, 1);
  EXPECT_FALSE(out.kicked);
}

TEST(KickMdpTest, FeaturesAreMirrorSymmetric) {
  for (KickEncoding enc : {KickEncoding::kK5, KickEncoding::kK4}) {
    const KickMdp mdp = Mdp(2.0, enc);
    for (uint64_t seed = 1; seed <= 200; ++seed) {
      const KickState s = mdp.Reset(seed);
      KickState m = s;  // mirror in y (the target +x is its own mirror image)
      m.ball.pos.y = -s.ball.pos.y;
      m.ball.vel.y = -s.ball.vel.y;
      m.player.body = -s.player.body;
      double f[5], g[5];
      mdp.Features(s, f);
      mdp.Features(m, g);
      for (int i = 0; i < mdp.NumFeatures(); ++i) ASSERT_NEAR(f[i], g[i], 1e-12) << i;
      ASSERT_EQ(mdp.NetIndex(s), mdp.NetIndex(m));
      ASSERT_GE(mdp.NetIndex(s), 0);
      ASSERT_LT(mdp.NetIndex(s), mdp.NumNets());
    }
  }
}

TEST(KickMdpTest, ExactFinalKickHitsTheTargetVelocity) {
  const KickMdp mdp = Mdp(1.5);
  int found = 0;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    const KickState s = mdp.Reset(seed);
    const auto exact = mdp.ExactFinalKick(s);
    if (!exact || exact->second > 100.0) continue;
    ++found;
    KickState out;
    mdp.Apply(s, exact->first, false, 0, &out);
    ASSERT_NEAR(out.u.x, 1.5, 1e-9);
    ASSERT_NEAR(out.u.y, 0.0, 1e-9);
  }
  EXPECT_GT(found, 100);
}

TEST(KickMdpTest, SuccessProbabilityMatchesMonteCarloOnTheNoisyStep) {
  const KickMdp mdp = Mdp(2.5);
  int checked = 0;
  for (uint64_t seed = 1; seed < 5000 && checked < 6; ++seed) {
    const KickState s = mdp.Reset(seed);
    // A grid kick close to the target: the probability is between 0 and 1.
    for (int a = 0; a < kKickNumKicks; ++a) {
      KickState model;
      mdp.Successor(s, a, &model);
      if (model.terminal != rl::Terminal::kSuccess) continue;
      const sim::Command c = KickActionCommand(a);
      const double p = mdp.KickSuccessProbability(s, c);
      if (p < 0.2 || p > 0.8) continue;
      const int n = 4000;
      const double mc = NoisyRate(mdp, s, c, rl::Terminal::kSuccess, n, seed);
      // Quadrature error plus 4 standard errors of the Monte Carlo estimate.
      EXPECT_NEAR(p, mc, 0.05 + 4 * std::sqrt(0.25 / n)) << "seed " << seed << " action " << a;
      EXPECT_NEAR(model.success_cost, 1.0 - p, 1e-12);
      ++checked;
      break;
    }
  }
  EXPECT_EQ(checked, 6);
}

TEST(KickMdpTest, FailureRiskMatchesMonteCarloOnTheNoisyStep) {
  const KickMdp mdp = Mdp(2.5);
  int checked = 0, zero_checked = 0;
  for (uint64_t seed = 1; seed < 5000 && checked < 8; ++seed) {
    const KickState s = mdp.Reset(seed);
    for (int a = 0; a < kKickNumActions; a += 7) {
      KickState model;
      mdp.Successor(s, a, &model);
      if (model.terminal != rl::Terminal::kNone) continue;
      const double risk = mdp.FailureRisk(model);
      const bool boundary = risk > 0.2 && risk < 0.8;
      if (!boundary && !(risk == 0.0 && zero_checked < 8)) continue;
      const sim::Command c = KickActionCommand(a);
      const int n = 4000;
      const double mc = NoisyRate(mdp, s, c, rl::Terminal::kFailure, n, seed);
      if (risk == 0.0) {
        // No quadrature point fails: the true risk is at most the tail the 64 points miss.
        EXPECT_LE(mc, 0.02) << "seed " << seed << " action " << a;
        ++zero_checked;
        continue;
      }
      // Quadrature error (64 points) plus 4 standard errors of the Monte Carlo estimate.
      EXPECT_NEAR(risk, mc, 0.06 + 4 * std::sqrt(0.25 / n)) << "seed " << seed << " action " << a;
      ++checked;
      break;
    }
  }
  EXPECT_EQ(checked, 8);
  EXPECT_EQ(zero_checked, 8);
  // Noisy transitions and terminal model successors carry no risk; switching it off zeroes it.
  KickMdpSettings off;
  off.failure_risk = false;
  const KickMdp plain(sim::Params{}, off);
  for (uint64_t seed = 1; seed < 50; ++seed) {
    KickState out;
    plain.Successor(plain.Reset(seed), 3, &out);
    EXPECT_EQ(plain.FailureRisk(out), 0.0);
    rl::Rng rng(seed);
    mdp.Step(mdp.Reset(seed), 3, &rng, &out);
    EXPECT_EQ(mdp.FailureRisk(out), 0.0);
  }
}

TEST(KickMdpTest, WithoutKickNoiseSuccessIsCertain) {
  sim::Params p;
  p.kick_rand = 0.0;
  const KickMdp mdp = Mdp(2.5, KickEncoding::kK5, p);
  KickState out;
  mdp.Apply(Ahead(mdp), sim::Command::Kick(100, 0), false, 0, &out);
  EXPECT_EQ(out.terminal, rl::Terminal::kSuccess);
  EXPECT_EQ(mdp.TerminalCost(out), 0.0);
}

TEST(KickMdpTest, SpeedClasses) {
  EXPECT_EQ(KickSpeedClass(0.5), 0);
  EXPECT_EQ(KickSpeedClass(1.0), 0);
  EXPECT_EQ(KickSpeedClass(1.01), 1);
  EXPECT_EQ(KickSpeedClass(2.5), 2);
  EXPECT_EQ(KickSpeedClass(2.9), 3);
  EXPECT_EQ(KickSpeedClass(5.0), 3);
  EXPECT_EQ(KickTaskName(2), "kick-2.5");
}

// The start sampler finishes at every corner of the parameter ranges, and never gives up there:
// a kickable_margin of at least 0.01 m leaves the ring room for the draws.
TEST(KickMdpTest, StartSamplerFinishesAtEveryParameterCorner) {
  const std::vector<std::string> threw = testing::SampleAtEveryCorner(
      "kick", [](const sim::Params& p) { return KickMdp(p, KickMdpSettings{}); },
      [](const KickMdp& mdp, uint64_t seed) { return mdp.Reset(seed); },
      [](const KickState& s) { return testing::Finite(s.ball) && testing::Finite(s.player); });
  EXPECT_TRUE(threw.empty()) << threw.front();
}

// A ring too thin for any draw (kickable_margin = 1e-300: refused in Params that are read or
// validated, but code can set it) ends the sampler with its one-line error after a bounded number
// of draws instead of the endless retry loop it once was.
TEST(KickMdpTest, StartSamplerGivesUpOnARingTooThin) {
  sim::Params p;
  p.kickable_margin = 1e-300;
  const KickMdp mdp(p, KickMdpSettings{});
  try {
    mdp.Reset(1);
    ADD_FAILURE() << "no StartStateError";
  } catch (const StartStateError& e) {
    EXPECT_EQ(std::string(e.what()),
              "kick start sampler: no start state in 100000 draws (the ball, up to "
              "start_ball_speed = 0.6 m/cycle fast, must stay within [0.1, 1] x kickable_margin "
              "= 1e-300 m of the touching distance 0.385 m next cycle)");
  }
}

}  // namespace
}  // namespace stormer::skills
