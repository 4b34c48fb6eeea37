// Tests of libsim/step.cc: every worked example of PHYSICS.md §14 to its stated digits, the
// §15 invariants, and determinism (golden hash, lockstep copies, seeds).
#include "libsim/step.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <vector>

#include "libsim/scenario.h"

// Counts global allocations in this test executable (for "Step allocates nothing").
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow forms too: otherwise a nothrow new from the library's operator would be freed by
// ours, a pairing AddressSanitizer reports as an alloc-dealloc mismatch.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace stormer::sim {
namespace {

constexpr double kTol = 1e-6;
const StepOptions kExact{.noise = false, .referee = false};

Params Quiet() {
  Params p;
  p.ball_rand = 0.0;
  p.player_rand = 0.0;
  p.kick_rand = 0.0;
  return p;
}

// A world with one left player at `pos` facing `body_deg`, and the ball.
WorldState OnePlayer(const Params& p, Vec2 pos, double body_deg, Vec2 ball, Vec2 ball_vel) {
  WorldState s = MakeWorld(p, 1);
  s.AddPlayer(p, Side::kLeft, 1, pos, Deg2Rad(body_deg));
  s.ball.pos = ball;
  s.ball.vel = ball_vel;
  s.referee.prev_ball_pos = ball;
  return s;
}

StepEvents StepOne(const Params& p, WorldState* s, const Command& c,
                   const StepOptions& o = kExact) {
  return Step(p, s, std::span<const Command>(&c, 1), o);
}

void ExpectVec(Vec2 v, double x, double y, double tol = kTol) {
  EXPECT_NEAR(v.x, x, tol);
  EXPECT_NEAR(v.y, y, tol);
}

TEST(StepTest, Example14_1KickDeadAhead) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {0, 0}, 0, {0.5, 0}, {0, 0});
  EXPECT_NEAR(KickAccel(p, s, 0, 100, 0).x, 2.5891071, kTol);
  const StepEvents ev = StepOne(p, &s, Command::Kick(100, 0));
  ExpectVec(ev.ball_vel_after_accel, 2.5891071, 0);
  ExpectVec(s.ball.pos, 3.0891071, 0);
  ExpectVec(s.ball.vel, 2.4337607, 0);
  StepOne(p, &s, Command::None());
  ExpectVec(s.ball.pos, 5.5228678, 0);
  ExpectVec(s.ball.vel, 2.2877350, 0);
  EXPECT_EQ(s.players[0].state_bits, kStand);
  for (int i = 0; i < 400; ++i) StepOne(p, &s, Command::None());
  EXPECT_NEAR(s.ball.pos.x, 43.6518, 1e-4);  // rest point 0.5 + 2.5891071/0.06
}

TEST(StepTest, Example14_2KickSpeedClamp) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {10, -5}, 90, {10.6, -5}, {1.0, 0});
  EXPECT_NEAR(KickAccel(p, s, 0, 100, -90).x, 2.1551786, kTol);
  StepOne(p, &s, Command::Kick(100, -90));
  ExpectVec(s.ball.pos, 13.6, -5);
  ExpectVec(s.ball.vel, 2.82, 0);
}

TEST(StepTest, Example14_3StopBall) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {0, 0}, 0, {0.7, 0}, {1.2, 0.5});
  StepOne(p, &s, Command::Kick(54.2514, -157.38));
  ExpectVec(s.ball.pos, 0.7, 0, 1e-4);
  EXPECT_LT(s.ball.vel.R(), 1e-4);
}

TEST(StepTest, Example14_4ForwardDash) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {0, 0}, 0, {50, -37}, {0, 0});
  const double pos[] = {0.6, 1.44, 2.376, 3.3504};
  const double vel[] = {0.24, 0.336, 0.3744, 0.38976};
  const double stamina[] = {7945, 7890, 7835, 7780};
  const double capacity[] = {130555, 130510, 130465, 130420};
  for (int c = 0; c < 4; ++c) {
    StepOne(p, &s, Command::Dash(100));
    ExpectVec(s.players[0].pos, pos[c], 0);
    ExpectVec(s.players[0].vel, vel[c], 0);
    EXPECT_NEAR(s.players[0].stamina, stamina[c], kTol);
    EXPECT_NEAR(s.players[0].capacity, capacity[c], kTol);
  }
}

