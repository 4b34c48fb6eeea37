// Tests of libsim/world_state.h/.cc: copies (the clone), the live-players-only assignment,
// equality and StateHash, AddPlayer's type-0 values and start stamina, and MakeWorld's wind
// (PHYSICS.md §2.7, §8, §12).
#include "libsim/world_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace stormer::sim {
namespace {

// A world with some of everything set to non-default values.
WorldState Busy(const Params& p, uint64_t seed) {
  WorldState s = MakeWorld(p, seed);
  s.AddPlayer(p, Side::kLeft, 1, {-10.0, 3.0}, 0.5);
  s.AddPlayer(p, Side::kLeft, 2, {-5.0, -7.0}, -1.0);
  s.AddPlayer(p, Side::kRight, 1, {12.0, 1.5}, kPi);
  s.AddPlayer(p, Side::kRight, 7, {20.0, -2.0}, 2.0);
  s.ball.pos = {1.25, -0.5};
  s.ball.vel = {0.7, 0.1};
  s.players[1].vel = {0.2, -0.1};
  s.players[2].stamina = 6543.25;
  s.time = 17;
  s.cycle = 19;
  s.score_l = 1;
  s.referee.prev_ball_pos = {1.0, -0.4};
  s.referee.last_toucher = 2;
  s.rng.NextU64();
  return s;
}

TEST(WorldStateTest, CopyEqualsOriginalAndIsIndependent) {
  const Params p;
  WorldState a = Busy(p, 5);
  WorldState b = a;  // copy constructor
  EXPECT_TRUE(a == b);
  EXPECT_EQ(StateHash(a), StateHash(b));
  EXPECT_EQ(b.num_players, 4);

  b.players[0].pos.x += 1.0;
  b.ball.vel.y = 0.0;
  b.rng.NextU64();
  EXPECT_FALSE(a == b);
  // The original is untouched.
  EXPECT_EQ(a.players[0].pos.x, -10.0);
  EXPECT_EQ(a.ball.vel.y, 0.1);
  EXPECT_TRUE(a == Busy(p, 5));
}

TEST(WorldStateTest, AssignmentCopiesOnlyLivePlayersButEqualityAndHashHold) {
  const Params p;
  const WorldState small = Busy(p, 5);  // 4 players
  WorldState big = MakeWorld(p, 9);
  for (int i = 0; i < 6; ++i) big.AddPlayer(p, Side::kRight, i + 1, {30.0 + i, 10.0});
  big = small;
  EXPECT_EQ(big.num_players, 4);
  EXPECT_TRUE(big == small);
  EXPECT_EQ(StateHash(big), StateHash(small));
  // The dead slots keep whatever they held: assignment does not touch them...
  EXPECT_EQ(big.players[5].pos.x, 35.0);
  // ...and they do not matter for equality, hashing or the next AddPlayer.
  const int i = big.AddPlayer(p, Side::kLeft, 9, {0.0, 0.0});
  EXPECT_EQ(i, 4);
  EXPECT_EQ(big.players[4].pos.x, 0.0);
  EXPECT_EQ(big.players[4].side, Side::kLeft);
  EXPECT_EQ(big.players[4].stamina, p.stamina_max);
}

TEST(WorldStateTest, SelfAssignmentIsHarmless) {
  const Params p;
  WorldState a = Busy(p, 5);
  WorldState& alias = a;
  a = alias;
  EXPECT_TRUE(a == Busy(p, 5));
}

TEST(WorldStateTest, EqualStatesHashEqual) {
  const Params p;
  EXPECT_EQ(StateHash(Busy(p, 5)), StateHash(Busy(p, 5)));
  EXPECT_EQ(StateHash(MakeWorld(p, 1)), StateHash(MakeWorld(p, 1)));
  EXPECT_NE(StateHash(MakeWorld(p, 1)), StateHash(MakeWorld(p, 2)));  // rng differs
}

struct Mutation {
  std::string name;
  std::function<void(WorldState*)> apply;
};

// Fields that change the future (or the log) must change both == and the hash.
std::vector<Mutation> HashedMutations() {
  return {
      {"ball.pos.x", [](WorldState* s) { s->ball.pos.x += 1e-9; }},
      {"ball.pos.y", [](WorldState* s) { s->ball.pos.y = -s->ball.pos.y; }},
      {"ball.vel", [](WorldState* s) { s->ball.vel.x *= 0.5; }},
      {"ball.accel",
       [](WorldState* s) {
         s->ball.accel = {0.1, 0.0};
       }},
      {"player pos", [](WorldState* s) { s->players[3].pos.y += 0.25; }},
      {"player vel",
       [](WorldState* s) {
         s->players[0].vel = {0.01, 0.0};
       }},
      {"player body", [](WorldState* s) { s->players[2].body += 0.1; }},
      {"player neck", [](WorldState* s) { s->players[2].neck = 0.3; }},
      {"player stamina", [](WorldState* s) { s->players[1].stamina -= 1.0; }},
      {"player effort", [](WorldState* s) { s->players[1].effort = 0.9; }},
      {"player recovery", [](WorldState* s) { s->players[1].recovery = 0.9; }},
      {"player capacity", [](WorldState* s) { s->players[1].capacity -= 45.0; }},
      {"player tackle lock", [](WorldState* s) { s->players[0].tackle_cycles_left = 3; }},
      {"player catch ban", [](WorldState* s) { s->players[0].catch_ban_left = 2; }},
      {"player state bits", [](WorldState* s) { s->players[0].state_bits |= kKick; }},
      {"player side", [](WorldState* s) { s->players[0].side = Side::kRight; }},
      {"player unum", [](WorldState* s) { s->players[0].unum = 11; }},
      {"num_players", [](WorldState* s) { s->num_players = 3; }},
      {"time", [](WorldState* s) { s->time++; }},
      {"cycle", [](WorldState* s) { s->cycle++; }},
      {"mode", [](WorldState* s) { s->mode = PlayMode::kKickInL; }},
      {"score_l", [](WorldState* s) { s->score_l++; }},
      {"score_r", [](WorldState* s) { s->score_r++; }},
      {"referee.prev_ball_pos", [](WorldState* s) { s->referee.prev_ball_pos.x += 1.0; }},
      {"referee.after_goal_cycles", [](WorldState* s) { s->referee.after_goal_cycles = 4; }},
      {"referee.restart_cycles", [](WorldState* s) { s->referee.restart_cycles = 4; }},
      {"referee.last_toucher", [](WorldState* s) { s->referee.last_toucher = 0; }},
      {"referee.holder", [](WorldState* s) { s->referee.holder = 1; }},
      {"rng", [](WorldState* s) { s->rng.NextU64(); }},
      {"wind",
       [](WorldState* s) {
         s->wind = {0.0, 1.0};
       }},
      {"wind_rand", [](WorldState* s) { s->wind_rand = 0.2; }},
  };
}

TEST(WorldStateTest, EverySingleFieldThatMattersChangesHashAndEquality) {
  const Params p;
  const WorldState base = Busy(p, 5);
  const uint64_t h = StateHash(base);
  for (const Mutation& m : HashedMutations()) {
    SCOPED_TRACE(m.name);
    WorldState s = base;
    m.apply(&s);
    EXPECT_FALSE(s == base);
    EXPECT_NE(StateHash(s), h);
  }
}

// Fields that operator== compares because they influence the future (the ball-stuck referee's
// memory decides when a drop ball comes; the goalie flag decides whether a catch works; the
// type holds the physics constants; goalie_moves limits the goalie's moves), so two states that
// differ only there evolve differently. StateHash documents that it covers "all live objects
// ... referee memory", so it must tell them apart too.
TEST(WorldStateTest, HashCoversEveryFutureRelevantFieldThatEqualityCompares) {
  const Params p;
  const WorldState base = Busy(p, 5);
  const uint64_t h = StateHash(base);
  const std::vector<Mutation> mutations = {
      {"referee.stuck_cycles", [](WorldState* s) { s->referee.stuck_cycles = 42; }},
      {"referee.stuck_ref",
       [](WorldState* s) {
         s->referee.stuck_ref = {5.0, 5.0};
       }},
      {"player goalie", [](WorldState* s) { s->players[0].goalie = true; }},
      {"player type.player_size", [](WorldState* s) { s->players[0].type.player_size = 0.35; }},
      {"player type.kickable_margin",
       [](WorldState* s) { s->players[0].type.kickable_margin = 0.75; }},
      {"player goalie_moves", [](WorldState* s) { s->players[0].goalie_moves = 1; }},
  };
  for (const Mutation& m : mutations) {
    SCOPED_TRACE(m.name);
    WorldState s = base;
    m.apply(&s);
    ASSERT_FALSE(s == base);
    EXPECT_NE(StateHash(s), h) << "StateHash ignores " << m.name;
  }
}

TEST(WorldStateTest, DerivedAndLogOnlyFieldsDoNotBreakEquality) {
  const Params p;
  const WorldState base = Busy(p, 5);
  WorldState s = base;
  s.players[0].counts.kick = 12;  // .rcg counters only
  (void)s.players[1].BodyUnit();  // fills the derived cache
  EXPECT_TRUE(s == base);
  EXPECT_EQ(StateHash(s), StateHash(base));
}

TEST(WorldStateTest, EqualityIsBitwiseOnDoubles) {
  const Params p;
  WorldState a = Busy(p, 5);
  WorldState b = a;
  a.ball.vel.y = 0.0;
  b.ball.vel.y = -0.0;  // equal as numbers, different bits
  EXPECT_FALSE(a == b);
}

TEST(WorldStateTest, AddPlayerUsesType0FromParamsAndStartStamina) {
  Params p;
  p.player_speed_max = 1.2;
  p.stamina_inc_max = 40.0;
  p.player_decay = 0.5;
  p.inertia_moment = 4.0;
  p.dash_power_rate = 0.007;
  p.player_size = 0.4;
  p.kickable_margin = 0.8;
  p.kick_rand = 0.05;
  p.extra_stamina = 25.0;
  p.effort_init = 0.95;
  p.effort_min = 0.55;
  p.kick_power_rate = 0.03;
  p.stamina_max = 6000.0;
  p.recover_init = 0.9;
  p.stamina_capacity = 100000.0;

  WorldState s = MakeWorld(p, 1);
  EXPECT_EQ(s.AddPlayer(p, Side::kLeft, 4, {1.0, 2.0}, 0.25), 0);
  EXPECT_EQ(s.AddPlayer(p, Side::kRight, 9, {-3.0, 4.0}), 1);
  EXPECT_EQ(s.num_players, 2);

  const Player& a = s.players[0];
  EXPECT_EQ(a.side, Side::kLeft);
  EXPECT_EQ(a.unum, 4);
  EXPECT_FALSE(a.goalie);
  EXPECT_EQ(a.type_id, 0);
  EXPECT_EQ(a.pos, (Vec2{1.0, 2.0}));
  EXPECT_EQ(a.vel, (Vec2{}));
  EXPECT_EQ(a.accel, (Vec2{}));
  EXPECT_EQ(a.body, 0.25);
  EXPECT_EQ(a.body_pending, 0.25);
  EXPECT_EQ(a.neck, 0.0);
  EXPECT_EQ(a.state_bits, kStand);

  const PlayerType& t = a.type;
  EXPECT_TRUE(t == DefaultPlayerType(p));
  EXPECT_EQ(t.player_speed_max, 1.2);
  EXPECT_EQ(t.stamina_inc_max, 40.0);
  EXPECT_EQ(t.player_decay, 0.5);
  EXPECT_EQ(t.inertia_moment, 4.0);
  EXPECT_EQ(t.dash_power_rate, 0.007);
  EXPECT_EQ(t.player_size, 0.4);
  EXPECT_EQ(t.kickable_margin, 0.8);
  EXPECT_EQ(t.kick_rand, 0.05);
  EXPECT_EQ(t.extra_stamina, 25.0);
  EXPECT_EQ(t.effort_max, 0.95);  // type-0 effort_max is effort_init
  EXPECT_EQ(t.effort_min, 0.55);
  EXPECT_EQ(t.kick_power_rate, 0.03);

  // Start-of-half stamina model (PHYSICS.md §8).
  EXPECT_EQ(a.stamina, 6000.0);
  EXPECT_EQ(a.recovery, 0.9);
  EXPECT_EQ(a.effort, 0.95);
  EXPECT_EQ(a.capacity, 100000.0);

  EXPECT_EQ(s.players[1].side, Side::kRight);
  EXPECT_EQ(s.players[1].body, 0.0);
}

TEST(WorldStateTest, AddPlayerWithV19DefaultsMatchesPhysicsTable) {
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {});
  const Player& pl = s.players[0];
  EXPECT_EQ(pl.stamina, 8000.0);
  EXPECT_EQ(pl.recovery, 1.0);
  EXPECT_EQ(pl.effort, 1.0);
  EXPECT_EQ(pl.capacity, 130600.0);
  EXPECT_EQ(pl.type.player_size, 0.3);
  EXPECT_EQ(pl.type.kickable_margin, 0.7);
  EXPECT_EQ(pl.type.player_speed_max, 1.05);
  EXPECT_EQ(pl.type.extra_stamina, 50.0);
}

