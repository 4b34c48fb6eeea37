// Tests of libsim/scenario.h/.cc: the scene builders (deterministic per seed, players on the
// pitch, no initial overlaps, attacker 1 able to kick), the scripted ChaseBallCommand, and
// RunDemoEpisode (deterministic, one callback for the start state and one per cycle).
#include "libsim/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace stormer::sim {
namespace {

bool OnPitch(Vec2 q) {
  return std::fabs(q.x) <= kPitchHalfLength && std::fabs(q.y) <= kPitchHalfWidth;
}

// Every pair of objects at least their contact distance apart (the §9 overlap test, negated).
void ExpectNoOverlaps(const Params& p, const WorldState& s) {
  for (int i = 0; i < s.num_players; ++i) {
    const Player& a = s.players[i];
    const double rb = p.ball_size + a.type.player_size;
    EXPECT_GE((s.ball.pos - a.pos).R2(), rb * rb) << "ball and player " << i;
    for (int j = i + 1; j < s.num_players; ++j) {
      const Player& b = s.players[j];
      const double r = a.type.player_size + b.type.player_size;
      EXPECT_GE((a.pos - b.pos).R2(), r * r)
          << "players " << i << " and " << j << " at (" << a.pos.x << ", " << a.pos.y << ") and ("
          << b.pos.x << ", " << b.pos.y << ")";
    }
  }
}

TEST(ScenarioTest, Make1v0World) {
  const Params p;
  const WorldState s = Make1v0World(p, 3);
  ASSERT_EQ(s.num_players, 1);
  EXPECT_EQ(s.players[0].side, Side::kLeft);
  EXPECT_EQ(s.players[0].pos, (Vec2{0.0, 0.0}));
  EXPECT_EQ(s.players[0].body, 0.0);
  EXPECT_EQ(s.ball.pos, (Vec2{0.5, 0.0}));
  EXPECT_EQ(s.ball.vel, (Vec2{}));
  EXPECT_EQ(s.referee.prev_ball_pos, s.ball.pos);
  EXPECT_EQ(s.mode, PlayMode::kPlayOn);
  EXPECT_TRUE(Kickable(p, s, 0));
  ExpectNoOverlaps(p, s);
  // Deterministic per seed; the seed goes into the world's generator.
  EXPECT_TRUE(Make1v0World(p, 3) == s);
  EXPECT_FALSE(Make1v0World(p, 4) == s);
  EXPECT_TRUE(s.rng == MakeWorld(p, 3).rng);
}

TEST(ScenarioTest, Make2v2WorldIsDeterministicPerSeed) {
  const Params p;
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    const WorldState a = Make2v2World(p, seed);
    const WorldState b = Make2v2World(p, seed);
    ASSERT_TRUE(a == b) << seed;
    ASSERT_EQ(StateHash(a), StateHash(b));
    const WorldState c = Make2v2World(p, seed + 1);
    EXPECT_FALSE(a.players[0].pos == c.players[0].pos) << seed;
    EXPECT_NE(StateHash(a), StateHash(c));
  }
}

TEST(ScenarioTest, Make2v2WorldLayout) {
  const Params p;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    SCOPED_TRACE(seed);
    const WorldState s = Make2v2World(p, seed);
    ASSERT_EQ(s.num_players, 4);
    EXPECT_EQ(s.players[0].side, Side::kLeft);
    EXPECT_EQ(s.players[1].side, Side::kLeft);
    EXPECT_EQ(s.players[2].side, Side::kRight);
    EXPECT_EQ(s.players[3].side, Side::kRight);
    EXPECT_EQ(s.mode, PlayMode::kPlayOn);
    EXPECT_EQ(s.ball.vel, (Vec2{}));
    EXPECT_TRUE(OnPitch(s.ball.pos));
    for (int i = 0; i < s.num_players; ++i) {
      EXPECT_TRUE(OnPitch(s.players[i].pos)) << i;
      EXPECT_EQ(s.players[i].vel, (Vec2{}));
      EXPECT_EQ(s.players[i].stamina, p.stamina_max);
    }
    // The ball is in the right half, 0.6 m ahead of attacker 1 along his body: kickable.
    EXPECT_GT(s.ball.pos.x, 0.0);
    EXPECT_NEAR((s.ball.pos - s.players[0].pos).R(), 0.6, 1e-12);
    EXPECT_NEAR((s.ball.pos - s.players[0].pos).Th(), s.players[0].body, 1e-12);
    EXPECT_TRUE(Kickable(p, s, 0));
    // The referee memory starts at the ball, so the first step is no goal or stuck artefact.
    EXPECT_EQ(s.referee.prev_ball_pos, s.ball.pos);
    EXPECT_EQ(s.referee.stuck_ref, s.ball.pos);
  }
}