struct OmniCase {
  Command command;
  Vec2 pos, vel;
  double stamina_cost;
  double body_turn_rad;
};

TEST(StepTest, Example14_5OmniDashes) {
  const Params p = Quiet();
  const std::vector<OmniCase> cases = {
      {Command::Dash(100, 45), {0.2969848, 0.2969848}, {0.1187939, 0.1187939}, 100, 0},
      {Command::Dash(100, 90), {0, 0.24}, {0, 0.096}, 100, 0},
      {Command::Dash(100, 135), {-0.2333452, 0.2333452}, {-0.0933381, 0.0933381}, 100, 0},
      {Command::Dash(100, 180), {-0.42, 0}, {-0.168, 0}, 100, 0},
      {Command::Dash(-100), {0, 0}, {0, 0}, 0, 0},
      {Command::DashLegs({true, 100, 0}, {}), {0.3, 0}, {0.12, 0}, 50, 1.0},
      {Command::DashLegs({}, {true, 100, 0}), {0.3, 0}, {0.12, 0}, 50, 0},
  };
  for (const OmniCase& c : cases) {
    SCOPED_TRACE(FormatCommand(c.command));
    WorldState s = OnePlayer(p, {0, 0}, 0, {50, -37}, {0, 0});
    StepOne(p, &s, c.command);
    ExpectVec(s.players[0].pos, c.pos.x, c.pos.y);
    ExpectVec(s.players[0].vel, c.vel.x, c.vel.y);
    // Stamina after the dash, before the recovery increment of 45.
    EXPECT_NEAR(s.players[0].stamina, std::min(8000.0, 8000 - c.stamina_cost + 45), kTol);
    EXPECT_NEAR(s.players[0].body, c.body_turn_rad, kTol);
  }
}

TEST(StepTest, Example14_5LeftLegRotationNoise) {
  const Params p;  // player_rand 0.1: rotation 1.0 rad x U[0.9, 1.1]
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    WorldState s = OnePlayer(p, {0, 0}, 0, {50, -37}, {0, 0});
    s.rng.Seed(seed);
    StepOne(p, &s, Command::DashLegs({true, 100, 0}, {}), {.noise = true, .referee = false});
    EXPECT_GE(s.players[0].body, 0.9 - 1e-12);
    EXPECT_LE(s.players[0].body, 1.1 + 1e-12);
  }
}

TEST(StepTest, Example14_6Turns) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {0, 0}, 0, {50, -37}, {0, 0});
  StepOne(p, &s, Command::Turn(60));
  EXPECT_NEAR(Rad2Deg(s.players[0].body), 60.0, kTol);

  s = OnePlayer(p, {0, 0}, 0, {50, -37}, {0, 0});
  s.players[0].vel = {0.3, 0.4};
  StepOne(p, &s, Command::Turn(90));
  EXPECT_NEAR(Rad2Deg(s.players[0].body), 25.714286, kTol);

  s = OnePlayer(p, {0, 0}, 0, {50, -37}, {0, 0});
  StepOne(p, &s, Command::Dash(100));
  StepOne(p, &s, Command::Turn(180));
  EXPECT_NEAR(Rad2Deg(s.players[0].body), 81.818182, kTol);

  // Noisy turn at rest: 60 deg x U[0.9, 1.1].
  const Params noisy;
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    s = OnePlayer(noisy, {0, 0}, 0, {50, -37}, {0, 0});
    s.rng.Seed(seed);
    StepOne(noisy, &s, Command::Turn(60), {.noise = true, .referee = false});
    EXPECT_GE(Rad2Deg(s.players[0].body), 54.0 - 1e-9);
    EXPECT_LE(Rad2Deg(s.players[0].body), 66.0 + 1e-9);
  }
}