TEST(WorldStateTest, AddPlayerOverwritesAStaleSlot) {
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {});
  s.players[0].goalie = true;
  s.players[0].stamina = 1.0;
  s.players[0].tackle_cycles_left = 5;
  s.num_players = 0;  // "remove" it
  s.AddPlayer(p, Side::kRight, 2, {3.0, 3.0});
  EXPECT_FALSE(s.players[0].goalie);
  EXPECT_EQ(s.players[0].stamina, 8000.0);
  EXPECT_EQ(s.players[0].tackle_cycles_left, 0);
}

TEST(WorldStateTest, ResetStaminaRestoresStartValues) {
  const Params p;
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, {});
  Player& pl = s.players[0];
  pl.stamina = 12.0;
  pl.recovery = 0.5;
  pl.effort = 0.6;
  pl.capacity = 0.0;
  ResetStamina(p, &pl);
  EXPECT_EQ(pl.stamina, 8000.0);
  EXPECT_EQ(pl.recovery, 1.0);
  EXPECT_EQ(pl.effort, 1.0);
  EXPECT_EQ(pl.capacity, 130600.0);
}

TEST(WorldStateTest, MakeWorldIsAFreshPlayOnWorld) {
  const Params p;
  const WorldState s = MakeWorld(p, 77);
  EXPECT_EQ(s.num_players, 0);
  EXPECT_EQ(s.mode, PlayMode::kPlayOn);
  EXPECT_EQ(s.time, 0);
  EXPECT_EQ(s.cycle, 0);
  EXPECT_EQ(s.score_l, 0);
  EXPECT_EQ(s.score_r, 0);
  EXPECT_EQ(s.ball.pos, (Vec2{}));
  EXPECT_EQ(s.ball.vel, (Vec2{}));
  EXPECT_EQ(s.referee.last_toucher, -1);
  EXPECT_EQ(s.referee.holder, -1);
  EXPECT_TRUE(s.rng == Rng(77));
  // v19 defaults: no wind.
  EXPECT_EQ(s.wind, (Vec2{}));
  EXPECT_EQ(s.wind_rand, 0.0);
}

