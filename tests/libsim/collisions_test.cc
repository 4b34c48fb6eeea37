// Tests of libsim/collisions.h/.cc (PHYSICS.md §9, §14.9, §15.4): ball-player separation in and
// outside play_on, symmetric player-player separation, the -0.1 velocity factor applied once,
// state bits and last toucher, coincident centres, the 10-pass limit, no-overlap no-op, and the
// goalie holding the ball.
#include "libsim/collisions.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stormer::sim {
namespace {

constexpr double kTol = 1e-9;

void ExpectVec(Vec2 v, double x, double y, double tol = kTol) {
  EXPECT_NEAR(v.x, x, tol);
  EXPECT_NEAR(v.y, y, tol);
}

// The post-motion state of PHYSICS.md §14.9: player (0, 0) moving (0.4, 0), ball (0.2, 0)
// moving (1.0, 0).
WorldState Example14_9(const Params& p, PlayMode mode) {
  WorldState s = MakeWorld(p, 1);
  s.mode = mode;
  s.AddPlayer(p, Side::kLeft, 1, {0.0, 0.0});
  s.players[0].vel = {0.4, 0.0};
  s.ball.pos = {0.2, 0.0};
  s.ball.vel = {1.0, 0.0};
  return s;
}

TEST(CollisionsTest, Example14_9BallPlayerSeparationInPlayOn) {
  const Params p;
  WorldState s = Example14_9(p, PlayMode::kPlayOn);
  EXPECT_TRUE(ResolveCollisions(p, &s));
  // m = (0.1, 0); each object 0.385 / 2 + 1e-10 from m.
  ExpectVec(s.ball.pos, 0.2925, 0.0);
  ExpectVec(s.players[0].pos, -0.0925, 0.0);
  EXPECT_NEAR(s.ball.pos.x - s.players[0].pos.x, 0.385 + 2e-10, 1e-13);
  EXPECT_NEAR(0.5 * (s.ball.pos.x + s.players[0].pos.x), 0.1, 1e-15);
  ExpectVec(s.ball.vel, -0.1, 0.0, 1e-15);
  ExpectVec(s.players[0].vel, -0.04, 0.0, 1e-15);
  EXPECT_EQ(s.players[0].state_bits, kStand | kBallToPlayer | kBallCollide);
  EXPECT_EQ(s.referee.last_toucher, 0);
}

TEST(CollisionsTest, BallIsFixedOutsidePlayOn) {
  const Params p;
  for (PlayMode mode :
       {PlayMode::kKickOffL, PlayMode::kFreeKickR, PlayMode::kGoalKickL, PlayMode::kCornerKickR,
        PlayMode::kKickInL, PlayMode::kDropBall, PlayMode::kBeforeKickOff, PlayMode::kAfterGoalL}) {
    SCOPED_TRACE(PlayModeName(mode));
    WorldState s = Example14_9(p, mode);
    EXPECT_TRUE(ResolveCollisions(p, &s));
    EXPECT_EQ(s.ball.pos, (Vec2{0.2, 0.0}));  // bit-identical: the ball does not move
    ExpectVec(s.players[0].pos, 0.2 - 0.385, 0.0);
    EXPECT_NEAR(s.ball.pos.x - s.players[0].pos.x, 0.385 + 1e-10, 1e-13);
    // The ball still counts as collided: both velocities get the -0.1 factor.
    ExpectVec(s.ball.vel, -0.1, 0.0, 1e-15);
    ExpectVec(s.players[0].vel, -0.04, 0.0, 1e-15);
    EXPECT_EQ(s.players[0].state_bits, kStand | kBallToPlayer | kBallCollide);
  }
}

TEST(CollisionsTest, PlayerPairSeparatesSymmetricallyAboutTheMidpoint) {
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {10.0, 5.0});
  s.AddPlayer(p, Side::kRight, 1, {10.4, 5.3});  // 0.5 apart, direction (0.8, 0.6)
  s.players[1].type.player_size = 0.5;           // unequal sizes: contact distance 0.8
  s.players[0].vel = {0.3, 0.0};
  s.players[1].vel = {-0.2, 0.1};
  s.ball.pos = {0.0, 0.0};
  EXPECT_FALSE(ResolveCollisions(p, &s));  // the ball was not involved
  const Vec2 a = s.players[0].pos;
  const Vec2 b = s.players[1].pos;
  EXPECT_NEAR((b - a).R(), 0.3 + 0.5 + 2e-10, 1e-12);
  ExpectVec((a + b) * 0.5, 10.2, 5.15, 1e-12);
  // Along the original line of centres.
  const Vec2 u = (b - a) / (b - a).R();
  ExpectVec(u, 0.8, 0.6, 1e-12);
  ExpectVec(s.players[0].vel, -0.03, 0.0, 1e-15);
  ExpectVec(s.players[1].vel, 0.02, -0.01, 1e-15);
  EXPECT_EQ(s.players[0].state_bits, kStand | kPlayerCollide);
  EXPECT_EQ(s.players[1].state_bits, kStand | kPlayerCollide);
  EXPECT_EQ(s.referee.last_toucher, -1);  // players touching each other is no ball touch
  EXPECT_EQ(s.ball.pos, (Vec2{}));
}