TEST(StepTest, Example14_7ExhaustedDash) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {0, 0}, 0, {50, -37}, {0, 0});
  s.players[0].stamina = 0;
  s.players[0].effort = 0.6;
  StepOne(p, &s, Command::Dash(100));
  // push 0.21 along the body, body turned by -0.1 rad; the motion uses the new body only for
  // the next cycle (dash direction = committed body).
  ExpectVec(s.players[0].pos, 0.21, 0);
  EXPECT_NEAR(s.players[0].body, -0.1, kTol);
  // max(0, 0 - 50), then R drops to 0.998 (S <= 2400) and adds 0.998 * 45.
  EXPECT_NEAR(s.players[0].stamina, 44.91, kTol);
}

TEST(StepTest, Example14_8StaminaThresholds) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {0, 0}, 0, {50, -37}, {0, 0});
  for (int n = 1; n <= 100; ++n) {
    StepOne(p, &s, Command::Dash(100));
    ASSERT_NEAR(s.players[0].stamina, 8000 - 55.0 * n, kTol) << "cycle " << n;
    // Keep the player from running away (stamina does not depend on position).
    s.players[0].pos = {0, 0};
  }
  StepOne(p, &s, Command::Dash(100));
  EXPECT_NEAR(s.players[0].recovery, 0.998, kTol);
  EXPECT_NEAR(s.players[0].effort, 0.995, kTol);
  EXPECT_NEAR(s.players[0].stamina, 2444.91, kTol);
}

TEST(StepTest, Example14_9BallPlayerCollision) {
  // Set up the post-motion state of the example directly: player (0,0) moving (1,0) so that
  // after decay it has (0.4, 0); ball arriving at (0.2, 0) with decayed velocity (1, 0).
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {-1.0, 0}, 0, {0.2 - 1.0 / 0.94, 0}, {1.0 / 0.94, 0});
  s.players[0].vel = {1.0, 0};
  StepOne(p, &s, Command::None());
  ExpectVec(s.ball.pos, 0.2925, 0);
  ExpectVec(s.players[0].pos, -0.0925, 0);
  ExpectVec(s.ball.vel, -0.1, 0);
  ExpectVec(s.players[0].vel, -0.04, 0);
  EXPECT_EQ(s.players[0].state_bits, kStand | kBallToPlayer | kBallCollide);

  // Outside play_on the ball stays and the player is pushed off it.
  WorldState t = OnePlayer(p, {-1.0, 0}, 0, {0.2 - 1.0 / 0.94, 0}, {1.0 / 0.94, 0});
  t.players[0].vel = {1.0, 0};
  t.mode = PlayMode::kFreeKickL;
  StepOne(p, &t, Command::None());
  ExpectVec(t.ball.pos, 0.2, 0);
  ExpectVec(t.players[0].pos, -0.185, 0);
}

TEST(StepTest, Example14_10GoalAndKickOff) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {45, 0}, 0, {51.0, 2.0}, {2.0, 0.5});
  s.time = 100;
  const StepOptions ref{.noise = false, .referee = true};
  const StepEvents g = StepOne(p, &s, Command::None(), ref);
  EXPECT_TRUE(g.goal_l);
  EXPECT_EQ(s.mode, PlayMode::kAfterGoalL);
  EXPECT_EQ(s.score_l, 1);
  ExpectVec(s.ball.pos, 53.0, 2.5);
  ExpectVec(s.ball.vel, 0, 0);
  const int t_goal = s.time;
  ExpectVec(s.players[0].pos, 45, 0);
  for (int k = 1; k <= 50; ++k) {
    StepOne(p, &s, Command::None(), ref);
    ASSERT_EQ(s.time, t_goal) << k;
    ASSERT_EQ(s.mode, PlayMode::kAfterGoalL) << k;
    EXPECT_NEAR((s.players[0].pos - s.ball.pos).R(), 9.45001, 1e-5);
  }
  ExpectVec(s.players[0].pos, 43.9802, -0.318702, 1e-4);
  StepOne(p, &s, Command::None(), ref);
  EXPECT_EQ(s.mode, PlayMode::kKickOffR);
  EXPECT_EQ(s.time, t_goal + 1);
  ExpectVec(s.ball.pos, 0, 0);
  ExpectVec(s.players[0].pos, -6.47722, -6.88100, 1e-5);
  StepOne(p, &s, Command::None(), ref);
  EXPECT_EQ(s.time, t_goal + 2);
  EXPECT_NEAR(s.players[0].pos.R(), 9.45001, 1e-6);
}