TEST(WorldStateTest, WindNoneIsZeroWhateverTheOtherWindParams) {
  Params p;
  p.wind_none = true;
  p.wind_random = true;
  p.wind_force = 30.0;
  p.wind_dir = 45.0;
  p.wind_rand = 0.3;
  const WorldState s = MakeWorld(p, 3);
  EXPECT_EQ(s.wind, (Vec2{}));
  EXPECT_EQ(s.wind_rand, 0.0);
  EXPECT_TRUE(s.rng == Rng(3));  // nothing drawn
}

TEST(WorldStateTest, FixedWindIsThePolarVector) {
  Params p;
  p.wind_force = 20.0;
  p.wind_dir = 90.0;
  p.wind_rand = 0.3;
  WorldState s = MakeWorld(p, 3);
  EXPECT_NEAR(s.wind.x, 0.0, 1e-12);
  EXPECT_NEAR(s.wind.y, 20.0, 1e-12);
  EXPECT_EQ(s.wind_rand, 0.3);
  EXPECT_TRUE(s.rng == Rng(3));

  p.wind_force = 10.0;
  p.wind_dir = -135.0;
  s = MakeWorld(p, 3);
  EXPECT_NEAR(s.wind.x, -10.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.wind.y, -10.0 * std::sqrt(0.5), 1e-12);
}

