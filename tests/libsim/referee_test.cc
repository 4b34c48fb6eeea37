// Tests of libsim/referee.h/.cc (PHYSICS.md §11, §15.9-10), mostly through Step with the
// referee on and noise off on small hand-made worlds: goals and the after-goal pause, kick-off
// placement, corner and goal kicks, the goal-kick penalty-area clearing, kick-ins, the end of a
// restart, drop balls (ball stuck, restart not taken, no last toucher), the goal-line test beside
// the posts and from beyond the line, the clearing rule itself (ClearPlayersFromBall) including
// the outer-margin geometry, and the referee switched off.
#include "libsim/referee.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string_view>
#include <vector>

#include "libsim/step.h"

namespace stormer::sim {
namespace {

constexpr double kTol = 1e-6;
constexpr double kClear = 9.15 + 0.3;  // clear_dist + type-0 size
const StepOptions kRef{.noise = false, .referee = true};

Params Quiet() {
  Params p;
  p.ball_rand = 0.0;
  p.player_rand = 0.0;
  p.kick_rand = 0.0;
  return p;
}

// A world in play_on with the ball at `ball` moving `vel` and no players yet.
WorldState World(const Params& p, Vec2 ball, Vec2 vel = {}) {
  WorldState s = MakeWorld(p, 1);
  s.ball.pos = ball;
  s.ball.vel = vel;
  s.referee.prev_ball_pos = ball;
  s.referee.stuck_ref = ball;
  return s;
}

// One step; players without a command in `c` do nothing.
StepEvents StepRef(const Params& p, WorldState* s, const std::vector<Command>& c = {}) {
  return Step(p, s, c, kRef);
}

// The command list where only player `i` kicks.
std::vector<Command> KickBy(const WorldState& s, int i, double power, double dir) {
  std::vector<Command> c(s.num_players);
  c[i] = Command::Kick(power, dir);
  return c;
}

void ExpectVec(Vec2 v, double x, double y, double tol = kTol) {
  EXPECT_NEAR(v.x, x, tol);
  EXPECT_NEAR(v.y, y, tol);
}

double Dist(Vec2 a, Vec2 b) { return (a - b).R(); }

// Modes are compared by printed name so that a failure reads "drop_ball", not a byte.
std::string_view N(PlayMode m) { return PlayModeName(m); }

// ---- Goals and the after-goal pause -----------------------------------------------------

// The mirror of PHYSICS.md §14.10: ball (-51, 2) moving (-2, 0.5) goes into the left goal.
WorldState LeftGoalWorld(const Params& p) {
  WorldState s = World(p, {-51.0, 2.0}, {-2.0, 0.5});
  s.time = 100;
  return s;
}

TEST(RefereeTest, GoalIntoTheLeftGoalScoresForTheRightTeam) {
  const Params p = Quiet();
  WorldState s = LeftGoalWorld(p);
  s.AddPlayer(p, Side::kLeft, 1, {-50.0, 5.0});
  s.AddPlayer(p, Side::kRight, 9, {-45.0, 0.0});
  const StepEvents ev = StepRef(p, &s);
  EXPECT_TRUE(ev.goal_r);
  EXPECT_FALSE(ev.goal_l);
  EXPECT_TRUE(ev.mode_changed);
  EXPECT_EQ(s.score_r, 1);
  EXPECT_EQ(s.score_l, 0);
  EXPECT_EQ(N(s.mode), N(PlayMode::kAfterGoalR));
  EXPECT_EQ(PlayModeName(s.mode), "goal_r");
  ExpectVec(s.ball.pos, -53.0, 2.5);  // frozen beyond the line
  EXPECT_EQ(s.ball.vel, (Vec2{}));
  EXPECT_EQ(s.time, 101);  // the goal cycle was a play_on cycle
  // No clearing in the goal cycle itself.
  EXPECT_EQ(s.players[1].pos, (Vec2{-45.0, 0.0}));
}

TEST(RefereeTest, ScoreIsCumulative) {
  const Params p = Quiet();
  WorldState s = LeftGoalWorld(p);
  s.score_r = 2;
  s.score_l = 5;
  StepRef(p, &s);
  EXPECT_EQ(s.score_r, 3);
  EXPECT_EQ(s.score_l, 5);
}

TEST(RefereeTest, AfterGoalPauseHas51StatesWithTheSameTimeThenKickOff) {
  const Params p = Quiet();
  WorldState s = LeftGoalWorld(p);
  s.AddPlayer(p, Side::kLeft, 1, {-50.0, 5.0});   // conceding team: never cleared
  s.AddPlayer(p, Side::kRight, 9, {-45.0, 0.0});  // scoring team: cleared from the ball
  StepRef(p, &s);                                 // the goal cycle: state 1 of 51
  const int t_goal = s.time;
  for (int k = 1; k <= 50; ++k) {  // states 2 .. 51
    const StepEvents ev = StepRef(p, &s);
    ASSERT_EQ(s.time, t_goal) << k;
    ASSERT_EQ(N(s.mode), N(PlayMode::kAfterGoalR)) << k;
    ASSERT_FALSE(ev.mode_changed) << k;
    ExpectVec(s.ball.pos, -53.0, 2.5);
    EXPECT_NEAR(Dist(s.players[1].pos, s.ball.pos), kClear + 1e-5, 1e-9) << k;
    EXPECT_EQ(s.players[0].pos, (Vec2{-50.0, 5.0})) << k;
  }
  const StepEvents ev = StepRef(p, &s);  // state 52
  EXPECT_TRUE(ev.mode_changed);
  EXPECT_EQ(N(s.mode), N(PlayMode::kKickOffL));  // the conceding side kicks off
  EXPECT_EQ(s.time, t_goal + 1);
  EXPECT_EQ(s.ball.pos, (Vec2{}));
  EXPECT_EQ(s.ball.vel, (Vec2{}));
  StepRef(p, &s);
  EXPECT_EQ(s.time, t_goal + 2);  // the clock runs in kick_off
  EXPECT_EQ(N(s.mode), N(PlayMode::kKickOffL));
}

TEST(RefereeTest, KickOffPlacementAfterAGoalByTheRightTeam) {
  const Params p = Quiet();
  WorldState s = LeftGoalWorld(p);
  const int r_far = s.AddPlayer(p, Side::kRight, 9, {-20.0, 3.0});  // right, in the left half
  const int r_near = s.AddPlayer(p, Side::kRight, 10, {4.0, 1.0});  // right, in the circle
  const int l_away = s.AddPlayer(p, Side::kLeft, 7, {20.0, -5.0});  // left, in the right half
  const int l_home = s.AddPlayer(p, Side::kLeft, 8, {-2.0, 0.5});   // left, own half, circle
  for (int k = 0; k <= 50; ++k) StepRef(p, &s);                     // goal cycle + 50 pause cycles
  ASSERT_EQ(N(s.mode), N(PlayMode::kAfterGoalR));
  ASSERT_EQ(s.players[r_far].pos, (Vec2{-20.0, 3.0}));  // far from the frozen ball
  StepRef(p, &s);
  ASSERT_EQ(N(s.mode), N(PlayMode::kKickOffL));

  // Right player in the left half: to (+size, y), then radially out to exactly 9.15 + size.
  const Vec2 placed{0.3, 3.0};
  const Vec2 want_far = placed * (kClear / placed.R());
  ExpectVec(s.players[r_far].pos, want_far.x, want_far.y, 1e-9);
  EXPECT_NEAR(s.players[r_far].pos.R(), kClear, 1e-9);
  // Right player in the circle of his own half: cleared from the ball by the mode change to
  // 9.15 + size + 1e-5, which the placement leaves alone.
  const Vec2 dir_near = Vec2{4.0, 1.0} / Vec2{4.0, 1.0}.R();
  ExpectVec(s.players[r_near].pos, dir_near.x * (kClear + 1e-5), dir_near.y * (kClear + 1e-5),
            1e-9);
  // Left (kicking) players: into their own half at (-size, y), and never out of the circle.
  EXPECT_EQ(s.players[l_away].pos, (Vec2{-0.3, -5.0}));
  EXPECT_EQ(s.players[l_home].pos, (Vec2{-2.0, 0.5}));

  // Next cycle (kick_off_l): the per-cycle clearing pushes the right player left at exactly
  // 9.15 + size out by 1e-5 (PHYSICS.md §15.9: -9.45 -> -9.45001).
  StepRef(p, &s);
  EXPECT_NEAR(s.players[r_far].pos.R(), kClear + 1e-5, 1e-9);
  EXPECT_NEAR(s.players[r_near].pos.R(), kClear + 1e-5, 1e-9);
  EXPECT_EQ(s.players[l_home].pos, (Vec2{-2.0, 0.5}));
}

// ---- Over the goal line outside the goal: corner kick or goal kick ------------------------

struct LineCase {
  const char* name;
  Side kicker_side;  // the last toucher
  Vec2 kicker;       // kicker position; the ball is 0.5 m in front of him along his body
  double body_deg;
  PlayMode want_mode;
  Vec2 want_ball;
};

TEST(RefereeTest, GoalLineGivesCornerIfDefenderTouchedLastElseGoalKick) {
  const Params p = Quiet();
  const LineCase cases[] = {
      {"right defender, right line, y>0",
       Side::kRight,
       {50, 20},
       0,
       PlayMode::kCornerKickL,
       {51.5, 33}},
      {"right defender, right line, y<0",
       Side::kRight,
       {50, -20},
       0,
       PlayMode::kCornerKickL,
       {51.5, -33}},
      {"left attacker, right line, y>0",
       Side::kLeft,
       {50, 20},
       0,
       PlayMode::kGoalKickR,
       {47, 9.16}},
      {"left attacker, right line, y<0",
       Side::kLeft,
       {50, -20},
       0,
       PlayMode::kGoalKickR,
       {47, -9.16}},
      {"left defender, left line, y>0",
       Side::kLeft,
       {-50, 20},
       180,
       PlayMode::kCornerKickR,
       {-51.5, 33}},
      {"right attacker, left line, y<0",
       Side::kRight,
       {-50, -20},
       180,
       PlayMode::kGoalKickL,
       {-47, -9.16}},
  };
  for (const LineCase& c : cases) {
    SCOPED_TRACE(c.name);
    const double b = Deg2Rad(c.body_deg);
    WorldState s = World(p, c.kicker + Vec2::Polar(0.5, b));
    s.AddPlayer(p, c.kicker_side, 5, c.kicker, b);
    const StepEvents ev = StepRef(p, &s, KickBy(s, 0, 100, 0));  // 2.589 m: over the line
    EXPECT_FALSE(ev.goal_l || ev.goal_r);
    EXPECT_EQ(N(s.mode), N(c.want_mode));
    ExpectVec(s.ball.pos, c.want_ball.x, c.want_ball.y, 1e-12);
    EXPECT_EQ(s.ball.vel, (Vec2{}));
    EXPECT_EQ(s.referee.last_toucher, -1);  // a mode change forgets the toucher
    EXPECT_EQ(s.score_l + s.score_r, 0);
  }
}

TEST(RefereeTest, GoalLineWithoutToucherIsGoalKick) {
  const Params p = Quiet();
  WorldState s = World(p, {-52.0, 25.0}, {-1.0, 0.0});
  StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kGoalKickL));
  ExpectVec(s.ball.pos, -47.0, 9.16, 1e-12);
}