TEST(StepTest, GoalLineOutsideGoalGivesGoalKick) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {46, 10}, 0, {52.0, 10.0}, {1.0, 0.2});
  const StepOptions ref{.noise = false, .referee = true};
  StepOne(p, &s, Command::None(), ref);
  EXPECT_EQ(s.mode, PlayMode::kGoalKickR);
  ExpectVec(s.ball.pos, 47.0, 9.16);
  ExpectVec(s.players[0].pos, 39.7641, 15.2382, 1e-4);
  StepOne(p, &s, Command::None(), ref);
  ExpectVec(s.players[0].pos, 35.7, 15.2382, 1e-4);
}

// Found by the soak run (libsim/soak.h): a move to NaN put NaN into the world, and one to
// 1e308 put the player where distances overflow. A non-finite target is no move; a finite one
// is clamped onto the pitch and its margin (mirrored for the right team as usual).
TEST(StepTest, MoveIgnoresNonFiniteTargetsAndClampsOthersToTheMargin) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {-10, 0}, 0, {0, 0}, {0, 0});
  s.AddPlayer(p, Side::kRight, 1, {10, 0}, kPi);
  s.mode = PlayMode::kBeforeKickOff;
  auto step = [&](const Command& left, const Command& right) {
    const Command c[2] = {left, right};
    Step(p, &s, std::span<const Command>(c, 2), kExact);
  };
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  step(Command::Move(nan, 3.0), Command::Move(4.0, inf));
  ExpectVec(s.players[0].pos, -10, 0, 0.0);
  ExpectVec(s.players[1].pos, 10, 0, 0.0);
  EXPECT_EQ(s.players[0].counts.move, 0);
  EXPECT_EQ(s.players[1].counts.move, 0);
  step(Command::Move(1e308, -1e308), Command::Move(-1e300, 2.0));
  ExpectVec(s.players[0].pos, 57.5, -39, 0.0);
  ExpectVec(s.players[1].pos, 57.5, -2, 0.0);  // right team: (-x, -y)
  EXPECT_EQ(s.players[0].counts.move, 1);
  step(Command::Move(-20.25, 7.5), Command::Move(-30, 1));  // legal targets: exact
  ExpectVec(s.players[0].pos, -20.25, 7.5, 0.0);
  ExpectVec(s.players[1].pos, 30, -1, 0.0);
  // A goalie moving with the ball in his free kick: clamped the same way.
  WorldState g = OnePlayer(p, {-50, 0}, 0, {-49.615, 0}, {0, 0});
  g.players[0].goalie = true;
  g.mode = PlayMode::kFreeKickL;
  g.referee.holder = 0;
  StepOne(p, &g, Command::Move(-1e10, nan));
  ExpectVec(g.players[0].pos, -50, 0, 0.0);
  StepOne(p, &g, Command::Move(-1e10, 0));
  ExpectVec(g.players[0].pos, -57.5, 0, 0.0);
  EXPECT_EQ(g.players[0].goalie_moves, 1);
}

TEST(StepTest, FailedKickBlocksDashAndSetsFault) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {0, 0}, 0, {1.2, 0}, {0, 0});
  StepOne(p, &s, Command::Kick(100, 0));
  EXPECT_EQ(s.players[0].state_bits, kStand | kKick | kKickFault);
  ExpectVec(s.ball.pos, 1.2, 0);
  EXPECT_EQ(s.players[0].counts.kick, 1);
}