TEST(CollisionsTest, ExactlyTouchingIsNoCollision) {
  // Overlap is strict: distance^2 < (r_a + r_b)^2.
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {0.0, 0.0});
  s.AddPlayer(p, Side::kLeft, 2, {0.6, 0.0});
  s.ball.pos = {0.0, 0.3 + 0.085};
  const WorldState before = s;
  EXPECT_FALSE(ResolveCollisions(p, &s));
  EXPECT_TRUE(s == before);

  // The same contacts while an unrelated pair overlaps elsewhere (so the resolver runs).
  s.AddPlayer(p, Side::kRight, 1, {20.0, 0.0});
  s.AddPlayer(p, Side::kRight, 2, {20.5, 0.0});
  EXPECT_FALSE(ResolveCollisions(p, &s));
  EXPECT_EQ(s.ball.pos, before.ball.pos);
  EXPECT_EQ(s.players[0].pos, before.players[0].pos);
  EXPECT_EQ(s.players[1].pos, before.players[1].pos);
  EXPECT_EQ(s.players[0].state_bits, kStand);
  EXPECT_EQ(s.players[1].state_bits, kStand);
  EXPECT_EQ(s.players[2].state_bits, kStand | kPlayerCollide);
  EXPECT_EQ(s.referee.last_toucher, -1);
}

TEST(CollisionsTest, NoOverlapChangesNothing) {
  const Params p;
  WorldState s = MakeWorld(p, 4);
  s.AddPlayer(p, Side::kLeft, 1, {0.0, 0.0});
  s.AddPlayer(p, Side::kLeft, 2, {0.61, 0.0});
  s.AddPlayer(p, Side::kRight, 1, {0.3, 0.6});
  s.AddPlayer(p, Side::kRight, 2, {-5.0, 2.0});
  for (int i = 0; i < s.num_players; ++i) s.players[i].vel = {0.1 * i, -0.05 * i};
  s.ball.pos = {1.0, -0.1};  // 0.403 from player 1 (contact at 0.385), far from the others
  s.ball.vel = {0.5, 0.5};
  const WorldState before = s;
  EXPECT_FALSE(ResolveCollisions(p, &s));
  // Positions, velocities, bits, last toucher and the generator are all bit-identical.
  EXPECT_TRUE(s == before);
  EXPECT_EQ(StateHash(s), StateHash(before));
}

TEST(CollisionsTest, VelocityFactorAppliedOnceOverSeveralPasses) {
  // A chain of three players needs many passes; the -0.1 factor must still be applied once.
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {0.0, 0.0});
  s.AddPlayer(p, Side::kLeft, 2, {0.5, 0.0});
  s.AddPlayer(p, Side::kLeft, 3, {1.0, 0.0});
  for (int i = 0; i < 3; ++i) s.players[i].vel = {1.0, 0.5};
  s.ball.pos = {0.5, 20.0};
  s.ball.vel = {0.25, 0.0};
  ResolveCollisions(p, &s);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(s.players[i].vel.x, -0.1);
    EXPECT_EQ(s.players[i].vel.y, -0.05);
    EXPECT_EQ(s.players[i].state_bits, kStand | kPlayerCollide);
  }
  EXPECT_EQ(s.ball.vel, (Vec2{0.25, 0.0}));  // the ball was not involved
}