TEST(RefereeTest, GoalKickClearsOpponentsFromTheEnlargedPenaltyAreaNextCycle) {
  // PHYSICS.md §11 example, mirrored to the left goal: goal kick for the left team at
  // (-47, -9.16); a right player at (-46, -10) is cleared to (-39.7641, -15.2382) by the mode
  // change, then to (-35.7, -15.2382) by the goal-kick rule in the next cycle.
  const Params p = Quiet();
  WorldState s = World(p, {-52.0, -10.0}, {-1.0, -0.2});
  const int a = s.AddPlayer(p, Side::kRight, 1, {-46.0, -10.0});
  const int b = s.AddPlayer(p, Side::kRight, 2, {-45.0, 20.0});  // nearest edge: |y| = 20.46
  const int c = s.AddPlayer(p, Side::kRight, 3, {-52.4, 18.0});  // nearest edge: behind line
  const int d = s.AddPlayer(p, Side::kRight, 4, {-35.0, 0.0});   // outside the enlarged area
  const int own = s.AddPlayer(p, Side::kLeft, 1, {-40.0, 0.0});  // the taker's team stays
  StepRef(p, &s);
  ASSERT_EQ(N(s.mode), N(PlayMode::kGoalKickL));
  ExpectVec(s.ball.pos, -47.0, -9.16, 1e-12);
  ExpectVec(s.players[a].pos, -39.7641, -15.2382, 1e-4);
  EXPECT_NEAR(Dist(s.players[a].pos, s.ball.pos), kClear + 1e-5, 1e-9);
  EXPECT_EQ(s.players[b].pos, (Vec2{-45.0, 20.0}));  // not yet: from the next cycle on
  EXPECT_EQ(s.players[c].pos, (Vec2{-52.4, 18.0}));

  StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kGoalKickL));  // the ball is still in the area
  ExpectVec(s.players[a].pos, -35.7, -15.2382, 1e-4);
  EXPECT_NEAR(s.players[a].pos.x, -(52.5 - 16.5 - 0.3), 1e-12);
  ExpectVec(s.players[b].pos, -45.0, 20.16 + 0.3, 1e-12);
  ExpectVec(s.players[c].pos, -(52.5 - 16.5 - 0.3), 18.0, 1e-12);
  EXPECT_EQ(s.players[d].pos, (Vec2{-35.0, 0.0}));
  EXPECT_EQ(s.players[own].pos, (Vec2{-40.0, 0.0}));
}

