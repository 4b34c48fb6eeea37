// Tests of libsim/model_batch.cc: every batched model successor is the scalar Step's, bit for
// bit (StateHash of the whole successor world and every StepEvents field), over 10^5 random
// (state, command) pairs that exercise the fast path and every fallback.
#include "libsim/model_batch.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "libsim/rng.h"
#include "libsim/scenario.h"
#include "libsim/step.h"

namespace stormer::sim {
namespace {

// A random world around a kicking player: 1-3 players close to each other and to the ball (so
// that kicks are often possible and collisions happen), sometimes near a goal post, random
// velocities, bodies and stamina levels, sometimes a tackle lock, another mode, a goalie
// holding the ball or wind.
WorldState RandomWorld(const Params& params, Rng* rng) {
  WorldState w = MakeWorld(params, rng->NextU64());
  const int players = 1 + static_cast<int>(rng->Uniform01() * 3);
  const bool near_post = rng->Uniform01() < 0.1;
  const Vec2 centre =
      near_post ? Vec2{rng->Uniform01() < 0.5 ? 52.0 : -52.0, rng->Uniform01() < 0.5 ? 7.0 : -7.0}
                : Vec2{rng->Uniform(-40, 40), rng->Uniform(-25, 25)};
  for (int i = 0; i < players; ++i) {
    const Vec2 pos = centre + Vec2{rng->Uniform(-2.5, 2.5), rng->Uniform(-2.5, 2.5)};
    w.AddPlayer(params, i % 2 == 0 ? Side::kLeft : Side::kRight, i + 1, pos,
                rng->Uniform(-kPi, kPi));
    Player& pl = w.players[i];
    pl.vel = Vec2::Polar(rng->Uniform(0.0, 1.2), rng->Uniform(-kPi, kPi));
    if (rng->Uniform01() < 0.2) pl.vel = {};
    pl.stamina = rng->Uniform01() < 0.3 ? rng->Uniform(0.0, 300.0) : rng->Uniform(0.0, 8000.0);
    pl.effort = rng->Uniform(0.6, 1.0);
    pl.recovery = rng->Uniform(0.5, 1.0);
    pl.neck = rng->Uniform(-1.5, 1.5);
    if (rng->Uniform01() < 0.05) pl.tackle_cycles_left = 1 + static_cast<int>(rng->Uniform01() * 5);
    if (rng->Uniform01() < 0.05) pl.catch_ban_left = 2;
    if (i == 1 && rng->Uniform01() < 0.1) pl.goalie = true;
  }
  // The ball: usually within the first player's kickable area, sometimes far, sometimes exactly
  // on him.
  const double u = rng->Uniform01();
  const Vec2 p0 = w.players[0].pos;
  if (u < 0.7) {
    w.ball.pos = p0 + Vec2::Polar(rng->Uniform(0.3, 1.1), rng->Uniform(-kPi, kPi));
  } else if (u < 0.98) {
    w.ball.pos = p0 + Vec2{rng->Uniform(-6, 6), rng->Uniform(-6, 6)};
  } else {
    w.ball.pos = p0;
  }
  w.ball.vel = Vec2::Polar(rng->Uniform(0.0, 2.5), rng->Uniform(-kPi, kPi));
  if (rng->Uniform01() < 0.2) w.ball.vel = {};
  const double m = rng->Uniform01();
  if (m < 0.05) w.mode = PlayMode::kFreeKickL;
  if (m > 0.97 && players > 1) w.referee.holder = 1;
  if (rng->Uniform01() < 0.1) {
    w.wind = {rng->Uniform(-0.5, 0.5), rng->Uniform(-0.5, 0.5)};
    w.wind_rand = rng->Uniform(0.0, 0.3);
  }
  w.time = static_cast<int>(rng->Uniform01() * 3000);
  return w;
}

Command RandomCommand(Rng* rng) {
  const double u = rng->Uniform01();
  Command c;
  if (u < 0.35) {
    c = Command::Kick(rng->Uniform(-120, 120), rng->Uniform(-200, 200));
  } else if (u < 0.55) {
    c = Command::Dash(rng->Uniform(-120, 120));
  } else if (u < 0.65) {
    c = Command::Dash(rng->Uniform(-120, 120), rng->Uniform(-200, 200));
  } else if (u < 0.70) {
    c = Command::DashLegs({rng->Uniform01() < 0.8, rng->Uniform(-100, 100), rng->Uniform(-90, 90)},
                          {rng->Uniform01() < 0.8, rng->Uniform(-100, 100), rng->Uniform(-90, 90)});
  } else if (u < 0.88) {
    c = Command::Turn(rng->Uniform(-200, 200));
  } else if (u < 0.92) {
    c = Command::None();
  } else if (u < 0.94) {
    c = Command::Tackle(rng->Uniform(-180, 180));
  } else if (u < 0.96) {
    c = Command::Catch(rng->Uniform(-90, 90));
  } else if (u < 0.97) {
    c = Command::Move(rng->Uniform(-50, 50), rng->Uniform(-30, 30));
  } else {
    c = Command::Turn(rng->Uniform(-90, 90)).WithTurnNeck(rng->Uniform(-90, 90));
  }
  return c;
}

uint64_t Mix(uint64_t h, uint64_t v) { return (h ^ v) * 0x100000001b3ULL; }

uint64_t Bits(double v) {
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

uint64_t EventsHash(const StepEvents& e) {
  uint64_t h = 0xcbf29ce484222325ULL;
  h = Mix(h, Bits(e.ball_vel_after_accel.x));
  h = Mix(h, Bits(e.ball_vel_after_accel.y));
  h = Mix(h, static_cast<uint64_t>(e.kicks));
  const bool flags[] = {e.ball_accelerated, e.ball_collided, e.post_collision, e.goal_l,
                        e.goal_r,           e.ball_out,      e.mode_changed};
  for (bool f : flags) h = Mix(h, f ? 1 : 0);
  return h;
}

// 2000 random worlds x 50 candidates (a kick grid of shared directions, a turn and dash grid
// and random commands) = 10^5 pairs: batch and scalar successors agree on every world, every
// player, the ball and the events; the hash over all of them is compared too.
TEST(ModelBatch, EqualsScalarStepOn100000RandomStatesAndCommands) {
  const Params params = LoadPreset("v19");
  Rng rng(20261215, 1);
  ModelBatch batch;
  std::vector<Command> commands;
  uint64_t h_scalar = 0, h_batch = 0;
  int fast = 0, total = 0;
  for (int k = 0; k < 2000; ++k) {
    const WorldState s = RandomWorld(params, &rng);
    const int actor = static_cast<int>(rng.Uniform01() * s.num_players);
    commands.clear();
    for (int d = 0; d < 3; ++d) {
      const double dir = rng.Uniform(-180, 180);
      for (int pw = 1; pw <= 5; ++pw) commands.push_back(Command::Kick(20.0 * pw, dir));
    }
    for (int a = 0; a < 5; ++a) commands.push_back(Command::Turn(-180.0 + 90.0 * a));
    for (int a = 0; a < 5; ++a) commands.push_back(Command::Dash(-100.0 + 50.0 * a));
    while (commands.size() < 50) commands.push_back(RandomCommand(&rng));
    // The other players: mostly none, a dash or a turn (the fast path), sometimes anything;
    // sometimes fewer commands than players.
    std::vector<Command> others;
    const int given = rng.Uniform01() < 0.2 ? 0 : s.num_players;
    for (int i = 0; i < given; ++i) {
      const double u = rng.Uniform01();
      others.push_back(u < 0.3   ? Command::None()
                       : u < 0.6 ? Command::Dash(rng.Uniform(-100, 100))
                       : u < 0.9 ? Command::Turn(rng.Uniform(-180, 180))
                                 : RandomCommand(&rng));
    }
    batch.Compute(params, s, actor, commands, others);
    ASSERT_EQ(batch.size(), 50);
    std::vector<Command> step_commands(s.num_players);
    for (int c = 0; c < batch.size(); ++c) {
      WorldState scalar = s;
      step_commands.assign(s.num_players, Command{});
      for (int i = 0; i < static_cast<int>(others.size()); ++i) step_commands[i] = others[i];
      step_commands[actor] = commands[c];
      const StepEvents ev =
          Step(params, &scalar, step_commands, {.noise = false, .referee = false});
      WorldState batched;
      batch.World(c, &batched);
      ASSERT_EQ(StateHash(batched), StateHash(scalar)) << "world " << k << " candidate " << c;
      ASSERT_TRUE(batched == scalar) << "world " << k << " candidate " << c;
      ASSERT_EQ(EventsHash(batch.Events(c)), EventsHash(ev)) << "world " << k << " cand " << c;
      Player pl;
      for (int i = 0; i < s.num_players; ++i) {
        batch.PlayerOf(c, i, &pl);
        WorldState one = scalar;
        one.players[i] = pl;
        ASSERT_EQ(StateHash(one), StateHash(scalar)) << "player " << i;
      }
      batch.Actor(c, &pl);
      WorldState one = scalar;
      one.players[actor] = pl;
      one.ball = batch.BallOf(c);
      ASSERT_EQ(StateHash(one), StateHash(scalar));
      h_scalar = Mix(Mix(h_scalar, StateHash(scalar)), EventsHash(ev));
      h_batch = Mix(Mix(h_batch, StateHash(batched)), EventsHash(batch.Events(c)));
      fast += batch.fast(c) ? 1 : 0;
      ++total;
    }
  }
  EXPECT_EQ(total, 100000);
  EXPECT_EQ(h_batch, h_scalar);
  // The test is about the fast path: most candidates must take it, and some must not.
  EXPECT_GT(fast, total / 2);
  EXPECT_LT(fast, total);
}

// The skills' worlds: one player (and an opponent) in play_on, the fast path's home; a world
// stepped through 200 cycles of grid decisions stays identical whichever way it is computed.
TEST(ModelBatch, FollowsATrajectoryOfGridDecisions) {
  const Params params = LoadPreset("v19");
  WorldState s = Make1v0World(params, 7);
  s.ball.vel = {0.4, 0.1};
  ModelBatch batch;
  std::vector<Command> grid;
  for (int a = 0; a < 100; ++a)
    grid.push_back(Command::Kick(20.0 * (a % 5 + 1), -180.0 + 3.6 * (a / 5) * 5));
  for (int a = 0; a < 36; ++a) grid.push_back(Command::Turn(-180.0 + 10.0 * a));
  for (int a = 0; a < 6; ++a) grid.push_back(Command::Dash(-100.0 + 40.0 * a));
  Rng pick(3, 3);
  int fast = 0;
  for (int t = 0; t < 200; ++t) {
    batch.Compute(params, s, 0, grid);
    const int c = static_cast<int>(pick.Uniform01() * batch.size());
    WorldState scalar = s;
    const Command cmd = grid[c];
    Step(params, &scalar, std::span<const Command>(&cmd, 1), {.noise = false, .referee = false});
    WorldState batched;
    batch.World(c, &batched);
    ASSERT_EQ(StateHash(batched), StateHash(scalar)) << "cycle " << t;
    for (int k = 0; k < batch.size(); ++k) fast += batch.fast(k) ? 1 : 0;
    s = scalar;
    if ((s.ball.pos - s.players[0].pos).R() > 5.0) s.ball.pos = s.players[0].pos + Vec2{0.7, 0.0};
  }
  EXPECT_GT(fast, 200 * static_cast<int>(grid.size()) * 9 / 10);
}

TEST(ModelBatch, RejectsAnActorThatIsNotAPlayer) {
  const Params params = LoadPreset("v19");
  const WorldState s = Make1v0World(params, 1);
  ModelBatch batch;
  const Command c = Command::Turn(10);
  EXPECT_THROW(batch.Compute(params, s, 1, std::span<const Command>(&c, 1)), std::out_of_range);
  EXPECT_THROW(batch.Compute(params, s, -1, std::span<const Command>(&c, 1)), std::out_of_range);
}

}  // namespace
}  // namespace stormer::sim