TEST(CollisionsTest, ChainOfThreeStopsAfterTenPassesWithTinyResidualOverlap) {
  // Players at x = 0, 0.5, 1.0 (gaps 0.5 < 0.6). By symmetry the middle one stays at 0.5 and
  // each pass halves the overlap of both gaps (d <- d / 2 - 1e-10), so after exactly 10 passes
  // the overlap is 0.1 / 2^10 = 9.77e-5: small, but not zero (PHYSICS.md §9).
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {0.0, 0.0});
  s.AddPlayer(p, Side::kLeft, 2, {0.5, 0.0});
  s.AddPlayer(p, Side::kRight, 1, {1.0, 0.0});
  s.ball.pos = {0.0, 30.0};
  ResolveCollisions(p, &s);
  const double gap_01 = (s.players[1].pos - s.players[0].pos).R();
  const double gap_12 = (s.players[2].pos - s.players[1].pos).R();
  EXPECT_NEAR(s.players[1].pos.x, 0.5, 1e-12);
  EXPECT_NEAR(gap_01, gap_12, 1e-12);
  const double overlap = 0.6 - gap_01;
  EXPECT_GT(overlap, 0.0);
  EXPECT_LT(overlap, 1e-3);
  EXPECT_NEAR(overlap, 0.1 / 1024.0, 1e-8);  // 10 passes, not 9 (1.95e-4) or 11 (4.9e-5)
  for (int i = 0; i < 3; ++i) EXPECT_EQ(s.players[i].pos.y, 0.0);
}

TEST(CollisionsTest, CoincidentPlayersSeparateInASeedDeterministicRandomDirection) {
  const Params p;
  auto run = [&](uint64_t seed) {
    WorldState s = MakeWorld(p, seed);
    s.AddPlayer(p, Side::kLeft, 1, {5.0, -3.0});
    s.AddPlayer(p, Side::kRight, 1, {5.0, -3.0});
    s.ball.pos = {0.0, 0.0};
    const Rng before = s.rng;
    ResolveCollisions(p, &s);
    EXPECT_FALSE(s.rng == before) << "no random direction was drawn";
    return s;
  };
  const WorldState a = run(1);
  const WorldState b = run(1);
  EXPECT_TRUE(a == b);  // same seed: bit-identical result
  for (const WorldState& s : {a, run(2), run(3)}) {
    const Vec2 pa = s.players[0].pos;
    const Vec2 pb = s.players[1].pos;
    EXPECT_NEAR((pb - pa).R(), 0.6 + 2e-10, 1e-12);
    ExpectVec((pa + pb) * 0.5, 5.0, -3.0, 1e-12);
  }
  // Different seeds, different directions.
  const WorldState c = run(2);
  const WorldState d = run(3);
  const double th_a = (a.players[1].pos - a.players[0].pos).Th();
  const double th_c = (c.players[1].pos - c.players[0].pos).Th();
  const double th_d = (d.players[1].pos - d.players[0].pos).Th();
  EXPECT_NE(th_a, th_c);
  EXPECT_NE(th_a, th_d);
  EXPECT_NE(th_c, th_d);
}

TEST(CollisionsTest, CoincidentBallAndPlayerSeparate) {
  const Params p;
  // play_on: symmetric, ball and player 0.385 + 2e-10 apart about the common centre.
  WorldState s = MakeWorld(p, 8);
  s.AddPlayer(p, Side::kLeft, 1, {-2.0, 1.0});
  s.ball.pos = {-2.0, 1.0};
  EXPECT_TRUE(ResolveCollisions(p, &s));
  EXPECT_NEAR((s.ball.pos - s.players[0].pos).R(), 0.385 + 2e-10, 1e-12);
  ExpectVec((s.ball.pos + s.players[0].pos) * 0.5, -2.0, 1.0, 1e-12);

  // Outside play_on: the ball stays, the player goes to 0.385 + 1e-10 in a random direction.
  WorldState t = MakeWorld(p, 8);
  t.mode = PlayMode::kFreeKickL;
  t.AddPlayer(p, Side::kRight, 1, {-2.0, 1.0});
  t.ball.pos = {-2.0, 1.0};
  const Rng before = t.rng;
  EXPECT_TRUE(ResolveCollisions(p, &t));
  EXPECT_FALSE(t.rng == before);
  EXPECT_EQ(t.ball.pos, (Vec2{-2.0, 1.0}));
  EXPECT_NEAR((t.ball.pos - t.players[0].pos).R(), 0.385 + 1e-10, 1e-12);
}

