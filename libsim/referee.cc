// The referees that move things (PHYSICS.md §11), in the server's order: ball stuck, free kick
// (per-cycle clearing, the players beyond the margin placed on its edge, which PHYSICS.md does
// not list but rcssserver's FreeKickRef does every cycle, and the end of restarts), touch (goal,
// goal line, touch line, the after-goal pause and the kick-off). The mode is changed through
// ChangeMode, which applies the clearing that a mode change itself triggers.
#include "libsim/referee.h"

#include <cmath>

#include "libsim/collisions.h"

namespace stormer::sim {
namespace {

constexpr int kAfterGoalWait = 50;
constexpr double kMaxX = kPitchHalfLength + kPitchMargin;  // 57.5
constexpr double kMaxY = kPitchHalfWidth + kPitchMargin;   // 39

Side Other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }

bool IsRestart(PlayMode m, PlayMode base_l) {
  return m == base_l || m == Sided(base_l, Side::kRight);
}
Side SideOf(PlayMode m, PlayMode base_l) { return m == base_l ? Side::kLeft : Side::kRight; }

bool IndirectMode(PlayMode m) {
  return m == PlayMode::kBackPassL || m == PlayMode::kBackPassR || m == PlayMode::kFoulChargeL ||
         m == PlayMode::kFoulChargeR || m == PlayMode::kFoulPushL || m == PlayMode::kFoulPushR ||
         m == PlayMode::kIndirectFreeKickL || m == PlayMode::kIndirectFreeKickR;
}

// Ball inside a team's penalty area enlarged by `margin` (side: whose goal).
bool InPenaltyArea(Side side, Vec2 q, double margin) {
  const double sx = side == Side::kLeft ? -1.0 : 1.0;
  const double x = q.x * sx;
  return x >= kPitchHalfLength - kPenaltyAreaLength - margin && x <= kPitchHalfLength + margin &&
         std::fabs(q.y) <= kPenaltyAreaHalfWidth + margin;
}

// Places one player cleared from the ball (server clearPlayersFromBall geometry).
Vec2 ClearedPosition(Vec2 ball, Vec2 pos, double r, bool indirect, bool ball_at_corner) {
  Vec2 d = pos - ball;
  const double l = d.R();
  Vec2 q = (l > 0.0) ? ball + d * ((r + 1e-5) / l) : ball + Vec2::Polar(r + 1e-5, kPi / 4.0);
  auto mirror = [&](Vec2 v) { return ball - (v - ball); };
  if (ball_at_corner && std::fabs(q.x) > kPitchHalfLength && std::fabs(q.y) > kPitchHalfWidth) {
    q = mirror(q);
  }
  if (indirect && std::fabs(q.x) > kPitchHalfLength && q.x != ball.x) {
    const double tangent = (q.y - ball.y) / (q.x - ball.x);
    q.x = q.x > 0.0 ? kPitchHalfLength : -kPitchHalfLength;
    q.y = ball.y + tangent * (q.x - ball.x);
  }
  // Slide along the clearing circle back onto the outer margin. (A ball beyond the margin by
  // more than r, which a fast ball can be, puts the player on the margin level with it: the
  // cosine is clamped to [-1, 1] rather than giving acos a NaN.)
  if (std::fabs(q.x) > kMaxX) {
    const double theta =
        std::acos(std::fmax(-1.0, std::fmin(1.0, (kMaxX - std::fabs(ball.x)) / r)));
    const double dy = std::fabs(r * std::sin(theta));
    q.x = q.x < 0.0 ? -kMaxX : kMaxX;
    q.y = ball.y + (q.y < ball.y ? -dy - 1e-5 : dy + 1e-5);
  }
  if (std::fabs(q.y) > kMaxY) {
    const double theta =
        std::acos(std::fmax(-1.0, std::fmin(1.0, (kMaxY - std::fabs(ball.y)) / r)));
    const double dx = std::fabs(r * std::sin(theta));
    q.x = ball.x + (q.x < ball.x ? -dx - 1e-5 : dx + 1e-5);
    q.y = q.y < 0.0 ? -kMaxY : kMaxY;
  }
  if (std::fabs(q.x) > kMaxX || std::fabs(q.y) > kMaxY) q = mirror(q);
  return q;
}

void ClearImpl(const Params& p, WorldState* s, bool all, Side side, double clear_dist) {
  const bool indirect = IndirectMode(s->mode);
  const Vec2 ball = s->ball.pos;
  const bool ball_at_corner =
      std::fabs(ball.x) > kMaxX - clear_dist && std::fabs(ball.y) > kMaxY - clear_dist;
  for (int pass = 0; pass < 10; ++pass) {
    bool moved = false;
    for (int i = 0; i < s->num_players; ++i) {
      Player& pl = s->players[i];
      if (!all && pl.side != side) continue;
      if (indirect && std::fabs(pl.pos.x) >= kPitchHalfLength) continue;
      const double r = clear_dist + pl.type.player_size;
      if ((pl.pos - ball).R2() > r * r) continue;
      pl.pos = ClearedPosition(ball, pl.pos, r, indirect, ball_at_corner);
      pl.vel = {};
      pl.accel = {};
      moved = true;
    }
    if (!moved) break;
    ResolveCollisions(p, s);
  }
}

// Changes the play mode; a change into a restart clears the defending team from the ball.
void ChangeMode(const Params& p, WorldState* s, PlayMode mode) {
  s->mode = mode;
  s->referee.restart_cycles = 0;
  if (mode != PlayMode::kPlayOn) s->referee.last_toucher = -1;
  const PlayMode clear_modes[] = {PlayMode::kKickOffL,    PlayMode::kKickInL,
                                  PlayMode::kFreeKickL,   PlayMode::kIndirectFreeKickL,
                                  PlayMode::kCornerKickL, PlayMode::kGoalKickL};
  for (PlayMode base : clear_modes) {
    if (IsRestart(mode, base)) {
      ClearPlayersFromBall(p, s, Other(SideOf(mode, base)), kCentreCircleRadius);
      return;
    }
  }
  if (mode == PlayMode::kDropBall) ClearAllPlayersFromBall(p, s, kCentreCircleRadius);
}

void PlaceBall(WorldState* s, Vec2 pos) {
  s->ball.pos = pos;
  s->ball.vel = {};
  s->ball.accel = {};
  s->referee.holder = -1;
}

// Every live player outside the pitch and its margin (|x| <= 57.5, |y| <= 39, edges inside)
// goes to the nearest edge of that area, its velocity kept: rcssserver's
// Stadium::placePlayersInField (RArea::nearestEdge: the nearer of the goal-line-parallel and
// the touch-line-parallel edges, the other coordinate clamped; on a tie the touch-line one).
void PlacePlayersInField(WorldState* s) {
  for (int i = 0; i < s->num_players; ++i) {
    Vec2& q = s->players[i].pos;
    if (q.x >= -kMaxX && q.x <= kMaxX && q.y >= -kMaxY && q.y <= kMaxY) continue;
    const double dx = std::fmin(std::fabs(q.x + kMaxX), std::fabs(q.x - kMaxX));
    const double dy = std::fmin(std::fabs(q.y + kMaxY), std::fabs(q.y - kMaxY));
    if (dx < dy) {
      q.x = std::fabs(q.x + kMaxX) < std::fabs(q.x - kMaxX) ? -kMaxX : kMaxX;
      q.y = std::fmin(std::fmax(q.y, -kMaxY), kMaxY);
    } else {
      q.x = std::fmin(std::fmax(q.x, -kMaxX), kMaxX);
      q.y = std::fabs(q.y + kMaxY) < std::fabs(q.y - kMaxY) ? -kMaxY : kMaxY;
    }
  }
}

// The modes the server's free-kick referee leaves to others (the catch referee's, the free-kick
// faults, the penalty shoot-out): it neither places the players in the field nor clears them.
bool FreeKickRefereeSkips(PlayMode m) {
  return IsRestart(m, PlayMode::kCatchFaultL) || IsRestart(m, PlayMode::kBackPassL) ||
         IsRestart(m, PlayMode::kFreeKickFaultL) ||
         (m >= PlayMode::kPenaltySetupL && m <= PlayMode::kPenaltyScoreR);
}

// A drop ball: the ball placed (clamped onto the pitch), everybody cleared from it and placed in
// the field, and play on at once (the server's awardDropBall changes to drop_ball and straight
// on to play_on); the step's events show it (drop_ball).
void DropBall(const Params& p, WorldState* s, Vec2 pos, StepEvents* ev) {
  ev->drop_ball = true;
  pos.x = std::fmax(-kPitchHalfLength, std::fmin(kPitchHalfLength, pos.x));
  pos.y = std::fmax(-kPitchHalfWidth, std::fmin(kPitchHalfWidth, pos.y));
  PlaceBall(s, pos);
  ChangeMode(p, s, PlayMode::kDropBall);
  PlacePlayersInField(s);
  ChangeMode(p, s, PlayMode::kPlayOn);
}

// Kick-off after a goal (PHYSICS.md §11): ball to the centre, clearing, then placement of
// every player into his own half and out of the centre circle for the defending team.
void KickOff(const Params& p, WorldState* s, Side kicking) {
  PlaceBall(s, {0.0, 0.0});
  ChangeMode(p, s, Sided(PlayMode::kKickOffL, kicking));
  for (int i = 0; i < s->num_players; ++i) {
    Player& pl = s->players[i];
    const double size = pl.type.player_size;
    if (pl.side == Side::kLeft && pl.pos.x > 0.0) {
      if (p.forbid_kick_off_offside) {
        pl.pos = {-size, pl.pos.y};
      } else {
        pl.pos = {s->rng.Uniform(-kPitchHalfLength, 0.0),
                  s->rng.Uniform(-kPitchHalfWidth, kPitchHalfWidth)};
      }
    } else if (pl.side == Side::kRight && pl.pos.x < 0.0) {
      if (p.forbid_kick_off_offside) {
        pl.pos = {size, pl.pos.y};
      } else {
        pl.pos = {s->rng.Uniform(0.0, kPitchHalfLength),
                  s->rng.Uniform(-kPitchHalfWidth, kPitchHalfWidth)};
      }
    }
    if (pl.side != kicking) {
      const double r = kCentreCircleRadius + size;
      const double d = pl.pos.R();
      if (d <= r) pl.pos = d > 0.0 ? pl.pos * (r / d) : Vec2{r, 0.0};
    }
  }
}

// The goal-line test for the goal of `side` (the server's crossGoalLine).
bool CrossedGoalLine(const Params& p, Side side, Vec2 prev, Vec2 now) {
  const double line = kPitchHalfLength + p.ball_size;
  const double post_y = 0.5 * p.goal_width + kGoalPostRadius;
  const double sx = side == Side::kLeft ? -1.0 : 1.0;
  if (prev.x == now.x) return false;
  if (std::fabs(now.x) <= line) return false;
  if (std::fabs(prev.x) > line) return false;
  if (sx * now.x <= 0.0) return false;
  if (std::fabs(prev.y) > post_y && std::fabs(prev.x) > kPitchHalfLength) return false;
  const double gradient = (now.y - prev.y) / (now.x - prev.x);
  const double offset = prev.y - gradient * prev.x;
  const double y = gradient * (line * sx) + offset;
  return std::fabs(y) <= post_y;
}

void Goal(const Params& p, WorldState* s, Side scorer, StepEvents* ev) {
  (void)p;
  if (scorer == Side::kLeft) {
    s->score_l++;
    ev->goal_l = true;
  } else {
    s->score_r++;
    ev->goal_r = true;
  }
  s->ball.vel = {};
  s->ball.accel = {};
  s->mode = Sided(PlayMode::kAfterGoalL, scorer);
  s->referee.after_goal_cycles = 0;
  s->referee.restart_cycles = 0;
  s->referee.last_toucher = -1;
}

void TouchReferee(const Params& p, WorldState* s, StepEvents* ev) {
  const PlayMode m = s->mode;
  if (m == PlayMode::kAfterGoalL || m == PlayMode::kAfterGoalR) {
    if (++s->referee.after_goal_cycles > kAfterGoalWait) {
      KickOff(p, s, m == PlayMode::kAfterGoalL ? Side::kRight : Side::kLeft);
    }
    return;
  }
  if (ClockStopped(m) || m == PlayMode::kBeforeKickOff || m == PlayMode::kTimeOver) return;
  const Vec2 prev = s->referee.prev_ball_pos;
  const Vec2 now = s->ball.pos;
  const bool ball_held = s->referee.holder >= 0;
  for (Side goal_side : {Side::kLeft, Side::kRight}) {
    if (m == PlayMode::kIndirectFreeKickL || m == PlayMode::kIndirectFreeKickR) break;
    if (!CrossedGoalLine(p, goal_side, prev, now)) continue;
    const Side scorer = Other(goal_side);
    if (ball_held && s->players[s->referee.holder].side == scorer) continue;
    Goal(p, s, scorer, ev);
    return;
  }
  const double line_x = kPitchHalfLength + p.ball_size;
  const double line_y = kPitchHalfWidth + p.ball_size;
  const int toucher = s->referee.last_toucher;
  if (std::fabs(now.x) > line_x) {
    // Over the goal line outside the goal: corner kick or goal kick.
    ev->ball_out = true;
    const Side owner = now.x < 0.0 ? Side::kLeft : Side::kRight;
    const double sy = now.y < 0.0 ? -1.0 : 1.0;
    const double sx = now.x < 0.0 ? -1.0 : 1.0;
    if (toucher >= 0 && s->players[toucher].side == owner) {
      PlaceBall(s, {sx * (kPitchHalfLength - kCornerKickMargin),
                    sy * (kPitchHalfWidth - kCornerKickMargin)});
      ChangeMode(p, s, Sided(PlayMode::kCornerKickL, Other(owner)));
    } else {
      PlaceBall(s, {sx * (kPitchHalfLength - kGoalAreaLength), sy * kGoalAreaHalfWidth});
      ChangeMode(p, s, Sided(PlayMode::kGoalKickL, owner));
    }
    return;
  }
  if (std::fabs(now.y) > line_y) {
    ev->ball_out = true;
    const Vec2 spot{std::fmax(-kPitchHalfLength, std::fmin(kPitchHalfLength, now.x)),
                    now.y < 0.0 ? -kPitchHalfWidth : kPitchHalfWidth};
    if (toucher < 0) {
      DropBall(p, s, spot, ev);
    } else {
      PlaceBall(s, spot);
      ChangeMode(p, s, Sided(PlayMode::kKickInL, Other(s->players[toucher].side)));
    }
  }
}

// Opponents of the goal-kick taker out of the penalty area enlarged by their own size.
void GoalKickClearing(WorldState* s, Side taker) {
  const double sx = taker == Side::kLeft ? -1.0 : 1.0;
  for (int i = 0; i < s->num_players; ++i) {
    Player& pl = s->players[i];
    if (pl.side == taker) continue;
    const double size = pl.type.player_size;
    const double x_in = kPitchHalfLength - kPenaltyAreaLength - size;  // 35.7 for size 0.3
    const double x_out = kPitchHalfLength + size;
    const double y_max = kPenaltyAreaHalfWidth + size;
    const double ax = pl.pos.x * sx;
    if (ax < x_in || ax > x_out || std::fabs(pl.pos.y) > y_max) continue;
    const double d_in = ax - x_in;
    const double d_out = x_out - ax;
    const double d_y = y_max - std::fabs(pl.pos.y);
    // The nearest edge; when that is the one behind the goal line, the player goes to the
    // field-side edge instead, so both x cases end at x_in.
    if (d_y < d_in && d_y < d_out) {
      pl.pos.y = pl.pos.y < 0.0 ? -y_max : y_max;
    } else {
      pl.pos.x = sx * x_in;
    }
  }
}

void BallStuckReferee(const Params& p, WorldState* s, StepEvents* ev) {
  if (s->mode != PlayMode::kPlayOn) {
    s->referee.stuck_cycles = 0;
    s->referee.stuck_ref = s->ball.pos;
    return;
  }
  if ((s->ball.pos - s->referee.stuck_ref).R2() > p.ball_stuck_area * p.ball_stuck_area) {
    s->referee.stuck_ref = s->ball.pos;
    s->referee.stuck_cycles = 0;
    return;
  }
  if (++s->referee.stuck_cycles >= p.drop_ball_time) {
    s->referee.stuck_cycles = 0;
    DropBall(p, s, s->ball.pos, ev);
  }
}

void FreeKickReferee(const Params& p, WorldState* s, StepEvents* ev) {
  const PlayMode m = s->mode;
  if (FreeKickRefereeSkips(m)) return;
  // every cycle, play on included, before the restart's clearing (goal kicks: after theirs)
  if (!IsRestart(m, PlayMode::kGoalKickL)) PlacePlayersInField(s);
  if (m == PlayMode::kPlayOn) return;
  if (m == PlayMode::kAfterGoalL || m == PlayMode::kAfterGoalR) {
    ClearPlayersFromBall(p, s, m == PlayMode::kAfterGoalL ? Side::kLeft : Side::kRight,
                         kCentreCircleRadius);
    return;
  }
  const PlayMode per_cycle[] = {PlayMode::kKickOffL, PlayMode::kKickInL, PlayMode::kFreeKickL,
                                PlayMode::kIndirectFreeKickL, PlayMode::kCornerKickL};
  for (PlayMode base : per_cycle) {
    if (!IsRestart(m, base)) continue;
    ClearPlayersFromBall(p, s, Other(SideOf(m, base)), kCentreCircleRadius);
    if (s->ball.vel.x != 0.0 || s->ball.vel.y != 0.0) {
      ChangeMode(p, s, PlayMode::kPlayOn);
    } else if (++s->referee.restart_cycles >= p.drop_ball_time) {
      DropBall(p, s, s->ball.pos, ev);
    }
    return;
  }
  if (IsRestart(m, PlayMode::kGoalKickL)) {
    const Side taker = SideOf(m, PlayMode::kGoalKickL);
    GoalKickClearing(s, taker);
    PlacePlayersInField(s);
    const Vec2 b = s->ball.pos;
    if (!InPenaltyArea(Side::kLeft, b, p.ball_size) &&
        !InPenaltyArea(Side::kRight, b, p.ball_size)) {
      ChangeMode(p, s, PlayMode::kPlayOn);
    } else if (++s->referee.restart_cycles >= p.drop_ball_time) {
      DropBall(p, s, s->ball.pos, ev);
    }
  }
}

}  // namespace

void ClearPlayersFromBall(const Params& p, WorldState* s, Side side, double clear_dist) {
  ClearImpl(p, s, false, side, clear_dist);
}

void ClearAllPlayersFromBall(const Params& p, WorldState* s, double clear_dist) {
  ClearImpl(p, s, true, Side::kLeft, clear_dist);
}

void RefereeOnCatch(const Params& p, WorldState* s, int goalie) {
  const Side side = s->players[goalie].side;
  if (InPenaltyArea(side, s->ball.pos, p.ball_size)) {
    ChangeMode(p, s, Sided(PlayMode::kFreeKickL, side));
    s->referee.holder = goalie;
    s->players[goalie].goalie_moves = 0;
  } else {
    s->referee.holder = -1;
    ChangeMode(p, s, Sided(PlayMode::kCatchFaultL, side));
  }
}

void RunReferees(const Params& p, WorldState* s, StepEvents* ev) {
  BallStuckReferee(p, s, ev);
  FreeKickReferee(p, s, ev);
  TouchReferee(p, s, ev);
  s->referee.prev_ball_pos = s->ball.pos;
}

}  // namespace stormer::sim
