// One simulation cycle in rcssserver v19's order (PHYSICS.md §3): command intake (§5 kick,
// §7 turn, §10 catch/tackle, move), dashes at step start (§6), per-object motion with noise,
// wind and goal posts (§4, §12), object collisions (§9), the referees (§11, referee.cc) and the
// stamina model (§8). Where the server has a quirk, this file does what the server does and
// says so.
#include "libsim/step.h"

#include <algorithm>
#include <cmath>

#include "libsim/collisions.h"
#include "libsim/referee.h"
#include "libsim/step_kernels.h"

namespace stormer::sim {

using namespace kernels;  // NOLINT: the cycle's pieces, shared with the batched model

namespace {

// ---- Phase A: command intake -------------------------------------------------------------

void IntakeKick(const Params& p, const StepOptions& opt, WorldState* s, int i, double power,
                double dir_deg, StepEvents* ev, double* best_kick) {
  Player& pl = s->players[i];
  pl.counts.kick++;
  pl.state_bits |= kKick;
  const KickModel k = KickForbidden(s->mode) ? KickModel{} : KickModelOf(p, pl, s->ball);
  if (!k.kickable) {
    pl.state_bits |= kKickFault;
    return;
  }
  Vec2 accel = KickAccelOf(p, k, pl, power, dir_deg);
  power = Clamp(power, p.minpower, p.maxpower);
  const double kick_rand = KickRand(p, pl);
  if (opt.noise && kick_rand > 0.0) {
    accel += PolarNoise(&s->rng, k.NoiseMax(kick_rand, power, p.maxpower));
  }
  s->ball.accel += accel;
  ev->ball_accelerated = true;
  ev->kicks++;
  // Last toucher: the kicker giving the larger acceleration this cycle.
  const double a2 = accel.R2();
  if (a2 > *best_kick) {
    *best_kick = a2;
    s->referee.last_toucher = i;
  }
  if (s->referee.holder == i) s->referee.holder = -1;
}

void IntakeTurn(const Params& p, const StepOptions& opt, WorldState* s, int i, double moment) {
  Player& pl = s->players[i];
  pl.counts.turn++;
  pl.body_pending = TurnedBody(p, opt, &s->rng, pl, moment);
}

void IntakeCatch(const Params& p, WorldState* s, int i, double dir_deg) {
  Player& pl = s->players[i];
  pl.counts.catch_++;
  const bool mode_ok = s->mode == PlayMode::kPlayOn ||
                       (s->mode >= PlayMode::kPenaltySetupL && s->mode <= PlayMode::kPenaltyScoreR);
  if (!pl.goalie || pl.catch_ban_left > 0 || !mode_ok) {
    pl.state_bits |= kCatchFault;
    return;
  }
  pl.catch_ban_left = p.catch_ban_cycle;
  const double axis = pl.body + Deg2Rad(Clamp(dir_deg, p.min_catch_angle, p.max_catch_angle));
  const Vec2 rel = (s->ball.pos - pl.pos).Rotated(-axis);
  const double stretch = pl.type.catchable_area_l_stretch;
  const double l_max = p.catchable_area_l * stretch;
  const double l_min = p.catchable_area_l * (2.0 - stretch);
  if (rel.x < 0.0 || rel.x > l_max || std::fabs(rel.y) > 0.5 * p.catchable_area_w) {
    pl.state_bits |= kCatchFault;
    return;
  }
  double prob = p.catch_probability;
  if (rel.x > l_min && l_max > l_min) {
    prob = Clamp(p.catch_probability * (1.0 - (rel.x - l_min) / (l_max - l_min)), 0.0, 1.0);
  }
  if (!s->rng.Bernoulli(prob)) {
    // Probabilistic failure: reverse the ball's velocity component along the catch axis.
    const Vec2 axis_u = Vec2::Polar(1.0, axis);
    const double along = s->ball.vel.Dot(axis_u);
    s->ball.accel += axis_u * (-2.0 * along);
    pl.state_bits |= kCatchFault;
    return;
  }
  pl.state_bits |= kCatch;
  const Vec2 to_ball = s->ball.pos - pl.pos;
  const double d = to_ball.R();
  const double want = p.ball_size + pl.type.player_size;
  if (d > 0.0) pl.pos = s->ball.pos - to_ball * (want / d);
  pl.body = to_ball.Th();
  pl.body_pending = pl.body;
  pl.vel = {};
  s->ball.vel = {};
  s->ball.accel = {};
  s->referee.holder = i;
  s->referee.last_toucher = i;
  RefereeOnCatch(p, s, i);
}

void IntakeTackle(const Params& p, const StepOptions& opt, WorldState* s, int i, double dir_deg,
                  StepEvents* ev) {
  Player& pl = s->players[i];
  pl.counts.tackle++;
  pl.tackle_cycles_left = p.tackle_cycles;
  pl.state_bits |= kTackle;
  const bool forbidden = KickForbidden(s->mode) && s->mode != PlayMode::kCatchFaultL &&
                         s->mode != PlayMode::kCatchFaultR;
  const Vec2 rel = (s->ball.pos - pl.pos).Rotated(-pl.body);
  const double reach = rel.x > 0.0 ? p.tackle_dist : p.tackle_back_dist;
  double fail = 1.0;
  if (reach > 1e-5) {
    fail = std::pow(std::fabs(rel.x) / reach, p.tackle_exponent) +
           std::pow(std::fabs(rel.y) / p.tackle_width, p.tackle_exponent);
  }
  if (forbidden || fail >= 1.0 || !s->rng.Bernoulli(1.0 - fail)) {
    pl.state_bits |= kTackleFault;
    return;
  }
  const double theta = Deg2Rad(Clamp(dir_deg, p.minmoment, p.maxmoment));
  double eff = (p.max_back_tackle_power +
                (p.max_tackle_power - p.max_back_tackle_power) * (1.0 - std::fabs(theta) / kPi)) *
               p.tackle_power_rate;
  eff *= 1.0 - 0.5 * std::fabs(rel.Th()) / kPi;
  Vec2 accel = Vec2::Polar(eff, pl.body + theta);
  const double kick_rand = KickRand(p, pl);
  if (opt.noise && kick_rand > 0.0) {
    const double pos_rate = 0.5 + 0.5 * (1.0 - fail);
    const double speed_rate = 0.5 + 0.5 * (s->ball.vel.R() / (p.ball_speed_max * p.ball_decay));
    const double max_rand = kick_rand * p.tackle_rand_factor * (pos_rate + speed_rate);
    accel += PolarNoise(&s->rng, max_rand);
  }
  s->ball.accel += accel;
  ev->ball_accelerated = true;
  s->referee.last_toucher = i;
  if (s->referee.holder >= 0) s->referee.holder = -1;
}

void IntakeMove(const Params& p, WorldState* s, int i, double x, double y) {
  Player& pl = s->players[i];
  const bool free_move = s->mode == PlayMode::kBeforeKickOff || s->mode == PlayMode::kAfterGoalL ||
                         s->mode == PlayMode::kAfterGoalR;
  const bool goalie_move = s->referee.holder == i && pl.goalie_moves < p.goalie_max_moves &&
                           (s->mode == PlayMode::kFreeKickL || s->mode == PlayMode::kFreeKickR);
  if (!free_move && !goalie_move) return;
  // rcssserver moves a player wherever the numbers say (its parser reads no NaN). Here a
  // non-finite target is no move at all and a finite one is clamped onto the pitch and its
  // margin, the area the referee's clearing keeps players in: a target such as 1e308 would put
  // the player where his distances overflow to infinity and his separations to NaN.
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  x = Clamp(x, -(kPitchHalfLength + kPitchMargin), kPitchHalfLength + kPitchMargin);
  y = Clamp(y, -(kPitchHalfWidth + kPitchMargin), kPitchHalfWidth + kPitchMargin);
  pl.counts.move++;
  // A right-team client's coordinates are mirrored.
  pl.pos = pl.side == Side::kLeft ? Vec2{x, y} : Vec2{-x, -y};
  pl.vel = {};
  pl.accel = {};
  if (goalie_move) {
    pl.goalie_moves++;
    s->ball.pos = pl.pos + Vec2::Polar(pl.type.player_size + p.ball_size, pl.body);
  }
  ResolveCollisions(p, s);
}

void IntakeTurnNeck(const Params& p, WorldState* s, int i, double moment) {
  Player& pl = s->players[i];
  pl.counts.turn_neck++;
  const double m = Deg2Rad(Clamp(moment, p.minneckmoment, p.maxneckmoment));
  pl.neck_pending = Clamp(pl.neck + m, Deg2Rad(p.minneckang), Deg2Rad(p.maxneckang));
}

// ---- Phase B2: object motion (PHYSICS.md §4) ----------------------------------------------

// The post circle centre nearest to q (the one in q's quadrant).
Vec2 NearestPost(Vec2 q, double goal_half_width) {
  const double py = goal_half_width + kGoalPostRadius;
  return {q.x > 0.0 ? kPostX : -kPostX, q.y > 0.0 ? py : -py};
}

// First intersection parameter in (0, 1] of segment a->b with a circle, or -1.
double SegmentCircle(Vec2 a, Vec2 b, Vec2 c, double r) {
  const Vec2 d = b - a;
  const Vec2 f = a - c;
  const double A = d.R2();
  if (A <= 0.0) return -1.0;
  const double B = 2.0 * f.Dot(d);
  const double C = f.R2() - r * r;
  const double disc = B * B - 4.0 * A * C;
  if (disc <= 0.0) return -1.0;  // tangent touch is not a hit
  const double sq = std::sqrt(disc);
  const double t1 = (-B - sq) / (2.0 * A);
  if (t1 > 0.0 && t1 <= 1.0) return t1;
  return -1.0;
}

// Goal posts: push out of a post and reflect, then a swept test along the step
// (PHYSICS.md §4.5). Returns true on a post collision; *pos, *vel updated, *target = new pos.

void MoveAll(const Params& p, const StepOptions& opt, WorldState* s, StepEvents* ev) {
  const double wind_rand = p.wind_none ? 0.0 : s->wind_rand;
  const Vec2 wind = p.wind_none ? Vec2{} : s->wind;
  // Order: the server shuffles {ball, players} before the per-object updates; the objects do
  // not interact there, and our noise draws are i.i.d., so a fixed order gives the same
  // distribution (PHYSICS.md §3 B2) and saves a shuffle.
  // The generator in a local, so that its state stays in registers across the objects' draws
  // instead of going through memory at every draw.
  Rng rng = s->rng;
  if (s->referee.holder >= 0) {
    ev->ball_vel_after_accel = s->ball.vel;
  } else {
    ev->post_collision =
        MoveBall(p, opt, wind, wind_rand, &rng, &s->ball, &ev->ball_vel_after_accel);
  }
  for (int i = 0; i < s->num_players; ++i) {
    MovePlayer(p, opt, wind, wind_rand, &rng, &s->players[i]);
  }
  s->rng = rng;
  if (ResolveCollisions(p, s, &ev->random_separations)) ev->ball_collided = true;
  if (s->referee.holder >= 0) {
    const Player& g = s->players[s->referee.holder];
    s->ball.pos = g.pos + Vec2::Polar(g.type.player_size + p.ball_size, g.body);
    s->ball.vel = {};
  }
}

}  // namespace

bool kernels::CollidePosts(const Params& p, double radius, Rng* rng, Vec2* pos, Vec2* vel,
                           Vec2* target) {
  const double half = 0.5 * p.goal_width;
  const double R = kGoalPostRadius + radius;
  bool hit = false;
  // a. Inside a post circle: out radially, reflect the velocity.
  for (int guard = 0; guard < 10; ++guard) {
    const Vec2 c = NearestPost(*pos, half);
    Vec2 rel = *pos - c;
    if (rel.R2() >= R * R) break;
    hit = true;
    double d = rel.R();
    if (d <= 0.0 || !std::isfinite(R / d)) {  // on the centre (or too close to scale out from)
      double cs, sn;
      rng->UnitCircle(&cs, &sn);
      rel = {cs, sn};
      d = 1.0;
    }
    Vec2 out = c + rel * (R / d);
    // Nudged out until strictly outside. |out - c| is R up to rounding, so one or two factors
    // of 1.01 do; the guard bounds the loop for any input (kGoalPostRadius + the largest valid
    // radius, 10.06 m, keeps R * R finite: params_table.h).
    for (int nudge = 0; nudge < 64 && (out - c).R2() <= R * R; ++nudge) {
      out = c + (out - c) * 1.01;
    }
    *pos = out;
    if (vel->x != 0.0 || vel->y != 0.0) {
      const Vec2 n = (*pos - c) / (*pos - c).R();
      *vel -= n * (2.0 * vel->Dot(n));
    }
  }
  // b. Swept test along the step.
  Vec2 q = *pos + *vel;
  for (int guard = 0; guard < 10 && !(q == *pos); ++guard) {
    const Vec2 c1 = NearestPost(*pos, half);
    const Vec2 c2 = NearestPost(q, half);
    double t = SegmentCircle(*pos, q, c1, R);
    Vec2 c = c1;
    if (t < 0.0 && !(c2 == c1)) {
      t = SegmentCircle(*pos, q, c2, R);
      c = c2;
    }
    if (t < 0.0) break;
    hit = true;
    const Vec2 hit_pt = *pos + (q - *pos) * t;
    Vec2 rem = q - hit_pt;
    const double theta = (c - hit_pt).Th();
    // The server nudges by polar(1e-10, theta + 180) with 180 taken as radians.
    *pos = hit_pt + Vec2::Polar(1e-10, theta + 180.0);
    const Vec2 n = Vec2::Polar(1.0, theta);
    rem -= n * (2.0 * rem.Dot(n));
    const double speed = vel->R();
    const double rem_len = rem.R();
    if (rem_len > 0.0) *vel = rem * (speed / rem_len);
    q = *pos + rem;
  }
  *target = q;
  return hit;
}

bool Kickable(const Params& p, const WorldState& s, int i) {
  const Player& pl = s.players[i];
  const double r = pl.type.player_size + p.ball_size + pl.type.kickable_margin;
  return (s.ball.pos - pl.pos).R2() <= r * r;
}

KickModel KickModelOf(const Params& p, const Player& pl, const Ball& ball) {
  KickModel k;
  const Vec2 rel = ball.pos - pl.pos;
  const double r = pl.type.player_size + p.ball_size + pl.type.kickable_margin;
  k.kickable = rel.R2() <= r * r;
  if (!k.kickable) return k;
  k.dir_diff = std::fabs(NormalizeAngle(rel.Th() - pl.body));
  k.dist_ball = rel.R() - pl.type.player_size - p.ball_size;
  k.rate = 1.0 - 0.25 * k.dir_diff / kPi - 0.25 * k.dist_ball / pl.type.kickable_margin;
  k.pos_rate = 0.5 + 0.25 * (k.dir_diff / kPi + k.dist_ball / pl.type.kickable_margin);
  k.speed_rate = 0.5 + 0.5 * (ball.vel.R() / (p.ball_speed_max * p.ball_decay));
  return k;
}

Vec2 KickAccel(const Params& p, const WorldState& s, int i, double power, double dir_deg) {
  const Player& pl = s.players[i];
  const KickModel k = KickModelOf(p, pl, s.ball);
  if (!k.kickable) return {};
  return KickAccelOf(p, k, pl, power, dir_deg);
}

StepEvents Step(const Params& p, WorldState* s, std::span<const Command> commands,
                const StepOptions& opt) {
  StepEvents ev;
  const int n = s->num_players;
  PendingDash dashes[WorldState::kMaxPlayers];  // valid where dash_mask has the bit
  uint32_t dash_mask = 0;
  double best_kick = -1.0;

  // Per-cycle state bits start afresh; tackle bits stay while the tackle lock lasts.
  for (int i = 0; i < n; ++i) {
    BeginCycle(&s->players[i]);
  }

  // Phase A: intake, in player index order.
  const int nc = std::min<int>(n, static_cast<int>(commands.size()));
  for (int i = 0; i < nc; ++i) {
    const Command& c = commands[i];
    Player& pl = s->players[i];
    const bool locked = pl.tackle_cycles_left > 0;
    if (!locked) {
      switch (c.type) {
        case CommandType::kNone:
          break;
        case CommandType::kKick:
          IntakeKick(p, opt, s, i, c.power, c.dir, &ev, &best_kick);
          break;
        case CommandType::kDash:
          pl.counts.dash++;
          dash_mask |= 1u << i;
          dashes[i].left = ClampLeg(p, c.left);
          dashes[i].right = ClampLeg(p, c.right);
          break;
        case CommandType::kTurn:
          IntakeTurn(p, opt, s, i, c.dir);
          break;
        case CommandType::kCatch:
          IntakeCatch(p, s, i, c.dir);
          break;
        case CommandType::kTackle:
          IntakeTackle(p, opt, s, i, c.dir, &ev);
          break;
        case CommandType::kMove:
          IntakeMove(p, s, i, c.x, c.y);
          break;
      }
    }
    if (c.turn_neck) IntakeTurnNeck(p, s, i, c.neck_moment);
  }

  // Phase B1: dashes at step start, then the per-cycle lock counters tick down.
  for (int i = 0; i < n; ++i) {
    if (dash_mask & (1u << i)) ApplyDash(p, opt, &s->rng, &s->players[i], dashes[i]);
    Player& pl = s->players[i];
    if (pl.tackle_cycles_left > 0) pl.tackle_cycles_left--;
  }

  // Phase B2: motion by play mode.
  const PlayMode mode_before = s->mode;
  ev.ball_vel_after_accel = s->ball.vel;
  s->cycle++;
  if (s->mode == PlayMode::kBeforeKickOff) {
    for (int i = 0; i < n; ++i) {
      Player& pl = s->players[i];
      pl.body = pl.body_pending;
      pl.neck = pl.neck_pending;
      pl.vel = {};
      pl.accel = {};
    }
  } else if (s->mode == PlayMode::kTimeOver) {
    // Nothing moves after the final whistle.
  } else if (ClockStopped(s->mode)) {
    s->referee.holder = -1;
    MoveAll(p, opt, s, &ev);
    if (opt.referee) RunReferees(p, s, &ev);
    if (s->mode != mode_before) s->time++;
  } else {
    MoveAll(p, opt, s, &ev);
    s->time++;
    if (opt.referee) RunReferees(p, s, &ev);
  }
  ev.mode_changed = s->mode != mode_before;

  // Phase B4: stamina and goalie catch ban.
  for (int i = 0; i < n; ++i) {
    Player& pl = s->players[i];
    UpdateStamina(p, &pl);
    if (pl.catch_ban_left > 0) pl.catch_ban_left--;
  }
  return ev;
}

}  // namespace stormer::sim