TEST(CollisionsTest, BallHeldByGoalieIsNotCollidedWithHim) {
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {-50.0, 0.0});
  s.players[0].goalie = true;
  s.AddPlayer(p, Side::kRight, 9, {-49.2, 0.6});
  s.ball.pos = {-49.8, 0.1};  // inside the goalie's 0.385 and 0.78 from the attacker
  s.referee.holder = 0;
  const WorldState before = s;
  EXPECT_FALSE(ResolveCollisions(p, &s));
  EXPECT_TRUE(s == before);

  // Another player touching the held ball still collides with it.
  s.players[1].pos = {-49.6, 0.2};
  EXPECT_TRUE(ResolveCollisions(p, &s));
  EXPECT_EQ(s.players[0].state_bits & (kBallToPlayer | kBallCollide), 0u);
  EXPECT_EQ(s.players[1].state_bits & (kBallToPlayer | kBallCollide), kBallToPlayer | kBallCollide);
  EXPECT_EQ(s.referee.last_toucher, 1);

  // Without a holder the same goalie collides as usual.
  WorldState t = before;
  t.referee.holder = -1;
  EXPECT_TRUE(ResolveCollisions(p, &t));
  EXPECT_EQ(t.players[0].state_bits & kBallCollide, kBallCollide);
}

TEST(CollisionsTest, GoalieHoldingTheBallStillCollidesWithPlayers) {
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {-50.0, 0.0});
  s.players[0].goalie = true;
  s.AddPlayer(p, Side::kRight, 9, {-50.0, 0.5});
  s.ball.pos = {-49.615, 0.0};
  s.referee.holder = 0;
  ResolveCollisions(p, &s);
  EXPECT_NEAR((s.players[1].pos - s.players[0].pos).R(), 0.6 + 2e-10, 1e-12);
  EXPECT_EQ(s.players[0].state_bits, kStand | kPlayerCollide);
}

TEST(CollisionsTest, BallBetweenTwoPlayersIsResolvedWithinTenPasses) {
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {-0.3, 0.0});  // the players just touch (0.6 apart)
  s.AddPlayer(p, Side::kRight, 1, {0.3, 0.0});
  s.ball.pos = {0.0, 0.0};
  EXPECT_TRUE(ResolveCollisions(p, &s));
  const double r = 0.385;
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT((s.ball.pos - s.players[i].pos).R(), r - 1e-3);
    EXPECT_EQ(s.players[i].state_bits, kStand | kBallToPlayer | kBallCollide);
  }
  EXPECT_NEAR(s.ball.pos.x, 0.0, 1e-12);  // symmetric
  EXPECT_GE(s.referee.last_toucher, 0);
}

TEST(CollisionsTest, CrowdOfPlayersTerminatesWithFinitePositions) {
  // Stress: 22 players and the ball piled within half a metre (several exactly coincident).
  const Params p;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    WorldState s = MakeWorld(p, seed);
    Rng place(seed, 99);
    for (int i = 0; i < WorldState::kMaxPlayers; ++i) {
      const Vec2 pos = i % 4 == 0 ? Vec2{0.0, 0.0}
                                  : Vec2{place.Uniform(-0.25, 0.25), place.Uniform(-0.25, 0.25)};
      s.AddPlayer(p, i % 2 ? Side::kRight : Side::kLeft, i / 2 + 1, pos);
      s.players[i].vel = {1.0, -1.0};
    }
    s.ball.pos = {0.0, 0.0};
    ResolveCollisions(p, &s);
    for (int i = 0; i < s.num_players; ++i) {
      ASSERT_TRUE(std::isfinite(s.players[i].pos.x) && std::isfinite(s.players[i].pos.y));
      ASSERT_EQ(s.players[i].vel, (Vec2{-0.1, 0.1}));  // all collided, factor applied once
      // Each pass moves an object at most ~0.6 m (average of targets within 0.3 + 1e-10 of a
      // midpoint): ten passes keep the crowd within a few metres.
      ASSERT_LT(s.players[i].pos.R(), 7.0);
    }
    ASSERT_TRUE(std::isfinite(s.ball.pos.x) && std::isfinite(s.ball.pos.y));
  }
}

}  // namespace
}  // namespace stormer::sim