bool AnyOverlap(const Params& p, const WorldState& s) {
  for (int i = 0; i < s.num_players; ++i) {
    const double rb = p.ball_size + s.players[i].type.player_size;
    if ((s.ball.pos - s.players[i].pos).R2() < rb * rb) return true;
    for (int j = i + 1; j < s.num_players; ++j) {
      const double r = s.players[i].type.player_size + s.players[j].type.player_size;
      if ((s.players[i].pos - s.players[j].pos).R2() < r * r) return true;
    }
  }
  return false;
}

TEST(ScenarioTest, Make2v2WorldHasNoInitialOverlaps) {
  // The defenders are drawn from overlapping boxes ([36, 44] x [-6, 6] and [40, 48] x [-6, 6]),
  // so nothing in the builder keeps them 0.6 m apart; check many seeds.
  const Params p;
  int bad = 0;
  for (uint64_t seed = 1; seed <= 2000; ++seed) {
    const WorldState s = Make2v2World(p, seed);
    if (!AnyOverlap(p, s)) continue;
    if (++bad <= 3) {
      SCOPED_TRACE(::testing::Message() << "seed " << seed);
      ExpectNoOverlaps(p, s);  // names the offending pair for the first few seeds
    }
  }
  EXPECT_EQ(bad, 0) << bad << " of 2000 seeds start with overlapping players";
}

TEST(ScenarioTest, Make11v11WorldHasTwoFullTeamsInTheirHalves) {
  const Params p;
  const WorldState s = Make11v11World(p, 3);
  ASSERT_EQ(s.num_players, 22);
  EXPECT_EQ(s.mode, PlayMode::kBeforeKickOff);
  EXPECT_EQ(s.ball.pos.x, 0.0);
  EXPECT_EQ(s.ball.pos.y, 0.0);
  for (int i = 0; i < 22; ++i) {
    const Player& pl = s.players[i];
    const bool left = i < 11;
    EXPECT_EQ(pl.side, left ? Side::kLeft : Side::kRight) << i;
    EXPECT_EQ(pl.unum, i % 11 + 1) << i;
    EXPECT_EQ(pl.goalie, i % 11 == 0) << i;
    EXPECT_LT(left ? pl.pos.x : -pl.pos.x, 0.0) << i;  // own half
    EXPECT_LT(std::fabs(pl.pos.y), kPitchHalfWidth) << i;
    EXPECT_GT(pl.pos.R(), kCentreCircleRadius) << i;
    for (int j = i + 1; j < 22; ++j) EXPECT_GT((pl.pos - s.players[j].pos).R(), 1.0) << i << j;
  }
  EXPECT_GT(s.players[0].pos.x, -kPitchHalfLength);
  EXPECT_LT(s.players[0].pos.x, -kPitchHalfLength + 5.0);
  EXPECT_TRUE(Make11v11World(p, 3) == s);
  EXPECT_FALSE(Make11v11World(p, 4) == s);
}

TEST(ScenarioTest, ChaseBallKicksTowardsTheOpponentGoalWhenKickable) {
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {30.0, 10.0}, Deg2Rad(30.0));
  s.AddPlayer(p, Side::kRight, 1, {-20.0, -5.0}, Deg2Rad(-100.0));
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    s.ball.pos = s.players[i].pos + Vec2{0.4, -0.7};
    ASSERT_TRUE(Kickable(p, s, i));
    const Command c = ChaseBallCommand(p, s, i);
    ASSERT_EQ(c.type, CommandType::kKick);
    EXPECT_EQ(c.power, 100.0);
    // The kick direction (relative to the body) points from the ball at the goal centre.
    const Vec2 goal{s.players[i].side == Side::kLeft ? 52.5 : -52.5, 0.0};
    const double want = NormalizeAngle((goal - s.ball.pos).Th() - s.players[i].body);
    EXPECT_NEAR(Deg2Rad(c.dir), want, 1e-12);
    EXPECT_LE(std::fabs(c.dir), 180.0);
    // Noise-free, the kicked ball then moves straight at the goal.
    WorldState t = s;
    std::vector<Command> cmds(2);
    cmds[i] = c;
    const Vec2 before = t.ball.pos;
    Step(p, &t, cmds, {.noise = false, .referee = false});
    const double moved = (t.ball.pos - before).Th();
    EXPECT_NEAR(NormalizeAngle(moved - (goal - before).Th()), 0.0, 1e-9);
  }
}