TEST(RefereeTest, GoalKickBecomesPlayOnOnlyWhenTheBallLeavesThePenaltyArea) {
  const Params p = Quiet();
  WorldState s = World(p, {47.0, 9.16});
  s.mode = PlayMode::kGoalKickR;
  s.AddPlayer(p, Side::kRight, 1, {47.5, 9.16}, kPi);
  // A kick does not end a goal kick by itself: the ball must leave the area enlarged by the
  // ball size (|x| < 35.915). x_n = 47 - 2.5891071 (1 - 0.94^n) / 0.06 crosses it at n = 5.
  StepRef(p, &s, KickBy(s, 0, 100, 0));
  for (int n = 1; n <= 4; ++n) {
    SCOPED_TRACE(n);
    EXPECT_EQ(N(s.mode), N(PlayMode::kGoalKickR));
    EXPECT_GT(s.ball.pos.x, 35.915);
    if (n < 4) StepRef(p, &s);
  }
  StepRef(p, &s);
  EXPECT_LT(s.ball.pos.x, 35.915);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
}

// ---- Touch lines ------------------------------------------------------------------------

TEST(RefereeTest, TouchLineGivesKickInToTheOtherTeamAndClearsThem) {
  const Params p = Quiet();
  {
    WorldState s = World(p, {10.0, 33.5});
    s.AddPlayer(p, Side::kLeft, 3, {10.0, 33.0}, kPi / 2);  // facing +y, the ball ahead
    StepRef(p, &s, KickBy(s, 0, 100, 0));
    EXPECT_EQ(N(s.mode), N(PlayMode::kKickInR));
    EXPECT_EQ(s.ball.pos, (Vec2{10.0, 34.0}));
    EXPECT_EQ(s.ball.vel, (Vec2{}));
    // The left team (not taking the kick-in) is cleared from the spot by the mode change.
    ExpectVec(s.players[0].pos, 10.0, 34.0 - (kClear + 1e-5), 1e-9);
    EXPECT_EQ(s.players[0].vel, (Vec2{}));
  }
  {
    WorldState s = World(p, {-20.0, -33.5});
    s.AddPlayer(p, Side::kRight, 3, {-20.0, -33.0}, -kPi / 2);
    StepRef(p, &s, KickBy(s, 0, 100, 0));
    EXPECT_EQ(N(s.mode), N(PlayMode::kKickInL));
    EXPECT_EQ(s.ball.pos, (Vec2{-20.0, -34.0}));
  }
}