TEST(WorldStateTest, RandomWindIsDrawnInRangeAndSeedDeterministic) {
  Params p;
  p.wind_random = true;
  p.wind_force = 1000.0;  // ignored when random
  p.wind_rand = 9.0;      // ignored when random
  double min_force = 1e9, max_force = -1.0, min_rand = 1e9, max_rand = -1.0;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    const WorldState s = MakeWorld(p, seed);
    const double force = s.wind.R();
    ASSERT_GE(force, 0.0);
    ASSERT_LE(force, 100.0 + 1e-9);
    ASSERT_GE(s.wind_rand, 0.0);
    ASSERT_LE(s.wind_rand, 0.5);
    min_force = std::fmin(min_force, force);
    max_force = std::fmax(max_force, force);
    min_rand = std::fmin(min_rand, s.wind_rand);
    max_rand = std::fmax(max_rand, s.wind_rand);
    // The draws come from the world's generator, which has moved on.
    ASSERT_FALSE(s.rng == Rng(seed));
    // Same seed, same wind.
    const WorldState again = MakeWorld(p, seed);
    ASSERT_EQ(again.wind, s.wind);
    ASSERT_EQ(again.wind_rand, s.wind_rand);
  }
  // 200 uniform draws spread over most of the ranges.
  EXPECT_LT(min_force, 10.0);
  EXPECT_GT(max_force, 90.0);
  EXPECT_LT(min_rand, 0.05);
  EXPECT_GT(max_rand, 0.45);
}

}  // namespace
}  // namespace stormer::sim