TEST(ScenarioTest, ChaseBallTurnsWhenTheBallIsMoreThan10DegreesOff) {
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {0.0, 0.0}, 0.0);
  for (double off_deg : {10.5, 45.0, -30.0, 170.0, -179.0}) {
    SCOPED_TRACE(off_deg);
    s.ball.pos = Vec2::Polar(5.0, Deg2Rad(off_deg));
    const Command c = ChaseBallCommand(p, s, 0);
    ASSERT_EQ(c.type, CommandType::kTurn);
    EXPECT_NEAR(c.dir, off_deg, 1e-9);  // the turn moment is the full angle to the ball
  }
  // Relative to the current body, not to +x.
  s.players[0].body = Deg2Rad(90.0);
  s.ball.pos = {0.0, -5.0};  // at -90 deg: 180 off the body
  const Command c = ChaseBallCommand(p, s, 0);
  ASSERT_EQ(c.type, CommandType::kTurn);
  EXPECT_NEAR(std::fabs(c.dir), 180.0, 1e-9);
}

TEST(ScenarioTest, ChaseBallDashesWhenFacingTheBall) {
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kRight, 1, {10.0, 10.0}, Deg2Rad(-45.0));
  for (double off_deg : {0.0, 9.5, -9.9}) {
    SCOPED_TRACE(off_deg);
    s.ball.pos = s.players[0].pos + Vec2::Polar(4.0, Deg2Rad(-45.0 + off_deg));
    const Command c = ChaseBallCommand(p, s, 0);
    ASSERT_EQ(c.type, CommandType::kDash);
    EXPECT_TRUE(c.left.active && c.right.active);
    EXPECT_EQ(c.left.power, 100.0);
    EXPECT_EQ(c.left.dir, 0.0);
  }
}

TEST(ScenarioTest, ChaseBallPrefersTheKickOverTurning) {
  // A kickable ball behind the player is kicked, not turned to.
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {0.0, 0.0}, 0.0);
  s.ball.pos = {-0.8, 0.0};
  EXPECT_EQ(ChaseBallCommand(p, s, 0).type, CommandType::kKick);
}

TEST(ScenarioTest, RunDemoEpisodeCallsBackCyclesPlusOneTimes) {
  const Params p;
  for (int cycles : {0, 1, 37}) {
    SCOPED_TRACE(cycles);
    int calls = 0;
    std::vector<int> times;
    const DemoResult r = RunDemoEpisode(p, {.seed = 4, .cycles = cycles}, [&](const WorldState& s) {
      ++calls;
      times.push_back(s.cycle);
    });
    EXPECT_EQ(calls, cycles + 1);
    EXPECT_EQ(r.cycles, cycles);
    // First the start state (cycle 0), then one state after every step.
    for (int i = 0; i <= cycles; ++i) EXPECT_EQ(times[i], i);
  }
}

TEST(ScenarioTest, RunDemoEpisodeStartsFromMake2v2World) {
  const Params p;
  bool first = true;
  bool same = false;
  RunDemoEpisode(p, {.seed = 9, .cycles = 3}, [&](const WorldState& s) {
    if (first) same = s == Make2v2World(p, 9);
    first = false;
  });
  EXPECT_TRUE(same);
}

std::vector<uint64_t> DemoHashes(const Params& p, uint64_t seed, int cycles, DemoResult* r) {
  std::vector<uint64_t> h;
  *r = RunDemoEpisode(p, {.seed = seed, .cycles = cycles},
                      [&](const WorldState& s) { h.push_back(StateHash(s)); });
  return h;
}

TEST(ScenarioTest, RunDemoEpisodeIsDeterministic) {
  const Params p;
  DemoResult ra, rb, rc;
  const std::vector<uint64_t> a = DemoHashes(p, 21, 300, &ra);
  const std::vector<uint64_t> b = DemoHashes(p, 21, 300, &rb);
  const std::vector<uint64_t> c = DemoHashes(p, 22, 300, &rc);
  ASSERT_EQ(a.size(), 301u);
  EXPECT_EQ(a, b);  // every intermediate state, not only the last
  EXPECT_EQ(a.back(), b.back());
  EXPECT_EQ(ra.goals_l, rb.goals_l);
  EXPECT_EQ(ra.goals_r, rb.goals_r);
  EXPECT_NE(a.back(), c.back());
}

TEST(ScenarioTest, RunDemoEpisodeCountsGoalsFromTheScore) {
  // goals_l/goals_r add up the step events; they must agree with the world's score.
  const Params p;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    WorldState last;
    const DemoResult r =
        RunDemoEpisode(p, {.seed = seed, .cycles = 400}, [&](const WorldState& s) { last = s; });
    EXPECT_EQ(r.goals_l, last.score_l) << seed;
    EXPECT_EQ(r.goals_r, last.score_r) << seed;
  }
}

}  // namespace
}  // namespace stormer::sim