TEST(RefereeTest, KickInSpotIsClampedOntoThePitch) {
  const Params p = Quiet();
  WorldState s = World(p, {52.55, 34.05}, {0.02, 0.1});
  s.AddPlayer(p, Side::kRight, 4, {40.0, 30.0});
  s.referee.last_toucher = 0;  // the right player touched it last
  StepRef(p, &s);
  // (52.57, 34.15): |x| <= 52.585, so not over the goal line; over the touch line.
  EXPECT_EQ(N(s.mode), N(PlayMode::kKickInL));
  EXPECT_EQ(s.ball.pos, (Vec2{52.5, 34.0}));
  EXPECT_EQ(s.ball.vel, (Vec2{}));
}

TEST(RefereeTest, TouchLineWithoutToucherIsDropBallAtTheClampedSpot) {
  const Params p = Quiet();
  WorldState s = World(p, {0.0, 33.9}, {0.0, 0.5});
  const int l = s.AddPlayer(p, Side::kLeft, 1, {0.0, 30.0});
  const int r = s.AddPlayer(p, Side::kRight, 1, {3.0, 33.0});
  const StepEvents ev = StepRef(p, &s);
  EXPECT_TRUE(ev.ball_out);
  EXPECT_TRUE(ev.drop_ball);
  EXPECT_TRUE(s.mode == PlayMode::kDropBall || s.mode == PlayMode::kPlayOn) << N(s.mode);
  EXPECT_EQ(s.ball.pos, (Vec2{0.0, 34.0}));
  EXPECT_EQ(s.ball.vel, (Vec2{}));
  // Drop ball: both teams cleared.
  ExpectVec(s.players[l].pos, 0.0, 34.0 - (kClear + 1e-5), 1e-9);
  EXPECT_NEAR(Dist(s.players[r].pos, s.ball.pos), kClear + 1e-5, 1e-9);
  StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
}

TEST(RefereeTest, BallOnTheLinePlusBallSizeIsStillIn) {
  // Out means the ball centre strictly beyond line + ball_size.
  const Params p = Quiet();
  WorldState s = World(p, {20.0, 34.0}, {0.0, 0.085});
  StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
  EXPECT_EQ(s.ball.pos.y, 34.085);
  WorldState t = World(p, {20.0, -34.0}, {0.0, -0.0851});
  StepRef(p, &t);
  EXPECT_EQ(t.ball.pos, (Vec2{20.0, -34.0}));  // it went out and was dropped on the line
  EXPECT_EQ(t.ball.vel, (Vec2{}));
}

// ---- End of restarts and drop balls -----------------------------------------------------

TEST(RefereeTest, KickOffBecomesPlayOnWhenTheKickingTeamKicks) {
  const Params p = Quiet();
  WorldState s = World(p, {0.0, 0.0});
  s.mode = PlayMode::kKickOffL;
  const int kicker = s.AddPlayer(p, Side::kLeft, 9, {-0.5, 0.0});
  const int mate = s.AddPlayer(p, Side::kLeft, 10, {-3.0, 2.0});
  const int opp = s.AddPlayer(p, Side::kRight, 9, {5.0, 0.5});
  // Without a kick the restart stays, the clock runs, and the opponent is kept 9.15 + size
  // (+1e-5) from the ball every cycle.
  StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kKickOffL));
  EXPECT_EQ(s.time, 1);
  EXPECT_NEAR(Dist(s.players[opp].pos, s.ball.pos), kClear + 1e-5, 1e-9);
  EXPECT_EQ(s.players[mate].pos, (Vec2{-3.0, 2.0}));
  s.players[opp].pos = {4.0, 0.0};  // he walks back in

  const StepEvents ev = StepRef(p, &s, KickBy(s, kicker, 100, 0));
  EXPECT_TRUE(ev.mode_changed);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
  EXPECT_GT(s.ball.vel.x, 0.0);
  // The per-cycle clearing also ran in the cycle the kick was taken, around the moved ball.
  EXPECT_NEAR(Dist(s.players[opp].pos, s.ball.pos), kClear + 1e-5, 1e-9);
}

TEST(RefereeTest, KickInBecomesPlayOnWhenTheBallMoves) {
  const Params p = Quiet();
  WorldState s = World(p, {10.0, 34.0});
  s.mode = PlayMode::kKickInL;
  s.AddPlayer(p, Side::kLeft, 2, {10.0, 34.5}, -kPi / 2);
  StepRef(p, &s, KickBy(s, 0, 50, 0));
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
}

TEST(RefereeTest, RestartNotTakenWithinDropBallTimeBecomesDropBall) {
  const Params p = Quiet();
  WorldState s = World(p, {10.0, 34.0});
  s.mode = PlayMode::kKickInL;
  const int own = s.AddPlayer(p, Side::kLeft, 1, {12.0, 30.0});
  const int opp = s.AddPlayer(p, Side::kRight, 1, {11.0, 33.0});
  for (int k = 1; k < p.drop_ball_time; ++k) {
    StepRef(p, &s);
    ASSERT_EQ(N(s.mode), N(PlayMode::kKickInL)) << k;
  }
  EXPECT_EQ(s.players[own].pos, (Vec2{12.0, 30.0}));  // the taking team is never cleared
  EXPECT_NEAR(Dist(s.players[opp].pos, s.ball.pos), kClear + 1e-5, 1e-9);
  EXPECT_TRUE(StepRef(p, &s).drop_ball);  // cycle drop_ball_time
  EXPECT_NE(N(s.mode), N(PlayMode::kKickInL));
  EXPECT_EQ(s.ball.pos, (Vec2{10.0, 34.0}));
  EXPECT_EQ(s.ball.vel, (Vec2{}));
  // Drop ball clears everybody.
  EXPECT_NEAR(Dist(s.players[own].pos, s.ball.pos), kClear + 1e-5, 1e-9);
  StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
}