TEST(StepTest, SimultaneousKicksAddUpBeforeTheClamp) {
  const Params p = Quiet();
  WorldState s = MakeWorld(p, 3);
  s.AddPlayer(p, Side::kLeft, 1, {-0.5, 0}, 0);
  s.AddPlayer(p, Side::kLeft, 2, {0, -0.5}, Deg2Rad(90));
  s.ball.pos = {0, 0};
  const Command both[] = {Command::Kick(100, 0), Command::Kick(100, 0)};
  const StepEvents ev = Step(p, &s, both, kExact);
  EXPECT_EQ(ev.kicks, 2);
  EXPECT_NEAR(ev.ball_vel_after_accel.R(), p.ball_accel_max, 1e-12);
}

TEST(StepTest, AcceleratedSpeedIsClampedButCoastingIsNot) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {0, 0}, 0, {20, 0}, {3.5, 0});
  StepOne(p, &s, Command::None());
  ExpectVec(s.ball.vel, 3.5 * 0.94, 0);
}

TEST(StepTest, SpeedClampDecidesAsTheLengthDoesAtTheLimitAndWhereTheSquareOverflows) {
  // The clamp skips the square root well below speed_max (squared lengths with a margin); its
  // decision and result must be those of the length itself: a few ulps around the limit, and
  // where |v|^2 overflows to infinity (|v| = inf > speed_max scales the velocity to 0).
  for (const double smax : {3.0, 1e200}) {
    Params p = Quiet();
    p.ball_speed_max = smax;
    Rng rng(7, static_cast<uint64_t>(smax > 10.0));
    int clamped = 0, free = 0;
    for (int i = 0; i < 20000; ++i) {
      double speed = smax;
      for (int k = static_cast<int>(rng.Uniform01() * 16); k > 0; --k) {
        speed = std::nextafter(speed, i % 2 == 0 ? 0.0 : 1e300);
      }
      if (i % 10 == 9) speed = 1e160 + (smax > 10.0 ? 1e199 : 0.0);  // |v|^2 overflows
      // Far from the posts: any direction near the limit; straight along y when huge.
      const Vec2 vel = speed > 10.0 ? Vec2{0.0, speed} : Vec2::Polar(speed, rng.Uniform(-kPi, kPi));
      WorldState s = OnePlayer(p, {0, 0}, 0, {20, 0}, vel);
      s.ball.accel = {0.0, 1e-300};  // something accelerated it: the clamp applies
      Vec2 want = s.ball.vel + s.ball.accel;
      const double len = want.R();
      if (len > smax) want *= smax / len;
      (len > smax ? clamped : free)++;
      want *= p.ball_decay;
      StepOne(p, &s, Command::None());
      ASSERT_EQ(s.ball.vel.x, want.x) << "speed_max " << smax << " speed " << speed;
      ASSERT_EQ(s.ball.vel.y, want.y) << "speed_max " << smax << " speed " << speed;
    }
    EXPECT_GT(clamped, 1000);
    // Near 1e200 every |v|^2 overflows: there every speed is clamped.
    if (smax < 10.0) {
      EXPECT_GT(free, 1000);
    }
  }
}

TEST(StepTest, PostBounceIsElastic) {
  const Params p = Quiet();
  WorldState s = OnePlayer(p, {0, 30}, 0, {50.0, 7.07}, {1.5, 0});
  for (int i = 0; i < 3; ++i) StepOne(p, &s, Command::None());
  EXPECT_LT(s.ball.vel.x, 0.0);  // bounced back off the (52.44, 7.07) post
}

