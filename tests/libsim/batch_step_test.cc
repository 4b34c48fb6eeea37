// Tests of libsim/batch_step.cc: Load/Store round trips, and StepBatch bit-identical to Step per
// world (StateHash and every StepEvents field after every step) for the test scenes with mixed
// commands, and for 10^5 random (state, command) pairs near and far from the posts and each
// other, noise and referee on and off. The trace replays are in tests/libsim/trace.
#include "libsim/batch_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "libsim/scenario.h"
#include "libsim/step.h"

namespace stormer::sim {
namespace {

const StepOptions kOptionSets[] = {
    {.noise = true, .referee = true},
    {.noise = true, .referee = false},
    {.noise = false, .referee = true},
    {.noise = false, .referee = false},
};

std::string Name(const StepOptions& o) {
  return std::string(o.noise ? "noise" : "no noise") + ", " +
         (o.referee ? "referee" : "no referee");
}

// Every StepEvents field, bit for bit where it is a double.
void ExpectSameEvents(const StepEvents& a, const StepEvents& b, const std::string& where) {
  EXPECT_EQ(std::bit_cast<uint64_t>(a.ball_vel_after_accel.x),
            std::bit_cast<uint64_t>(b.ball_vel_after_accel.x))
      << where;
  EXPECT_EQ(std::bit_cast<uint64_t>(a.ball_vel_after_accel.y),
            std::bit_cast<uint64_t>(b.ball_vel_after_accel.y))
      << where;
  EXPECT_EQ(a.ball_accelerated, b.ball_accelerated) << where;
  EXPECT_EQ(a.kicks, b.kicks) << where;
  EXPECT_EQ(a.ball_collided, b.ball_collided) << where;
  EXPECT_EQ(a.post_collision, b.post_collision) << where;
  EXPECT_EQ(a.goal_l, b.goal_l) << where;
  EXPECT_EQ(a.goal_r, b.goal_r) << where;
  EXPECT_EQ(a.ball_out, b.ball_out) << where;
  EXPECT_EQ(a.mode_changed, b.mode_changed) << where;
  EXPECT_EQ(a.drop_ball, b.drop_ball) << where;
}

bool SameCounts(const WorldState& a, const WorldState& b) {
  for (int i = 0; i < a.num_players; ++i) {
    const CommandCounts& x = a.players[i].counts;
    const CommandCounts& y = b.players[i].counts;
    if (x.kick != y.kick || x.dash != y.dash || x.turn != y.turn || x.catch_ != y.catch_ ||
        x.move != y.move || x.turn_neck != y.turn_neck || x.tackle != y.tackle) {
      return false;
    }
  }
  return true;
}

// A random command of the mix the tests use: forward, omni-directional and negative dashes,
// two-legged dashes, turns, kicks (towards the goal when kickable, else random), turn_neck on
// top, and a few tackles, catches and moves that only Step takes.
Command RandomCommand(const Params& p, const WorldState& s, int i, Rng* g) {
  const double u = g->Uniform01();
  Command c;
  if (u < 0.25) {
    c = ChaseBallCommand(p, s, i);
  } else if (u < 0.45) {
    c = Command::Dash(g->Uniform(0, 100));
  } else if (u < 0.55) {
    c = Command::Dash(g->Uniform(-100, 100), g->Uniform(-180, 180));
  } else if (u < 0.58) {
    c = Command::DashLegs({g->Bernoulli(0.8), g->Uniform(-100, 100), g->Uniform(-180, 180)},
                          {g->Bernoulli(0.8), g->Uniform(-100, 100), g->Uniform(-180, 180)});
  } else if (u < 0.72) {
    c = Command::Turn(g->Uniform(-180, 180));
  } else if (u < 0.86) {
    c = Command::Kick(g->Uniform(-100, 100), g->Uniform(-180, 180));
  } else if (u < 0.96) {
    c = Command::None();
  } else if (u < 0.975) {
    c = Command::Tackle(g->Uniform(-180, 180));
  } else if (u < 0.99) {
    c = Command::Catch(g->Uniform(-180, 180));
  } else {
    c = Command::Move(g->Uniform(-50, 50), g->Uniform(-30, 30));
  }
  if (g->Bernoulli(0.2)) c.WithTurnNeck(g->Uniform(-180, 180));
  return c;
}

WorldState KickedOff11v11(const Params& p, uint64_t seed) {
  WorldState s = Make11v11World(p, seed);
  s.mode = PlayMode::kPlayOn;
  return s;
}

WorldState Busy2v2(const Params& p, uint64_t seed) {
  WorldState s = Make2v2World(p, seed);
  Rng g(seed, 7);
  for (int i = 0; i < s.num_players; ++i) {
    Player& pl = s.players[i];
    pl.vel = {g.Uniform(-0.5, 0.5), g.Uniform(-0.5, 0.5)};
    pl.body = g.Uniform(-kPi, kPi);
    pl.body_pending = pl.body;
    pl.neck = Deg2Rad(g.Uniform(-90, 90));
    pl.neck_pending = pl.neck;
    pl.stamina = g.Uniform(0, 8000);
    pl.counts.kick = i + 3;
    (void)pl.BodyUnit();
  }
  s.ball.vel = {g.Uniform(-2, 2), g.Uniform(-2, 2)};
  s.ball.accel = {0.1, -0.0};
  s.time = 17;
  s.cycle = 23;
  s.score_l = 2;
  s.referee.last_toucher = 1;
  s.referee.stuck_cycles = 5;
  s.players[2].tackle_cycles_left = 3;
  s.players[1].goalie = true;
  s.players[1].catch_ban_left = 4;
  return s;
}

TEST(BatchStepTest, LoadStoreRoundTripsExactly) {
  const Params p;
  std::vector<WorldState> worlds = {Busy2v2(p, 1), Busy2v2(p, 2), Make2v2World(p, 3),
                                    Busy2v2(p, 4)};
  worlds[3].ball.vel = {-0.0, std::numeric_limits<double>::quiet_NaN()};
  worlds[3].players[0].body = -0.0;
  worlds[3].mode = PlayMode::kFreeKickR;
  worlds[3].referee.holder = 3;
  WorldBatch batch(5, 4);
  EXPECT_EQ(batch.size(), 5);
  EXPECT_EQ(batch.num_players(), 4);
  for (int i = 0; i < 4; ++i) batch.Load(i, worlds[i]);
  batch.Load(4, worlds[0]);
  batch.Load(0, worlds[1]);  // overwrite: the last Load wins
  const int expect[] = {1, 1, 2, 3, 0};
  for (int i = 0; i < 5; ++i) {
    const WorldState& want = worlds[expect[i]];
    WorldState got;
    batch.Store(i, &got);
    EXPECT_TRUE(got == want) << i;
    EXPECT_EQ(StateHash(got), StateHash(want)) << i;
    EXPECT_TRUE(SameCounts(got, want)) << i;
    EXPECT_EQ(got.wind.x, want.wind.x);
    EXPECT_EQ(got.score_l, want.score_l);
    EXPECT_TRUE(batch.rng(i) == want.rng) << i;
    EXPECT_TRUE(batch.Get(i) == want) << i;
  }
}

// ExportState gives Store's values for every world, after steps on both paths (a goal changes
// the mode and the score through Step itself).
TEST(BatchStepTest, ExportStateGivesWhatStoreGives) {
  const Params p;
  constexpr int kWorlds = 5;
  WorldBatch batch(kWorlds, 4);
  for (int i = 0; i < kWorlds; ++i) batch.Load(i, i == 2 ? Busy2v2(p, 7) : Make2v2World(p, 10 + i));
  WorldState shot = Make2v2World(p, 30);
  shot.ball.pos = {51.0, 0.0};
  shot.ball.vel = {2.0, 0.0};
  batch.Load(4, shot);
  std::vector<double> ball(kWorlds * WorldBatch::kBallValues);
  std::vector<double> players(kWorlds * 4 * WorldBatch::kPlayerValues);
  std::vector<int32_t> clock(kWorlds * WorldBatch::kClockValues);
  std::vector<Command> commands(kWorlds * 4, Command::Dash(80, 30));
  for (int t = 0; t < 4; ++t) {
    batch.ExportState(ball, players, clock);
    for (int w = 0; w < kWorlds; ++w) {
      const WorldState s = batch.Get(w);
      const double* b = &ball[w * WorldBatch::kBallValues];
      EXPECT_EQ(b[0], s.ball.pos.x);
      EXPECT_EQ(b[1], s.ball.pos.y);
      EXPECT_EQ(b[2], s.ball.vel.x);
      EXPECT_EQ(b[3], s.ball.vel.y);
      for (int k = 0; k < 4; ++k) {
        const double* o = &players[(w * 4 + k) * WorldBatch::kPlayerValues];
        const Player& pl = s.players[k];
        const double want[] = {pl.pos.x, pl.pos.y, pl.vel.x,  pl.vel.y,
                               pl.body,  pl.neck,  pl.stamina};
        for (int v = 0; v < WorldBatch::kPlayerValues; ++v) EXPECT_EQ(o[v], want[v]) << w << k << v;
      }
      const int32_t* c = &clock[w * WorldBatch::kClockValues];
      EXPECT_EQ(c[0], s.time);
      EXPECT_EQ(c[1], static_cast<int32_t>(s.mode));
      EXPECT_EQ(c[2], s.score_l);
      EXPECT_EQ(c[3], s.score_r);
    }
    StepBatch(p, &batch, commands);
  }
  EXPECT_EQ(clock[4 * WorldBatch::kClockValues + 2], 1);  // the shot went in
  std::vector<double> short_ball(3);
  EXPECT_THROW(batch.ExportState(short_ball, {}, {}), std::invalid_argument);
  batch.ExportState({}, {}, clock);  // empty spans are skipped
}

TEST(BatchStepTest, LoadChecksThePlayerCountAndIndex) {
  const Params p;
  WorldBatch batch(2, 4);
  EXPECT_THROW(batch.Load(0, Make1v0World(p, 1)), std::invalid_argument);
  EXPECT_THROW(batch.Load(2, Make2v2World(p, 1)), std::out_of_range);
  EXPECT_THROW(batch.Load(-1, Make2v2World(p, 1)), std::out_of_range);
  WorldState s;
  EXPECT_THROW(batch.Store(2, &s), std::out_of_range);
  EXPECT_THROW(WorldBatch(1, WorldState::kMaxPlayers + 1), std::invalid_argument);
  const std::vector<Command> too_few(3);
  EXPECT_THROW(StepBatch(p, &batch, too_few), std::invalid_argument);
}

TEST(BatchStepTest, EmptyBatchesStep) {
  const Params p;
  WorldBatch none(0, 4);
  EXPECT_EQ(StepBatch(p, &none, {}).fast, 0);
  WorldBatch nobody(3, 0);
  for (int i = 0; i < 3; ++i) {
    WorldState s = MakeWorld(p, i + 1);
    s.ball.vel = {1.0, 0.5};
    nobody.Load(i, s);
  }
  StepEvents ev[3];
  StepBatch(p, &nobody, {}, {}, ev);
  for (int i = 0; i < 3; ++i) {
    WorldState s = MakeWorld(p, i + 1);
    s.ball.vel = {1.0, 0.5};
    const StepEvents want = Step(p, &s, {});
    EXPECT_EQ(StateHash(nobody.Get(i)), StateHash(s));
    ExpectSameEvents(ev[i], want, "world " + std::to_string(i));
  }
}

struct Scene {
  const char* name;
  WorldState (*make)(const Params&, uint64_t);
};

// Steps `worlds` in a batch and one by one with Step, `cycles` times, with the same commands,
// and compares every world after every step. Returns the fraction of fast world-cycles.
double RunLockstep(const Params& p, const StepOptions& opt, std::vector<WorldState> worlds,
                   int cycles, uint64_t command_seed, const std::string& what) {
  const int n = static_cast<int>(worlds.size());
  const int np = worlds[0].num_players;
  WorldBatch batch(n, np);
  for (int w = 0; w < n; ++w) batch.Load(w, worlds[w]);
  Rng g(command_seed, 3);
  std::vector<Command> commands(static_cast<size_t>(n) * np);
  std::vector<StepEvents> events(n);
  long long fast = 0;
  int failures = 0;
  for (int t = 0; t < cycles && failures < 5; ++t) {
    for (int w = 0; w < n; ++w) {
      for (int k = 0; k < np; ++k) commands[w * np + k] = RandomCommand(p, worlds[w], k, &g);
    }
    fast += StepBatch(p, &batch, commands, opt, events.data()).fast;
    for (int w = 0; w < n; ++w) {
      const StepEvents want =
          Step(p, &worlds[w], std::span<const Command>(commands.data() + w * np, np), opt);
      const WorldState got = batch.Get(w);
      const std::string where = what + ", world " + std::to_string(w) + ", cycle " +
                                std::to_string(t) + " (" + Name(opt) + ")";
      if (StateHash(got) != StateHash(worlds[w]) || !(got == worlds[w]) ||
          !SameCounts(got, worlds[w])) {
        ADD_FAILURE() << "state differs: " << where;
        ++failures;
        // Continue from the scalar state so that one difference is reported once.
        batch.Load(w, worlds[w]);
      }
      ExpectSameEvents(events[w], want, where);
    }
  }
  return static_cast<double>(fast) / (static_cast<double>(n) * cycles);
}

TEST(BatchStepTest, SameAsStepForTheTestScenes) {
  const Scene scenes[] = {{"1v0", Make1v0World},
                          {"2v2", Make2v2World},
                          {"11v11 kicked off", KickedOff11v11},
                          {"11v11 before kick-off", Make11v11World}};
  const Params params[] = {Params{}, LoadPreset("paper")};
  for (const Params& p : params) {
    for (const Scene& scene : scenes) {
      const bool big = scene.make == KickedOff11v11 || scene.make == Make11v11World;
      for (const StepOptions& opt : kOptionSets) {
        std::vector<WorldState> worlds;
        for (uint64_t seed = 1; seed <= (big ? 4u : 12u); ++seed) {
          worlds.push_back(scene.make(p, seed));
        }
        const double fast = RunLockstep(p, opt, worlds, big ? 150 : 300, 11, scene.name);
        // The fast path is really exercised (22 players rarely have all-common cycles: the
        // mix has 4% tackles, catches and moves, and players chasing the ball collide).
        if (scene.make != Make11v11World) {
          EXPECT_GT(fast, big ? 0.02 : 0.3) << scene.name << " (" << Name(opt) << ")";
        }
      }
    }
  }
}

// Params that switch on what the defaults leave off: per-team noise factors, slowness on top,
// unlimited capacity, a dash angle step, wind.
Params Unusual(bool wind) {
  Params p;
  p.team_actuator_noise = true;
  p.prand_factor_l = 1.5;
  p.prand_factor_r = 0.5;
  p.kick_rand_factor_l = 2.0;
  p.kick_rand_factor_r = 0.0;
  p.slowness_on_top_for_left_team = 0.8;
  p.slowness_on_top_for_right_team = 1.2;
  p.stamina_capacity = -1.0;
  p.dash_angle_step = 45.0;
  if (wind) {
    p.wind_force = 30.0;
    p.wind_dir = 70.0;
    p.wind_rand = 0.2;
  }
  return p;
}

TEST(BatchStepTest, SameAsStepWithUnusualParams) {
  for (bool wind : {false, true}) {
    const Params p = Unusual(wind);
    for (const StepOptions& opt : kOptionSets) {
      std::vector<WorldState> worlds;
      for (uint64_t seed = 1; seed <= 8; ++seed) worlds.push_back(Make2v2World(p, seed));
      const double fast = RunLockstep(p, opt, worlds, 200, 5, wind ? "windy 2v2" : "2v2");
      if (!wind) {
        EXPECT_GT(fast, 0.3);
      }
    }
  }
}

// A random world of n players: positions anywhere, often near the goal posts or next to
// another object, random or exactly zero velocities and pending accelerations, bodies beyond
// +-2 pi and signed zeros, every stamina level, now and then another play mode, a tackle lock
// or a held ball.
WorldState RandomWorld(const Params& p, int n, Rng* g) {
  WorldState s = MakeWorld(p, g->NextU64());
  auto spot = [&]() -> Vec2 {
    const double u = g->Uniform01();
    if (u < 0.3) {  // near a post
      const double sx = g->Bernoulli(0.5) ? 1.0 : -1.0;
      const double sy = g->Bernoulli(0.5) ? 1.0 : -1.0;
      return {sx * (kPitchHalfLength + g->Uniform(-2.0, 1.0)),
              sy * (0.5 * p.goal_width + g->Uniform(-1.5, 1.5))};
    }
    if (u < 0.4) {  // near a line
      return {g->Uniform(-kPitchHalfLength, kPitchHalfLength),
              (g->Bernoulli(0.5) ? 1.0 : -1.0) * (kPitchHalfWidth + g->Uniform(-1.0, 0.5))};
    }
    return {g->Uniform(-50, 50), g->Uniform(-32, 32)};
  };
  auto vel = [&](double scale) -> Vec2 {
    if (g->Bernoulli(0.2)) return {g->Bernoulli(0.5) ? 0.0 : -0.0, 0.0};
    return {g->Uniform(-scale, scale), g->Uniform(-scale, scale)};
  };
  s.ball.pos = spot();
  s.ball.vel = vel(3.0);
  if (g->Bernoulli(0.1)) s.ball.accel = {g->Uniform(-1, 1), g->Uniform(-1, 1)};
  for (int i = 0; i < n; ++i) {
    Vec2 pos = spot();
    if (g->Bernoulli(0.3)) pos = s.ball.pos + Vec2{g->Uniform(-1.2, 1.2), g->Uniform(-1.2, 1.2)};
    if (i > 0 && g->Bernoulli(0.15)) {
      pos = s.players[i - 1].pos + Vec2{g->Uniform(-1.0, 1.0), g->Uniform(-1.0, 1.0)};
    }
    const int k = s.AddPlayer(p, g->Bernoulli(0.5) ? Side::kLeft : Side::kRight, i + 1, pos,
                              g->Uniform(-kPi, kPi));
    Player& pl = s.players[k];
    pl.goalie = g->Bernoulli(0.2);
    pl.vel = vel(1.2);
    if (g->Bernoulli(0.1)) pl.accel = {g->Uniform(-1, 1), g->Uniform(-1, 1)};
    const double b = g->Uniform01();
    if (b < 0.1) pl.body = g->Uniform(-20.0, 20.0);
    if (b > 0.95) pl.body = -0.0;
    pl.body_pending = pl.body;
    if (g->Bernoulli(0.5)) (void)pl.BodyUnit();
    pl.neck = Deg2Rad(g->Uniform(-90, 90));
    pl.stamina = g->Bernoulli(0.3) ? g->Uniform(0, 200) : g->Uniform(0, p.stamina_max);
    pl.effort = g->Uniform(pl.type.effort_min, pl.type.effort_max);
    pl.recovery = g->Uniform(p.recover_min, 1.0);
    // Exactly on the stamina model's thresholds and bounds now and then.
    const double edge = g->Uniform01();
    if (edge < 0.05) pl.stamina = p.recover_dec_thr * p.stamina_max;
    if (edge > 0.95) pl.stamina = p.effort_dec_thr * p.stamina_max;
    if (edge > 0.05 && edge < 0.1) pl.stamina = p.effort_inc_thr * p.stamina_max;
    if (g->Bernoulli(0.1)) pl.effort = g->Bernoulli(0.5) ? pl.type.effort_min : pl.type.effort_max;
    if (g->Bernoulli(0.1)) pl.recovery = p.recover_min;
    pl.capacity = g->Bernoulli(0.1) ? 0.0 : g->Uniform(0, p.stamina_capacity);
    if (g->Bernoulli(0.05)) pl.tackle_cycles_left = 1 + static_cast<int>(g->Uniform(0, 9));
    pl.catch_ban_left = g->Bernoulli(0.1) ? 2 : 0;
  }
  const double m = g->Uniform01();
  if (m < 0.05) {
    s.mode = PlayMode::kKickInL;
  } else if (m < 0.08) {
    s.mode = PlayMode::kBeforeKickOff;
  } else if (m < 0.1 && n > 0) {
    s.mode = PlayMode::kFreeKickL;
    s.referee.holder = 0;
  }
  s.referee.prev_ball_pos = s.ball.pos + Vec2{g->Uniform(-1, 1), g->Uniform(-1, 1)};
  s.referee.stuck_ref = s.ball.pos + Vec2{g->Uniform(-3, 3), g->Uniform(-3, 3)};
  s.referee.stuck_cycles = g->Bernoulli(0.05) ? p.drop_ball_time - 1 : 0;
  s.referee.last_toucher = n > 0 ? static_cast<int>(g->Uniform(-1, n)) : -1;
  return s;
}

uint64_t Mix(uint64_t h, uint64_t v) { return (h ^ v) * 0x100000001B3ULL; }

uint64_t EventsHash(const StepEvents& e) {
  uint64_t h = 0xCBF29CE484222325ULL;
  h = Mix(h, std::bit_cast<uint64_t>(e.ball_vel_after_accel.x));
  h = Mix(h, std::bit_cast<uint64_t>(e.ball_vel_after_accel.y));
  h = Mix(h, static_cast<uint64_t>(e.kicks));
  h = Mix(h, (e.ball_accelerated ? 1u : 0u) | (e.ball_collided ? 2u : 0u) |
                 (e.post_collision ? 4u : 0u) | (e.goal_l ? 8u : 0u) | (e.goal_r ? 16u : 0u) |
                 (e.ball_out ? 32u : 0u) | (e.mode_changed ? 64u : 0u));
  return h;
}

// Steps `rounds` x 4 option sets x 250 random (state, commands) pairs once each, by StepBatch
// and by Step, compares every world and returns the fraction of fast world-cycles. Player
// counts run through 0..7, then cycle through 1..22; three parameter sets take turns.
double RandomStatesAgree(int rounds, uint64_t seed) {
  const Params params[] = {Params{}, LoadPreset("paper"), Unusual(true)};
  Rng g(seed, 1);
  uint64_t h_scalar = 0, h_batch = 0;
  long long pairs = 0, fast = 0, mismatches = 0;
  constexpr int kWorlds = 250;
  std::vector<std::unique_ptr<WorldBatch>> batches(WorldState::kMaxPlayers + 1);
  std::vector<WorldState> worlds(kWorlds);
  for (int round = 0; round < rounds; ++round) {
    const Params& p = params[round % 3];
    const int np = round < 8 ? round : 1 + (round * 5) % WorldState::kMaxPlayers;
    if (!batches[np]) batches[np] = std::make_unique<WorldBatch>(kWorlds, np);
    WorldBatch& batch = *batches[np];
    for (const StepOptions& opt : kOptionSets) {
      std::vector<Command> commands(static_cast<size_t>(kWorlds) * np);
      for (int w = 0; w < kWorlds; ++w) {
        worlds[w] = RandomWorld(p, np, &g);
        batch.Load(w, worlds[w]);
        for (int k = 0; k < np; ++k) commands[w * np + k] = RandomCommand(p, worlds[w], k, &g);
      }
      std::vector<StepEvents> events(kWorlds);
      fast += StepBatch(p, &batch, commands, opt, events.data()).fast;
      for (int w = 0; w < kWorlds; ++w) {
        const StepEvents want =
            Step(p, &worlds[w], std::span<const Command>(commands.data() + w * np, np), opt);
        const WorldState got = batch.Get(w);
        h_scalar = Mix(Mix(h_scalar, StateHash(worlds[w])), EventsHash(want));
        h_batch = Mix(Mix(h_batch, StateHash(got)), EventsHash(events[w]));
        if (StateHash(got) != StateHash(worlds[w]) || EventsHash(want) != EventsHash(events[w])) {
          if (++mismatches <= 5) {
            ADD_FAILURE() << "round " << round << " world " << w << " (" << np << " players, "
                          << Name(opt) << ") differs";
          }
        }
        ++pairs;
      }
    }
  }
  EXPECT_EQ(pairs, rounds * 4LL * kWorlds);
  EXPECT_EQ(h_batch, h_scalar);
  EXPECT_EQ(mismatches, 0);
  return static_cast<double>(fast) / static_cast<double>(pairs);
}

TEST(BatchStepTest, SameAsStepForRandomStates) {
  // 10^5 (state, commands) pairs, one step each, then a hash over all results.
  const double fast = RandomStatesAgree(100, 2024);
  // Both paths are exercised.
  EXPECT_GT(fast, 0.1);
  EXPECT_LT(fast, 0.9);
}

// The lane loops exist for 2, 4 and 8 worlds at a time (the CPU decides which run); every
// width that this CPU has gives Step's results.
TEST(BatchStepTest, SameAsStepAtEveryVectorWidth) {
  const int widest = BatchLanes();
  EXPECT_TRUE(widest == 2 || widest == 4 || widest == 8);
  for (int lanes : {2, 4, 8}) {
    if (SetBatchLanes(lanes) != lanes) continue;
    SCOPED_TRACE("lanes " + std::to_string(lanes));
    RandomStatesAgree(12, 77 + lanes);
    const Params p;
    for (const StepOptions& opt : kOptionSets) {
      std::vector<WorldState> worlds;
      for (uint64_t seed = 1; seed <= 13; ++seed) worlds.push_back(Make2v2World(p, seed));
      EXPECT_GT(RunLockstep(p, opt, worlds, 200, lanes, "2v2"), 0.15);
    }
  }
  EXPECT_EQ(SetBatchLanes(0), widest);
  EXPECT_EQ(BatchLanes(), widest);
}

// Steps every world of `worlds` once in a batch and by Step with the same commands and compares.
void ExpectOneStepAgrees(const Params& p, const StepOptions& opt,
                         const std::vector<WorldState>& worlds,
                         const std::vector<Command>& commands, const std::string& what) {
  const int n = static_cast<int>(worlds.size());
  const int np = worlds[0].num_players;
  WorldBatch batch(n, np);
  for (int w = 0; w < n; ++w) batch.Load(w, worlds[w]);
  std::vector<StepEvents> events(n);
  StepBatch(p, &batch, commands, opt, events.data());
  int bad = 0;
  for (int w = 0; w < n && bad < 5; ++w) {
    WorldState want = worlds[w];
    const StepEvents ev =
        Step(p, &want, std::span<const Command>(commands.data() + w * np, np), opt);
    const WorldState got = batch.Get(w);
    if (StateHash(got) != StateHash(want) || EventsHash(ev) != EventsHash(events[w])) {
      ADD_FAILURE() << what << ": world " << w << " differs (" << Name(opt) << ")";
      ++bad;
    }
  }
}

// Balls and players moving near, past, into and out of the four goal posts, from a dense set of
// positions and velocities: the fast path may take only those that Step moves freely.
TEST(BatchStepTest, SameAsStepAroundThePosts) {
  const Params p;
  const double post_y = 0.5 * p.goal_width + kGoalPostRadius;
  const double post_x = kPitchHalfLength - kGoalPostRadius;
  Rng g(99, 4);
  std::vector<WorldState> worlds;
  std::vector<Command> commands;
  for (int i = 0; i < 6000; ++i) {
    WorldState s = MakeWorld(p, 1 + i);
    const Vec2 post{g.Bernoulli(0.5) ? post_x : -post_x, g.Bernoulli(0.5) ? post_y : -post_y};
    auto near = [&](double r) { return post + Vec2{g.Uniform(-r, r), g.Uniform(-r, r)}; };
    auto vel = [&](double v) { return Vec2::Polar(g.Uniform(0, v), g.Uniform(-kPi, kPi)); };
    s.ball.vel = vel(3.0);
    if (i % 2 == 0) {
      s.ball.pos = near(0.8);
    } else {
      // The end of the step within 2 cm of the circle the ball's centre cannot enter.
      const double r = kGoalPostRadius + p.ball_size + g.Uniform(-0.02, 0.02);
      s.ball.pos = post + Vec2::Polar(r, g.Uniform(-kPi, kPi)) - s.ball.vel;
    }
    s.referee.prev_ball_pos = s.ball.pos;
    s.referee.stuck_ref = s.ball.pos;
    // The player stays clear of the ball so that the posts decide.
    const Vec2 pos = s.ball.pos + Vec2::Polar(g.Uniform(3.0, 4.0), g.Uniform(-kPi, kPi));
    s.AddPlayer(p, Side::kLeft, 1, g.Bernoulli(0.5) ? near(1.0) + Vec2{0.0, 3.0} : pos,
                g.Uniform(-kPi, kPi));
    s.players[0].vel = vel(1.0);
    worlds.push_back(s);
    commands.push_back(g.Bernoulli(0.5) ? Command::Dash(100) : Command::None());
  }
  for (const StepOptions& opt : {kOptionSets[1], kOptionSets[3]}) {
    ExpectOneStepAgrees(p, opt, worlds, commands, "near the posts");
  }
}

// Worlds on exact boundaries: at rest exactly at the at-rest limit (with -0.0 components, which
// a moved object loses), stamina exactly at the thresholds, two kicks of exactly equal strength
// (the first kicker stays the last toucher).
TEST(BatchStepTest, SameAsStepOnExactBoundaries) {
  const Params p;
  std::vector<WorldState> worlds;
  std::vector<Command> commands;
  const double limit_ball = kPitchHalfLength - kGoalPostRadius - kGoalPostRadius - p.ball_size;
  const double limit_player = kPitchHalfLength - kGoalPostRadius - kGoalPostRadius - 0.3;
  for (double dx : {0.0, -1e-12, 1e-12}) {
    for (double sx : {1.0, -1.0}) {
      WorldState s = MakeWorld(p, 3);
      s.ball.pos = {sx * (limit_ball + dx), -0.0};
      s.ball.vel = {-0.0, 0.0};
      s.ball.accel = {0.0, -0.0};
      s.AddPlayer(p, Side::kRight, 1, {sx * (limit_player + dx), 20.0});
      s.players[0].accel = {-0.0, -0.0};
      s.players[0].vel = {0.0, -0.0};
      worlds.push_back(s);
      commands.push_back(Command::None());
      worlds.push_back(s);
      commands.push_back(Command::Turn(30));
    }
  }
  for (double level : {p.recover_dec_thr, p.effort_dec_thr, p.effort_inc_thr}) {
    for (double ulp : {-1.0, 0.0, 1.0}) {
      WorldState s = MakeWorld(p, 4);
      s.AddPlayer(p, Side::kLeft, 1, {-10.0, 5.0});
      Player& pl = s.players[0];
      pl.stamina = std::nextafter(level * p.stamina_max, ulp * 1e9);
      if (ulp == 0.0) pl.stamina = level * p.stamina_max;
      pl.effort = pl.type.effort_min + 0.5 * p.effort_dec;
      pl.recovery = p.recover_min + 0.5 * p.recover_dec;
      worlds.push_back(s);
      commands.push_back(Command::None());
      pl.effort = pl.type.effort_max - 0.5 * p.effort_inc;
      worlds.push_back(s);
      commands.push_back(Command::None());
    }
  }
  {
    // Two kickers facing each other across the ball: equal kicks, the first one counts.
    WorldState s = MakeWorld(p, 5);
    s.ball.pos = {10.0, 10.0};
    s.AddPlayer(p, Side::kLeft, 1, {9.5, 10.0}, 0.0);
    s.AddPlayer(p, Side::kRight, 1, {10.5, 10.0}, kPi);
    worlds.push_back(s);
    commands.push_back(Command::Kick(100, 0));
    commands.push_back(Command::Kick(100, 0));
  }
  // Batches hold one player count: one batch per count.
  for (int np : {1, 2}) {
    std::vector<WorldState> ws;
    std::vector<Command> cs;
    size_t c = 0;
    for (const WorldState& s : worlds) {
      if (s.num_players == np) {
        ws.push_back(s);
        cs.insert(cs.end(), commands.begin() + c, commands.begin() + c + np);
      }
      c += s.num_players;
    }
    for (const StepOptions& opt : kOptionSets) ExpectOneStepAgrees(p, opt, ws, cs, "boundary");
  }
}

// Players running over the pitch's margin (the referee places them on its edge; the fast path
// must leave those worlds to Step), ending exactly on it, or staying just inside.
TEST(BatchStepTest, SameAsStepForPlayersRunningOverTheMargin) {
  const Params p;
  const double max_x = kPitchHalfLength + kPitchMargin;
  const double max_y = kPitchHalfWidth + kPitchMargin;
  std::vector<WorldState> worlds;
  std::vector<Command> commands;
  int over = 0;  // worlds whose player ends beyond the margin without the referee
  for (const Vec2 edge :
       {Vec2{0.0, -1.0}, Vec2{0.0, 1.0}, Vec2{1.0, 0.0}, Vec2{-1.0, 0.0}, Vec2{1.0, 1.0}}) {
    for (double inside : {0.05, 0.4, 1.0}) {
      WorldState s = MakeWorld(p, 9);
      s.ball.pos = {0.0, 0.0};
      const Vec2 at = {edge.x == 0.0 ? 20.0 : edge.x * (max_x - inside),
                       edge.y == 0.0 ? -5.0 : edge.y * (max_y - inside)};
      s.AddPlayer(p, Side::kLeft, 1, at, std::atan2(edge.y, edge.x));
      s.players[0].vel = {0.5 * edge.x, 0.5 * edge.y};
      over += inside < 0.5;
      worlds.push_back(s);
      commands.push_back(Command::Dash(100.0));
    }
  }
  {
    WorldState s = MakeWorld(p, 10);  // exactly on the edge, at rest
    s.AddPlayer(p, Side::kRight, 1, {10.0, max_y});
    worlds.push_back(s);
    commands.push_back(Command::None());
  }
  ASSERT_GT(over, 0);
  for (const StepOptions& opt : kOptionSets)
    ExpectOneStepAgrees(p, opt, worlds, commands, "margin");
  WorldState s = worlds[0];  // the first runs over y = -39: placed on it
  Step(p, &s, std::span<const Command>(commands.data(), 1), {.noise = false, .referee = true});
  EXPECT_EQ(s.players[0].pos.y, -max_y);
}

}  // namespace
}  // namespace stormer::sim