TEST(RefereeTest, BallStuckForDropBallTimeGivesDropBall) {
  const Params p = Quiet();
  WorldState s = World(p, {10.0, 10.0});
  const int near = s.AddPlayer(p, Side::kLeft, 1, {12.0, 10.0});
  for (int k = 1; k < p.drop_ball_time; ++k) {
    ASSERT_FALSE(StepRef(p, &s).drop_ball) << k;
    ASSERT_EQ(N(s.mode), N(PlayMode::kPlayOn)) << k;
    ASSERT_EQ(s.players[near].pos, (Vec2{12.0, 10.0})) << k;
  }
  // the 100th stuck play_on cycle: drop ball at the ball, players moved away, which only the
  // event shows (the mode is play_on again)
  const StepEvents ev = StepRef(p, &s);
  EXPECT_TRUE(ev.drop_ball);
  EXPECT_FALSE(ev.mode_changed);
  EXPECT_FALSE(ev.ball_out);
  ExpectVec(s.players[near].pos, 10.0 + kClear + 1e-5, 10.0, 1e-9);
  EXPECT_EQ(s.ball.pos, (Vec2{10.0, 10.0}));
  EXPECT_EQ(s.ball.vel, (Vec2{}));
  EXPECT_EQ(s.referee.stuck_cycles, 0);
  StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
}

TEST(RefereeTest, BallLeavingTheStuckAreaRestartsTheCount) {
  const Params p = Quiet();
  WorldState s = World(p, {10.0, 10.0});
  const int near = s.AddPlayer(p, Side::kLeft, 1, {12.0, 10.0});
  for (int k = 1; k <= 50; ++k) StepRef(p, &s);
  s.ball.pos = {14.0, 10.0};  // 4 m > ball_stuck_area: the count restarts from here
  s.referee.prev_ball_pos = s.ball.pos;
  StepRef(p, &s);  // cycle 51: reference moves to (14, 10)
  for (int k = 52; k < 51 + p.drop_ball_time; ++k) {
    StepRef(p, &s);
    ASSERT_EQ(s.players[near].pos, (Vec2{12.0, 10.0})) << k;
  }
  StepRef(p, &s);  // 100 cycles after the reset
  ExpectVec(s.players[near].pos, 14.0 - (kClear + 1e-5), 10.0, 1e-9);
}

TEST(RefereeTest, DropBallFromBallStuckIsPlayOnInTheSameCycle) {
  // rcssserver's Referee::awardDropBall changes to drop_ball and straight on to play_on.
  const Params p = Quiet();
  WorldState s = World(p, {10.0, 10.0});
  s.AddPlayer(p, Side::kLeft, 1, {12.0, 10.0});
  for (int k = 1; k <= p.drop_ball_time; ++k) StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
}

TEST(RefereeTest, DropBallFromTouchLineIsPlayOnInTheSameCycle) {
  // Same rule as above for a ball over the touch line without a last toucher. (Known bug, see
  // the report: the code leaves the world in drop_ball for one cycle on this path.)
  const Params p = Quiet();
  WorldState s = World(p, {0.0, 33.9}, {0.0, 0.5});
  s.AddPlayer(p, Side::kLeft, 1, {0.0, 30.0});
  StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
}

TEST(RefereeTest, DropBallFromRestartTimeoutIsPlayOnInTheSameCycle) {
  // Same rule for a restart not taken within drop_ball_time. (Known bug, see the report.)
  const Params p = Quiet();
  WorldState s = World(p, {10.0, 34.0});
  s.mode = PlayMode::kKickInL;
  for (int k = 1; k <= p.drop_ball_time; ++k) StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
}

// ---- The goal-line test ------------------------------------------------------------------

TEST(RefereeTest, BallPassingBesideThePostIsNoGoal) {
  const Params p = Quiet();
  // (52, 7.6) -> (53, 7.0): it ends at |y| < 7.07 behind the line, but the line through the
  // two centres meets x = 52.585 at y = 7.249 > 7.07, outside the post. No post contact.
  WorldState s = World(p, {52.0, 7.6}, {1.0, -0.6});
  const StepEvents ev = StepRef(p, &s);
  EXPECT_FALSE(ev.post_collision);
  EXPECT_FALSE(ev.goal_l);
  EXPECT_EQ(s.score_l, 0);
  EXPECT_EQ(N(s.mode), N(PlayMode::kGoalKickR));

  WorldState t = World(p, {-52.0, -7.6}, {-1.0, 0.6});
  const StepEvents et = StepRef(p, &t);
  EXPECT_FALSE(et.post_collision);
  EXPECT_FALSE(et.goal_r);
  EXPECT_EQ(N(t.mode), N(PlayMode::kGoalKickL));
}

TEST(RefereeTest, BallPassingInsideThePostIsAGoal) {
  // The control for the test above: (52, 6.5) -> (53, 6.8) meets the line at y = 6.6755.
  const Params p = Quiet();
  WorldState s = World(p, {52.0, 6.5}, {1.0, 0.3});
  const StepEvents ev = StepRef(p, &s);
  EXPECT_FALSE(ev.post_collision);
  EXPECT_TRUE(ev.goal_l);
  EXPECT_EQ(N(s.mode), N(PlayMode::kAfterGoalL));
}