// Pushing an object out of a goal post finishes and stays finite for the largest sizes the
// ranges allow, from anywhere inside the post circle: on its centre, a denormal distance from
// it, just inside its edge, anywhere between. (With ball_size = 1e308 the squared radius was
// infinite and the push-out loop never ended; such sizes are refused where they are read, and
// the loop has a guard.)
TEST(StepTest, PostPushOutFinishesForTheLargestValidSizes) {
  Params p = Quiet();
  p.ball_size = 10.0;
  p.player_size = 10.0;
  ASSERT_NO_THROW(ValidateParams(p));
  const Vec2 post{kPitchHalfLength - kGoalPostRadius, 0.5 * p.goal_width + kGoalPostRadius};
  const double r = kGoalPostRadius + 10.0;
  const Vec2 offsets[] = {{0.0, 0.0},    {5e-324, 0.0},        {1e-310, -1e-310},
                          {1e-300, 0.0}, {r * (1 - 1e-15), 0}, {0.0, -r * 0.999999},
                          {-3.0, 2.0},   {7.0, -7.0}};
  for (const bool noise : {false, true}) {
    for (const Vec2 off : offsets) {
      for (const Vec2 vel : {Vec2{0.0, 0.0}, Vec2{2.0, -1.0}, Vec2{-50.0, 80.0}}) {
        WorldState s = OnePlayer(p, post + off + Vec2{-3.0, 1.0}, 0, post + off, vel);
        for (int t = 0; t < 3; ++t) StepOne(p, &s, Command::Dash(100), {.noise = noise});
        EXPECT_TRUE(std::isfinite(s.ball.pos.x) && std::isfinite(s.ball.pos.y))
            << off.x << " " << off.y;
        EXPECT_TRUE(std::isfinite(s.players[0].pos.x) && std::isfinite(s.players[0].pos.y))
            << off.x << " " << off.y;
      }
    }
  }
}

// ---- Determinism ------------------------------------------------------------------------

std::vector<Command> RandomCommands(Rng* rng, const WorldState& s) {
  std::vector<Command> c(s.num_players);
  for (int i = 0; i < s.num_players; ++i) {
    const double u = rng->Uniform01();
    if (u < 0.4) {
      c[i] = Command::Dash(rng->Uniform(0, 100), rng->Uniform(-180, 180));
    } else if (u < 0.6) {
      c[i] = Command::Turn(rng->Uniform(-180, 180));
    } else if (u < 0.9) {
      c[i] = Command::Kick(rng->Uniform(-100, 100), rng->Uniform(-180, 180));
    }
  }
  return c;
}

uint64_t Run2v2(uint64_t seed, int cycles) {
  const Params p;
  WorldState s = Make2v2World(p, seed);
  Rng policy(seed, 7);
  for (int t = 0; t < cycles; ++t) {
    const std::vector<Command> c = RandomCommands(&policy, s);
    Step(p, &s, c);
  }
  return StateHash(s);
}

TEST(StepDeterminismTest, GoldenHashOf2v2After1000NoisyCycles) {
  // Changes to this number mean the simulation changed: physics, noise mapping or RNG. Update
  // it only together with a note on why the trajectories legitimately changed.
  EXPECT_EQ(Run2v2(20261212, 1000), 0x8d58437bd8c8c8cbULL) << std::hex << Run2v2(20261212, 1000);
}

TEST(StepDeterminismTest, SameSeedSameTrajectoryDifferentSeedDifferent) {
  EXPECT_EQ(Run2v2(5, 300), Run2v2(5, 300));
  EXPECT_NE(Run2v2(5, 300), Run2v2(6, 300));
}

TEST(StepTest, StepAllocatesNothing) {
  const Params p;
  WorldState s = Make2v2World(p, 3);
  Rng policy(3, 7);
  std::vector<std::vector<Command>> commands;
  for (int t = 0; t < 2000; ++t) commands.push_back(RandomCommands(&policy, s));
  const long before = g_allocations.load();
  for (int t = 0; t < 2000; ++t) {
    Step(p, &s, commands[t]);  // noise and referee on
    Step(p, &s, commands[t], {.noise = false, .referee = false});
  }
  EXPECT_EQ(g_allocations.load(), before);
}

TEST(StepDeterminismTest, CopiesSteppedInLockstepStayEqual) {
  const Params p;
  WorldState a = Make2v2World(p, 11);
  Rng policy(11, 7);
  for (int t = 0; t < 200; ++t) Step(p, &a, RandomCommands(&policy, a));
  WorldState b = a;  // the clone
  ASSERT_TRUE(a == b);
  for (int t = 0; t < 500; ++t) {
    const std::vector<Command> c = RandomCommands(&policy, a);
    Step(p, &a, c);
    Step(p, &b, c);
    ASSERT_TRUE(a == b) << "cycle " << t;
    ASSERT_EQ(StateHash(a), StateHash(b));
  }
}

}  // namespace
}  // namespace stormer::sim
