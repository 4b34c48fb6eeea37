// Tests of libsim/soak.cc: a short soak run (2v2 and 11v11 games under random legal and illegal
// commands) violates no invariant, reaches every part of the physics it is meant to, is
// deterministic and keeps its memory flat; the invariant checker accepts real steps and catches
// planted violations (a NaN, a speed over its maximum, a position off the pitch, stamina out of
// range, a play-mode change no referee makes, a score or clock jump); the legal play-mode
// transitions are those of referee.cc.
#include "libsim/soak.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "libsim/scenario.h"

namespace stormer::sim {
namespace {

// Whether one of the problems mentions every one of `words`.
bool Reports(const std::vector<std::string>& problems, const std::vector<std::string>& words) {
  for (const std::string& p : problems) {
    bool all = true;
    for (const std::string& w : words) all = all && p.find(w) != std::string::npos;
    if (all) return true;
  }
  return false;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif

std::string Joined(const std::vector<std::string>& problems) {
  std::string out;
  for (const std::string& p : problems) out += p + "\n";
  return out;
}

TEST(SoakTest, ShortSoakViolatesNoInvariantAndCoversThePhysics) {
  SoakSettings s;
  s.cycles = 20000;
  s.seed = 5;
  const SoakResult r = RunSoak(Params{}, s);
  EXPECT_EQ(r.violations, 0);
  for (const std::string& v : r.first_violations) ADD_FAILURE() << v;
  EXPECT_EQ(r.cycles, 20000);
  EXPECT_EQ(r.cycles_2v2 + r.cycles_11v11, r.cycles);
  EXPECT_GT(r.cycles_2v2, 0);
  EXPECT_GT(r.cycles_11v11, 0);
  EXPECT_GE(r.games, 2);
  // What the commands reached.
  EXPECT_GT(r.garbage_commands, r.commands / 20);
  EXPECT_GT(r.absent_commands, 0);
  EXPECT_GT(r.kicks, 0);
  EXPECT_GT(r.tackles, 0);
  EXPECT_GT(r.moves, 0);
  EXPECT_GT(r.goals, 0);
  EXPECT_GT(r.mode_changes, 0);
  EXPECT_LE(r.max_ball_beyond_pitch, kPitchMargin + 1.0);
  EXPECT_LE(r.max_player_beyond_margin, 2.0);
  EXPECT_GT(r.cycles_per_s, 0.0);
  // Memory: the games allocate nothing that stays. Checked in the normal build only: under
  // AddressSanitizer its allocator's quarantine and shadow pages move the RSS by tens of KB from
  // run to run (76 KB in 1 of 6 runs of this test), and LeakSanitizer checks for leaks there.
  if (r.rss_start_kb > 0 && !kAddressSanitizer) {
    EXPECT_LE(r.rss_growth_kb, 64) << r.rss_warm_kb << " -> " << r.rss_end_kb;
  }
}

TEST(SoakTest, SameSeedSameRunOtherSeedOtherRun) {
  SoakSettings s;
  s.cycles = 4000;
  s.game_cycles = 700;
  const SoakResult a = RunSoak(Params{}, s);
  const SoakResult b = RunSoak(Params{}, s);
  EXPECT_EQ(a.commands, b.commands);
  EXPECT_EQ(a.garbage_commands, b.garbage_commands);
  EXPECT_EQ(a.kicks, b.kicks);
  EXPECT_EQ(a.goals, b.goals);
  EXPECT_EQ(a.mode_changes, b.mode_changes);
  EXPECT_EQ(a.moves, b.moves);
  EXPECT_EQ(a.max_player_beyond_margin, b.max_player_beyond_margin);
  s.seed = 2;
  const SoakResult c = RunSoak(Params{}, s);
  EXPECT_NE(c.commands * 1000003 + c.kicks, a.commands * 1000003 + a.kicks);
}

TEST(SoakTest, TheRunStopsAtTheCycleCountAndEndsCatchFaultGames) {
  SoakSettings s;
  s.cycles = 1234;
  s.game_cycles = 100;
  const SoakResult r = RunSoak(Params{}, s);
  EXPECT_EQ(r.cycles, 1234);
  EXPECT_GE(r.games, 13);  // 13 games of 100 cycles, fewer cycles if a catch fault ended one
  EXPECT_EQ(r.violations, 0);
}

// A real noisy step of a 2v2 world with everyone chasing the ball, as the base to plant into.
struct Stepped {
  Params p;
  WorldState before, after;
  StepEvents events;
};

Stepped RealStep() {
  Stepped s;
  s.before = Make2v2World(s.p, 9);
  for (int t = 0; t < 5; ++t) {
    Command c[4];
    for (int i = 0; i < 4; ++i) c[i] = ChaseBallCommand(s.p, s.before, i);
    s.after = s.before;
    s.events = Step(s.p, &s.after, std::span<const Command>(c, 4));
    if (t < 4) s.before = s.after;
  }
  return s;
}

TEST(SoakCheckerTest, RealStepsPass) {
  const Stepped s = RealStep();
  const std::vector<std::string> problems = CheckStepInvariants(s.p, s.before, s.after, s.events);
  EXPECT_TRUE(problems.empty()) << Joined(problems);
}

TEST(SoakCheckerTest, CatchesNonFiniteValues) {
  Stepped s = RealStep();
  s.after.players[1].pos.x = std::numeric_limits<double>::quiet_NaN();
  s.after.ball.vel.y = std::numeric_limits<double>::infinity();
  s.after.players[3].stamina = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::string> problems = CheckStepInvariants(s.p, s.before, s.after, s.events);
  EXPECT_TRUE(Reports(problems, {"player 1 pos", "not finite"})) << Joined(problems);
  EXPECT_TRUE(Reports(problems, {"ball vel", "not finite"})) << Joined(problems);
  EXPECT_TRUE(Reports(problems, {"player 3 stamina", "not finite"})) << Joined(problems);
}

TEST(SoakCheckerTest, CatchesSpeedsOverTheirMaximum) {
  Stepped s = RealStep();
  // After the decay a player moves at most 0.4 * 1.05 * 1.1 = 0.462, the ball 0.94 * 3 * 1.05.
  s.after.players[0].vel = {0.47, 0.0};
  s.after.ball.vel = {0.0, -2.97};
  std::vector<std::string> problems = CheckStepInvariants(s.p, s.before, s.after, s.events);
  EXPECT_TRUE(Reports(problems, {"player 0 speed", "exceeds"})) << Joined(problems);
  EXPECT_TRUE(Reports(problems, {"ball speed", "exceeds"})) << Joined(problems);
  // Just inside both: fine.
  s.after.players[0].vel = {0.4619, 0.0};
  s.after.ball.vel = {0.0, -2.96};
  problems = CheckStepInvariants(s.p, s.before, s.after, s.events);
  EXPECT_TRUE(problems.empty()) << Joined(problems);
  // The post-acceleration velocity of a kicked ball: at most ball_speed_max.
  s.events.ball_accelerated = true;
  s.events.ball_vel_after_accel = {3.01, 0.0};
  problems = CheckStepInvariants(s.p, s.before, s.after, s.events);
  EXPECT_TRUE(Reports(problems, {"ball speed after accel", "exceeds"})) << Joined(problems);
}

TEST(SoakCheckerTest, CatchesPositionsOffThePitchAndStaminaOutOfRange) {
  Stepped s = RealStep();
  s.after.players[2].pos = {0.0, 41.5};
  s.after.ball.pos = {-58.6, 0.0};
  s.after.players[1].effort = 0.5;
  s.after.players[0].stamina = 8000.5;
  s.after.players[3].body = 3.5;
  const std::vector<std::string> problems = CheckStepInvariants(s.p, s.before, s.after, s.events);
  EXPECT_TRUE(Reports(problems, {"player 2 pos", "outside the pitch"})) << Joined(problems);
  EXPECT_TRUE(Reports(problems, {"ball pos", "outside the pitch"})) << Joined(problems);
  EXPECT_TRUE(Reports(problems, {"player 1 effort"})) << Joined(problems);
  EXPECT_TRUE(Reports(problems, {"player 0 stamina"})) << Joined(problems);
  EXPECT_TRUE(Reports(problems, {"player 3 body"})) << Joined(problems);
}

TEST(SoakCheckerTest, CatchesIllegalModeTransitionsAndClockOrScoreJumps) {
  Stepped s = RealStep();
  ASSERT_EQ(s.after.mode, PlayMode::kPlayOn);
  s.after.mode = PlayMode::kKickOffL;  // no referee goes from play_on to a kick-off
  std::vector<std::string> problems = CheckStepInvariants(s.p, s.before, s.after, s.events);
  EXPECT_TRUE(Reports(problems, {"play_on -> kick_off_l", "not a transition"})) << Joined(problems);
  s = RealStep();
  s.before.mode = PlayMode::kAfterGoalL;  // the left team scored: the right team kicks off
  s.before.time = s.after.time;
  s.after.mode = PlayMode::kKickOffL;
  s.after.time = s.before.time + 1;
  problems = CheckStepInvariants(s.p, s.before, s.after, s.events);
  EXPECT_TRUE(Reports(problems, {"goal_l -> kick_off_l"})) << Joined(problems);
  s.after.mode = PlayMode::kKickOffR;
  problems = CheckStepInvariants(s.p, s.before, s.after, s.events);
  EXPECT_TRUE(problems.empty()) << Joined(problems);
  // A goal needs its mode and its event; the clock and the cycle move by their rules.
  s = RealStep();
  s.after.score_r = s.before.score_r + 1;
  s.after.time = s.before.time + 2;
  s.after.cycle = s.before.cycle;
  problems = CheckStepInvariants(s.p, s.before, s.after, s.events);
  EXPECT_TRUE(Reports(problems, {"right score"})) << Joined(problems);
  EXPECT_TRUE(Reports(problems, {"time"})) << Joined(problems);
  EXPECT_TRUE(Reports(problems, {"cycle"})) << Joined(problems);
}

TEST(SoakCheckerTest, LegalTransitionsAreTheRefereesOwn) {
  EXPECT_TRUE(LegalModeTransition(PlayMode::kPlayOn, PlayMode::kPlayOn));
  for (PlayMode to :
       {PlayMode::kAfterGoalL, PlayMode::kAfterGoalR, PlayMode::kCornerKickL, PlayMode::kGoalKickR,
        PlayMode::kKickInL, PlayMode::kFreeKickR, PlayMode::kCatchFaultL}) {
    EXPECT_TRUE(LegalModeTransition(PlayMode::kPlayOn, to)) << PlayModeName(to);
  }
  for (PlayMode from : {PlayMode::kKickOffL, PlayMode::kKickInR, PlayMode::kFreeKickL,
                        PlayMode::kCornerKickR, PlayMode::kGoalKickL}) {
    EXPECT_TRUE(LegalModeTransition(from, PlayMode::kPlayOn)) << PlayModeName(from);
    EXPECT_TRUE(LegalModeTransition(from, PlayMode::kAfterGoalR)) << PlayModeName(from);
    EXPECT_FALSE(LegalModeTransition(from, PlayMode::kFreeKickR)) << PlayModeName(from);
    EXPECT_FALSE(LegalModeTransition(from, PlayMode::kKickOffR)) << PlayModeName(from);
  }
  EXPECT_TRUE(LegalModeTransition(PlayMode::kAfterGoalR, PlayMode::kKickOffL));
  EXPECT_FALSE(LegalModeTransition(PlayMode::kAfterGoalR, PlayMode::kPlayOn));
  EXPECT_FALSE(LegalModeTransition(PlayMode::kBeforeKickOff, PlayMode::kKickOffL));
  EXPECT_FALSE(LegalModeTransition(PlayMode::kCatchFaultL, PlayMode::kPlayOn));
  EXPECT_FALSE(LegalModeTransition(PlayMode::kPlayOn, PlayMode::kBeforeKickOff));
  EXPECT_FALSE(LegalModeTransition(PlayMode::kPlayOn, PlayMode::kDropBall));
  EXPECT_FALSE(LegalModeTransition(PlayMode::kPlayOn, PlayMode::kTimeOver));
}

}  // namespace
}  // namespace stormer::sim