TEST(RefereeTest, BallAlreadyBeyondTheLineOutsideThePostsMovingInIsNoGoal) {
  // The server's crossGoalLine: no goal when the previous centre had |y| > 7.07 and
  // |x| > 52.5, although the straight line would meet x = 52.585 inside the goal (at y = 6.78
  // here). The previous position is set by hand (physically the post is in the way).
  const Params p = Quiet();
  WorldState s = World(p, {52.6, 6.6});
  s.referee.prev_ball_pos = {52.55, 7.2};
  StepRef(p, &s);
  EXPECT_EQ(s.score_l, 0);
  EXPECT_EQ(N(s.mode), N(PlayMode::kGoalKickR));

  // Control: the same move from |x| = 52.5 (not beyond 52.5) is a goal (line at y = 6.69).
  WorldState t = World(p, {52.6, 6.6});
  t.referee.prev_ball_pos = {52.5, 7.2};
  StepRef(p, &t);
  EXPECT_EQ(t.score_l, 1);
  EXPECT_EQ(N(t.mode), N(PlayMode::kAfterGoalL));
}

TEST(RefereeTest, BallAlreadyOverTheLineIsNoGoal) {
  // Previous centre beyond 52.585: the crossing happened earlier (out), not now.
  const Params p = Quiet();
  WorldState s = World(p, {53.0, 1.0});
  s.referee.prev_ball_pos = {52.7, 1.0};
  StepRef(p, &s);
  EXPECT_EQ(s.score_l, 0);
  EXPECT_EQ(N(s.mode), N(PlayMode::kGoalKickR));
}

// ---- The clearing rule -------------------------------------------------------------------

TEST(RefereeTest, ClearPlayersFromBallPutsThemAtClearDistPlusSizePlus1em5) {
  const Params p = Quiet();
  WorldState s = World(p, {10.0, 5.0});
  s.mode = PlayMode::kFreeKickR;
  const int a = s.AddPlayer(p, Side::kLeft, 1, {12.0, 6.0}, 1.0);
  s.players[a].vel = {0.3, 0.1};
  s.players[a].accel = {0.05, 0.0};
  const int b = s.AddPlayer(p, Side::kLeft, 2, {10.0, 5.0});  // exactly at the ball
  const int far = s.AddPlayer(p, Side::kLeft, 3, {20.0, 5.0});
  const int other = s.AddPlayer(p, Side::kRight, 1, {11.0, 5.0});
  ClearPlayersFromBall(p, &s, Side::kLeft, 9.15);

  const Vec2 u = Vec2{2.0, 1.0} / Vec2{2.0, 1.0}.R();
  ExpectVec(s.players[a].pos, 10.0 + u.x * (kClear + 1e-5), 5.0 + u.y * (kClear + 1e-5), 1e-9);
  EXPECT_EQ(s.players[a].vel, (Vec2{}));
  EXPECT_EQ(s.players[a].accel, (Vec2{}));
  EXPECT_EQ(s.players[a].body, 1.0);  // the body angle is kept
  // Coincident centres: 45 degrees.
  const Vec2 q = Vec2{10.0, 5.0} + Vec2::Polar(kClear + 1e-5, kPi / 4);
  ExpectVec(s.players[b].pos, q.x, q.y, 1e-9);
  EXPECT_EQ(s.players[far].pos, (Vec2{20.0, 5.0}));
  EXPECT_EQ(s.players[other].pos, (Vec2{11.0, 5.0}));  // the other team is not cleared
  EXPECT_EQ(s.ball.pos, (Vec2{10.0, 5.0}));
}

// A ball farther beyond the outer margin than the clearing radius (a fast ball can be, at the
// largest valid ball_speed_max) puts a player to clear on the margin level with it, not at NaN.
TEST(RefereeTest, ClearingFromABallFarBeyondTheMarginStaysFinite) {
  const Params p = Quiet();
  for (const Vec2 ball : {Vec2{90.0, 5.0}, Vec2{-90.0, -5.0}, Vec2{10.0, 70.0}}) {
    WorldState s = World(p, ball);
    s.mode = PlayMode::kFreeKickR;
    const int a = s.AddPlayer(p, Side::kLeft, 1, ball + Vec2{-2.0, 1.0});
    ClearPlayersFromBall(p, &s, Side::kLeft, 9.15);
    const Vec2 q = s.players[a].pos;
    ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y)) << ball.x << " " << ball.y;
    EXPECT_LE(std::fabs(q.x), 57.5 + 1e-9);
    EXPECT_LE(std::fabs(q.y), 39.0 + 1e-9);
  }
}

TEST(RefereeTest, ClearingRadiusIsInclusive) {
  const Params p = Quiet();
  WorldState s = World(p, {0.0, 0.0});
  const double r = 9.15 + p.player_size;
  const int on = s.AddPlayer(p, Side::kLeft, 1, {r, 0.0});          // exactly on the circle
  const int out = s.AddPlayer(p, Side::kLeft, 2, {0.0, r + 1e-7});  // just outside
  ClearPlayersFromBall(p, &s, Side::kLeft, 9.15);
  EXPECT_NEAR(s.players[on].pos.x, r + 1e-5, 1e-12);
  EXPECT_EQ(s.players[out].pos, (Vec2{0.0, r + 1e-7}));
}

TEST(RefereeTest, ClearingUsesTheGivenDistance) {
  const Params p = Quiet();
  WorldState s = World(p, {0.0, 0.0});
  s.AddPlayer(p, Side::kRight, 1, {-1.0, 0.0});
  ClearPlayersFromBall(p, &s, Side::kRight, 5.5);
  ExpectVec(s.players[0].pos, -(5.5 + 0.3 + 1e-5), 0.0, 1e-12);
}

TEST(RefereeTest, ClearAllPlayersFromBallClearsBothTeams) {
  const Params p = Quiet();
  WorldState s = World(p, {0.0, 0.0});
  s.AddPlayer(p, Side::kLeft, 1, {1.0, 0.0});
  s.AddPlayer(p, Side::kRight, 1, {0.0, -2.0});
  ClearAllPlayersFromBall(p, &s, 9.15);
  EXPECT_NEAR(s.players[0].pos.R(), kClear + 1e-5, 1e-12);
  EXPECT_NEAR(s.players[1].pos.R(), kClear + 1e-5, 1e-12);
}

TEST(RefereeTest, ClearingRepeatsUntilNobodyIsInsideAfterCollisions) {
  // Two players pushed onto the same spot of the circle collide there; the resolver separates
  // them, possibly back inside, and the clearing pass repeats. In the end nobody is inside.
  const Params p = Quiet();
  WorldState s = World(p, {0.0, 0.0});
  s.mode = PlayMode::kKickInL;
  s.AddPlayer(p, Side::kRight, 1, {2.0, 0.0});
  s.AddPlayer(p, Side::kRight, 2, {3.0, 1e-3});
  ClearPlayersFromBall(p, &s, Side::kRight, 9.15);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(s.players[i].pos.R(), kClear) << i;
  }
  EXPECT_GE((s.players[0].pos - s.players[1].pos).R(), 0.6 - 1e-3);
}

TEST(RefereeTest, ClearingNearTheOuterMarginStaysWithinIt) {
  // Ball near a corner flag (and other spots near the outer margin |x| = 57.5, |y| = 39): every
  // cleared player ends within the margin, outside the clearing circle, at rest.
  const Params p = Quiet();
  const Vec2 balls[] = {{51.5, 33.0}, {-51.5, 33.0}, {51.5, -33.0}, {-51.5, -33.0}, {50.0, 34.0},
                        {52.5, 0.0},  {0.0, -34.0},  {47.0, 9.16},  {52.5, 34.0},   {-52.5, -34.0}};
  for (const Vec2& ball : balls) {
    for (int k = 0; k < 24; ++k) {
      for (double radius : {0.0, 0.5, 3.0, 9.0, 9.44}) {
        SCOPED_TRACE(::testing::Message() << "ball (" << ball.x << ", " << ball.y << ") dir "
                                          << 15 * k << " radius " << radius);
        WorldState s = World(p, ball);
        s.mode = PlayMode::kCornerKickL;
        s.AddPlayer(p, Side::kRight, 1, ball + Vec2::Polar(radius, Deg2Rad(15.0 * k)));
        s.players[0].vel = {0.2, 0.2};
        ClearPlayersFromBall(p, &s, Side::kRight, 9.15);
        const Vec2 q = s.players[0].pos;
        ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
        EXPECT_LE(std::fabs(q.x), 57.5);
        EXPECT_LE(std::fabs(q.y), 39.0);
        EXPECT_GT(Dist(q, ball), kClear);
        EXPECT_LT(Dist(q, ball), kClear + 2e-5);
        EXPECT_EQ(s.players[0].vel, (Vec2{}));
      }
    }
  }
}

TEST(RefereeTest, ClearingNearACornerMirrorsThroughTheBall) {
  // Ball at the corner-kick spot (51.5, 33), a player on the diagonal towards the flag: the
  // cleared point (58.18, 39.68) lies beyond both lines, so it is mirrored through the ball.
  const Params p = Quiet();
  WorldState s = World(p, {51.5, 33.0});
  s.mode = PlayMode::kCornerKickL;
  s.AddPlayer(p, Side::kRight, 1, {52.0, 33.5});
  ClearPlayersFromBall(p, &s, Side::kRight, 9.15);
  const Vec2 want = Vec2{51.5, 33.0} - Vec2::Polar(kClear + 1e-5, kPi / 4);
  ExpectVec(s.players[0].pos, want.x, want.y, 1e-9);

  // Beyond the goal line only (not the touch line): slid along the circle onto x = 57.5 on the
  // player's side of the ball, y = ball.y - r sin(acos(6 / r)) - 1e-5.
  WorldState t = World(p, {51.5, 33.0});
  t.mode = PlayMode::kCornerKickL;
  t.AddPlayer(p, Side::kRight, 1, {53.0, 32.0});
  ClearPlayersFromBall(p, &t, Side::kRight, 9.15);
  const double dy = kClear * std::sin(std::acos(6.0 / kClear));
  ExpectVec(t.players[0].pos, 57.5, 33.0 - dy - 1e-5, 1e-9);
}

TEST(RefereeTest, ClearingSlidesAlongTheCircleAtTheEdgeOfTheMargin) {
  // Edge case of the margin slide: the cleared point q = ball + (r + 1e-5) u crosses x = 57.5
  // while 57.5 - |ball.x| is still larger than r = 9.45, so acos((57.5 - |ball.x|) / r) gets an
  // argument > 1 and the slid position is NaN. The next clearing pass then sees a NaN distance,
  // takes it for coincident centres and puts the player at 45 degrees instead: finite, but far
  // from the slide point (57.5, ~0) that the rule gives (PHYSICS.md §11). Same for y = 39.
  // See the report.
  const Params p = Quiet();
  {
    WorldState s = World(p, {57.5 - kClear - 5e-6, 0.0});
    s.AddPlayer(p, Side::kRight, 1, {52.0, 0.0});
    ClearPlayersFromBall(p, &s, Side::kRight, 9.15);
    const Vec2 q = s.players[0].pos;
    ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
    EXPECT_LE(std::fabs(q.x), 57.5);
    EXPECT_GT(Dist(q, s.ball.pos), kClear);
    EXPECT_NEAR(q.x, 57.5, 1e-4) << "cleared to (" << q.x << ", " << q.y << ")";
    EXPECT_NEAR(q.y, 0.0, 0.02);
  }
  {
    WorldState s = World(p, {10.0, -(39.0 - kClear - 5e-6)});
    s.AddPlayer(p, Side::kLeft, 1, {10.0, -33.0});
    ClearPlayersFromBall(p, &s, Side::kLeft, 9.15);
    const Vec2 q = s.players[0].pos;
    ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
    EXPECT_LE(std::fabs(q.y), 39.0);
    EXPECT_GT(Dist(q, s.ball.pos), kClear);
    EXPECT_NEAR(q.y, -39.0, 1e-4) << "cleared to (" << q.x << ", " << q.y << ")";
    EXPECT_NEAR(q.x, 10.0, 0.02);
  }
}

// ---- Referee off ------------------------------------------------------------------------

TEST(RefereeTest, RefereeOffNothingHappensTheBallJustRollsOut) {
  const Params p = Quiet();
  const StepOptions off{.noise = false, .referee = false};
  WorldState s = World(p, {51.0, 2.0}, {2.0, 0.5});  // PHYSICS.md §14.10
  s.AddPlayer(p, Side::kRight, 1, {45.0, 0.0});
  const StepEvents ev = Step(p, &s, {}, off);
  EXPECT_FALSE(ev.goal_l);
  EXPECT_FALSE(ev.mode_changed);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
  EXPECT_EQ(s.score_l, 0);
  ExpectVec(s.ball.pos, 53.0, 2.5);
  ExpectVec(s.ball.vel, 1.88, 0.47);
  Step(p, &s, {}, off);
  ExpectVec(s.ball.pos, 54.88, 2.97);  // still rolling, behind the goal
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));

  WorldState t = World(p, {0.0, 33.9}, {0.0, 0.5});    // over the touch line
  for (int k = 0; k < 200; ++k) Step(p, &t, {}, off);  // also longer than drop_ball_time
  EXPECT_EQ(N(t.mode), N(PlayMode::kPlayOn));
  EXPECT_GT(t.ball.pos.y, 34.085);
  EXPECT_EQ(s.players[0].pos, (Vec2{45.0, 0.0}));
}

// rcssserver's free-kick referee places the players in the field every cycle of play_on (and of
// most restarts): a player beyond the pitch and its margin (|x| <= 57.5, |y| <= 39) goes to the
// nearest edge of that area, its velocity kept (Stadium::placePlayersInField). Found on the
// server: a supporting attacker running along y = -39.55 was shown at y = -39.
TEST(RefereeTest, PlayersBeyondTheMarginArePlacedOnItsNearestEdgeEveryCycle) {
  const Params p = Quiet();
  WorldState s = World(p, {0.0, 0.0});
  s.AddPlayer(p, Side::kLeft, 1, {20.0, -38.8});
  s.AddPlayer(p, Side::kLeft, 2, {57.4, 38.9});
  s.AddPlayer(p, Side::kRight, 1, {-57.4, 0.0});
  s.AddPlayer(p, Side::kRight, 2, {10.0, 38.5});
  s.players[0].vel = {0.1, -0.5};
  s.players[1].vel = {0.3, 0.2};
  s.players[2].vel = {-0.5, 0.0};
  s.players[3].vel = {0.0, 0.5};  // ends exactly on the edge: inside
  const double decay = s.players[0].type.player_decay;
  StepRef(p, &s);
  EXPECT_EQ(N(s.mode), N(PlayMode::kPlayOn));
  ExpectVec(s.players[0].pos, 20.1, -39.0);
  EXPECT_EQ(s.players[0].pos.y, -39.0);
  ExpectVec(s.players[0].vel, 0.1 * decay, -0.5 * decay);
  ExpectVec(s.players[1].pos, 57.5, 39.0);  // past the corner: the nearer edge is y = 39
  ExpectVec(s.players[2].pos, -57.5, 0.0);
  ExpectVec(s.players[2].vel, -0.5 * decay, 0.0);
  EXPECT_EQ(s.players[3].pos, (Vec2{10.0, 39.0}));
  ExpectVec(s.players[3].vel, 0.0, 0.5 * decay);

  // not with the referee off, nor in the catch referee's modes
  const StepOptions off{.noise = false, .referee = false};
  WorldState t = World(p, {0.0, 0.0});
  t.AddPlayer(p, Side::kLeft, 1, {20.0, -38.8});
  t.players[0].vel = {0.0, -0.5};
  Step(p, &t, {}, off);
  ExpectVec(t.players[0].pos, 20.0, -39.3);
  WorldState u = World(p, {-45.0, 0.0});
  u.mode = PlayMode::kCatchFaultL;
  u.AddPlayer(p, Side::kLeft, 1, {20.0, -38.8});
  u.players[0].vel = {0.0, -0.5};
  StepRef(p, &u);
  ExpectVec(u.players[0].pos, 20.0, -39.3);
}

TEST(RefereeTest, StepWithoutRefereeNeverChangesModeOrScoreInARestart) {
  const Params p = Quiet();
  const StepOptions off{.noise = false, .referee = false};
  WorldState s = World(p, {0.0, 0.0});
  s.mode = PlayMode::kKickOffL;
  s.AddPlayer(p, Side::kRight, 1, {1.0, 0.0});
  for (int k = 0; k < 150; ++k) Step(p, &s, {}, off);
  EXPECT_EQ(N(s.mode), N(PlayMode::kKickOffL));
  EXPECT_EQ(s.players[0].pos, (Vec2{1.0, 0.0}));  // no clearing
}

}  // namespace
}  // namespace stormer::sim
