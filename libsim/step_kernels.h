// The per-object pieces of one simulation cycle (PHYSICS.md §4-§8), shared by the scalar Step
// (step.cc) and the batched model successors (model_batch.cc), so that both run the same
// arithmetic and stay bit-identical by construction. Internal to libsim: not a public API.
#pragma once

#include <algorithm>
#include <cmath>

#include "libsim/command.h"
#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/rng.h"
#include "libsim/step.h"
#include "libsim/world_state.h"

namespace stormer::sim::kernels {

inline constexpr double kPostX = kPitchHalfLength - kGoalPostRadius;  // post centre |x| = 52.44

inline double Clamp(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }

// The player_rand a player's actions and motion use (team_actuator_noise scales it).
inline double PlayerRand(const Params& p, const Player& pl) {
  double r = p.player_rand;
  if (p.team_actuator_noise) r *= (pl.side == Side::kLeft) ? p.prand_factor_l : p.prand_factor_r;
  return r;
}

inline double KickRand(const Params& p, const Player& pl) {
  double r = pl.type.kick_rand;
  if (p.team_actuator_noise) {
    r *= (pl.side == Side::kLeft) ? p.kick_rand_factor_l : p.kick_rand_factor_r;
  }
  return r;
}

// The server's polar noise: radius ~ U[0, |max_r|] and, independently, a uniform direction
// (a negative max_r, from a negative kick power, gives the same distribution). For a point q
// uniform in the unit disc, |q|^2 ~ U[0, 1] and q/|q| is uniform and independent of |q|, so
// |max_r|*|q|^2 * q/|q| = |max_r|*|q|*q has exactly that distribution, from two uniforms and
// one square root. Like the server, a range below 1e-10 draws nothing.
inline Vec2 PolarNoise(Rng* rng, double max_r) {
  const double m = std::fabs(max_r);
  if (m < 1e-10) return {};
  for (;;) {
    const double x = 2.0 * rng->Uniform01() - 1.0;
    const double y = 2.0 * rng->Uniform01() - 1.0;
    const double r2 = x * x + y * y;
    if (r2 >= 1.0) continue;
    const double k = m * std::sqrt(r2);
    return {k * x, k * y};
  }
}

// Pending dash of one player, stored at intake and applied at step start (PHYSICS.md §6).
// Deliberately without member initialisers: Step keeps an array of them on the stack and only
// reads the entries it wrote.
struct PendingLeg {
  bool active;
  double power;  // clamped dash power
  double dir;    // clamped and rounded direction, deg
};
struct PendingDash {
  PendingLeg left, right;
};

// A leg's power clamped and its direction clamped and rounded to dash_angle_step with rint
// (half to even), as the server does at intake.
inline PendingLeg ClampLeg(const Params& p, const DashLeg& leg) {
  if (!leg.active) return {false, 0.0, 0.0};
  double dir = Clamp(leg.dir, p.min_dash_angle, p.max_dash_angle);
  if (dir != 0.0 && p.dash_angle_step > 1e-10) {
    dir = p.dash_angle_step * std::rint(dir / p.dash_angle_step);
  }
  return {true, Clamp(leg.power, p.min_dash_power, p.max_dash_power), dir};
}

// The start of a player's cycle: per-cycle state bits afresh (tackle bits stay while the tackle
// lock lasts), pending angles equal to the committed ones.
inline void BeginCycle(Player* pl) {
  pl->state_bits = kStand | (pl->goalie ? kGoalie : 0u) |
                   (pl->tackle_cycles_left > 0 ? (pl->state_bits & (kTackle | kTackleFault)) : 0u);
  pl->body_pending = pl->body;
  pl->neck_pending = pl->neck;
}

// The body angle after a turn of `moment` degrees (clamped), with the turn noise of the
// player's player_rand when noise is on (PHYSICS.md §7).
inline double TurnedBody(const Params& p, const StepOptions& opt, Rng* rng, const Player& pl,
                         double moment) {
  const double m = Deg2Rad(Clamp(moment, p.minmoment, p.maxmoment));
  const double r = opt.noise ? PlayerRand(p, pl) : 0.0;
  const double noise = 1.0 + rng->Uniform(-r, r);
  return NormalizeAngle(pl.body + noise * m / (1.0 + pl.type.inertia_moment * pl.vel.R()));
}

// The noise-free acceleration of a kick of the player whose kick model is `k` (kickable), power
// and direction clamped as at intake (PHYSICS.md §5.3-5.5).
inline Vec2 KickAccelOf(const Params& p, const KickModel& k, const Player& pl, double power,
                        double dir_deg) {
  power = Clamp(power, p.minpower, p.maxpower);
  const double dir = Deg2Rad(Clamp(dir_deg, p.minmoment, p.maxmoment));
  return Vec2::Polar(k.Accel(pl.type, power), dir + pl.body);
}

// ---- Phase B1: dash effect (PHYSICS.md §6) ------------------------------------------------

inline double DirRate(const Params& p, double dir_deg) {
  const double a = std::fabs(dir_deg);
  double r;
  if (a <= 90.0) {
    r = p.side_dash_rate + (1.0 - p.side_dash_rate) * (1.0 - a / 90.0);
  } else {
    r = p.back_dash_rate - (p.back_dash_rate - p.side_dash_rate) * (1.0 - (a - 90.0) / 90.0);
  }
  return Clamp(r, 0.0, 1.0);
}

// The unit vector of the committed body turned by a leg direction (degrees); no trigonometry
// for the common straight-ahead leg.
inline Vec2 LegDirection(Vec2 body_u, double body, double dir_deg) {
  return dir_deg == 0.0 ? body_u : Vec2::Polar(1.0, body + Deg2Rad(dir_deg));
}

// What a dash reads of its player, for DashEffect (a Player's or a batch slot's).
struct DashSubject {
  double body;  // committed body angle, rad
  Vec2 body_u;  // (cos body, sin body)
  double stamina, extra_stamina, effort, dash_power_rate, player_size;
  double slowness;     // 1, or the slowness on top of the pitch
  double player_rand;  // the player's player_rand (PlayerRand)
};

// The dash effect (PHYSICS.md §6): adds the push to *accel, sets *stamina, and sets
// *body_pending when the legs rotate the body. Shared by Step (ApplyDash) and StepBatch.
inline void DashEffect(const Params& p, const StepOptions& opt, Rng* rng, const DashSubject& pl,
                       const PendingDash& d, Vec2* accel, double* stamina, double* body_pending) {
  auto cost = [](const PendingLeg& leg) {
    if (!leg.active) return 0.0;
    return leg.power >= 0.0 ? leg.power * 0.5 : -leg.power;
  };

  // Fast path, the common plain forward-power dash with enough stamina: both legs cost P/2
  // and push the same, so the push is one leg's and there is no rotation.
  if (d.left.active && d.right.active && d.left.power == d.right.power &&
      d.left.dir == d.right.dir && d.left.power >= 0.0) {
    const double power = d.left.power;
    if (power < 1e-5) return;
    if (power <= pl.stamina + pl.extra_stamina) {
      const double mag =
          std::fabs(pl.effort * power * DirRate(p, d.left.dir) * pl.dash_power_rate) / pl.slowness;
      *accel += LegDirection(pl.body_u, pl.body, d.left.dir) * mag;
      *stamina = std::max(0.0, pl.stamina - power);
      return;
    }
  }

  const double c_l = cost(d.left);
  const double c_r = cost(d.right);
  double total = c_l + c_r;
  if (total < 1e-5) return;
  total = std::min(total, pl.stamina + pl.extra_stamina);
  // The server's sequential split: the right share uses the already-rescaled left share.
  const double c_l2 = total * c_l / (c_l + c_r);
  const double c_r2 = (c_r > 0.0) ? total * c_r / (c_l2 + c_r) : 0.0;

  auto leg_accel = [&](const PendingLeg& leg, double c, Vec2 dir_u) -> Vec2 {
    if (!leg.active) return {};
    double power = leg.power >= 0.0 ? 2.0 * c : -c;
    power = Clamp(power, p.min_dash_power, p.max_dash_power);
    const double mag =
        std::fabs(pl.effort * power * DirRate(p, leg.dir) * pl.dash_power_rate) / pl.slowness;
    return power < 0.0 ? dir_u * -mag : dir_u * mag;
  };
  const Vec2 u_l = d.left.active ? LegDirection(pl.body_u, pl.body, d.left.dir) : Vec2{};
  const Vec2 u_r = !d.right.active ? Vec2{}
                   : (d.left.active && d.right.dir == d.left.dir)
                       ? u_l
                       : LegDirection(pl.body_u, pl.body, d.right.dir);
  const Vec2 a_l = leg_accel(d.left, c_l2, u_l);
  const Vec2 a_r = leg_accel(d.right, c_r2, u_r);
  *accel += (a_l + a_r) * 0.5;

  // Bipedal rotation; the server tests the left leg twice, so only a dash with an active left
  // leg rotates (a plain dash rotates only when the stamina split above was uneven).
  if (d.left.active) {
    const double omega = (a_l - a_r).Dot(pl.body_u) / (2.0 * pl.player_size);
    if (omega != 0.0) {
      const double r = opt.noise ? pl.player_rand : 0.0;
      *body_pending = NormalizeAngle(pl.body + (1.0 + rng->Uniform(-r, r)) * omega);
    }
  }
  *stamina = std::max(0.0, pl.stamina - total);
}

inline void ApplyDash(const Params& p, const StepOptions& opt, Rng* rng, Player* player,
                      const PendingDash& d) {
  Player& pl = *player;
  const double slowness = (pl.pos.y < 0.0)
                              ? (pl.side == Side::kLeft ? p.slowness_on_top_for_left_team
                                                        : p.slowness_on_top_for_right_team)
                              : 1.0;
  const DashSubject subject{
      pl.body,          pl.BodyUnit(),           pl.stamina,          pl.type.extra_stamina,
      pl.effort,        pl.type.dash_power_rate, pl.type.player_size, slowness,
      PlayerRand(p, pl)};
  DashEffect(p, opt, rng, subject, d, &pl.accel, &pl.stamina, &pl.body_pending);
}

// ---- Phase B2: object motion (PHYSICS.md §4) ----------------------------------------------

// Goal posts: push out of a post and reflect, then a swept test along the step
// (PHYSICS.md §4.5). Returns true on a post collision; *pos, *vel updated, *target = new pos.
bool CollidePosts(const Params& p, double radius, Rng* rng, Vec2* pos, Vec2* vel, Vec2* target);

struct MotionModel {
  double accel_max, speed_max, rand, decay, radius, weight;
};

// False when neither p nor the segment p -> p + v can touch any post circle of radius R: the
// bounding box of the segment, grown by R, misses every post centre. (Conservative: true sends
// the object through the exact post test.)
inline bool NearPosts(const Params& p, Vec2 pos, Vec2 vel, double R) {
  // Plain comparisons rather than std::fmin/fmax (library calls without -ffinite-math-only);
  // only the order of the bounds matters here, not the sign of a zero.
  const double x_end = pos.x + vel.x;
  const double x_lo = (x_end < pos.x ? x_end : pos.x) - R;
  const double x_hi = (x_end > pos.x ? x_end : pos.x) + R;
  if (!(x_hi >= kPostX || x_lo <= -kPostX)) return false;
  const double post_y = 0.5 * p.goal_width + kGoalPostRadius;
  const double y_end = pos.y + vel.y;
  const double y_lo = (y_end < pos.y ? y_end : pos.y) - R;
  const double y_hi = (y_end > pos.y ? y_end : pos.y) + R;
  return (y_lo <= post_y && y_hi >= post_y) || (y_lo <= -post_y && y_hi >= -post_y);
}

// The moving part of one object: position, velocity and pending acceleration.
struct Kinematics {
  Vec2 pos;
  Vec2 vel;
  Vec2 accel;
};

// The per-object update "_inc" of PHYSICS.md §4, for one object. Works on a local copy so that
// the compiler keeps it in registers. Returns true on a goal-post collision.
[[gnu::always_inline]] inline bool MoveObject(const Params& p, const StepOptions& opt,
                                              const MotionModel& m, Vec2 wind, double wind_rand,
                                              Rng* rng, Kinematics* k, Vec2* vel_after_accel) {
  Vec2 pos = k->pos;
  Vec2 vel = k->vel;
  const Vec2 accel = k->accel;
  double speed = -1.0;  // |v| once known
  if (accel.x != 0.0 || accel.y != 0.0) {
    const double a2 = accel.R2();
    vel += (a2 > m.accel_max * m.accel_max) ? accel * (m.accel_max / std::sqrt(a2)) : accel;
    // |v| > speed_max by the square root only near the limit: |v|^2 below the limit's square
    // with a relative margin of 1e-9 is certainly no faster (and |v| is then taken only if the
    // noise needs it); the same decision and the same |v| as the test by |v| alone. Strictly
    // below: where |v|^2 overflows to infinity the length decides.
    const double limit = m.speed_max * (1.0 - 1e-9);
    if (!(m.speed_max > 0.0 && vel.R2() < limit * limit)) {
      speed = vel.R();
      if (speed > m.speed_max) {
        vel *= m.speed_max / speed;
        speed = -1.0;  // recompute: the scaled length may differ from speed_max in the last bit
      }
    }
  }
  if (vel_after_accel) *vel_after_accel = vel;
  if (opt.noise && m.rand > 0.0 && (vel.x != 0.0 || vel.y != 0.0)) {
    if (speed < 0.0) speed = vel.R();
    vel += PolarNoise(rng, m.rand * speed);
  }
  if (wind_rand >= 1e-10) {
    const double v = vel.R();
    Vec2 w = wind;
    if (opt.noise)
      w += Vec2{rng->Uniform(-wind_rand, wind_rand), rng->Uniform(-wind_rand, wind_rand)};
    vel += w * (v / (m.weight * 10000.0));
  }
  bool post = false;
  if (!NearPosts(p, pos, vel, kGoalPostRadius + m.radius)) {
    pos += vel;
  } else {
    Vec2 target;
    Rng post_rng = *rng;  // a copy: the caller's generator never has its address taken
    post = CollidePosts(p, m.radius, &post_rng, &pos, &vel, &target);
    *rng = post_rng;
    pos = target;
  }
  k->pos = pos;
  k->vel = vel * m.decay;
  k->accel = {};
  return post;
}

// An object at rest with nothing pushing it, away from the posts, stays exactly as it is (no
// noise: its radius is 0; no wind: it scales with |v|; decay keeps 0).
inline bool AtRest(const Vec2& pos, const Vec2& vel, const Vec2& accel, double radius) {
  return vel.x == 0.0 && vel.y == 0.0 && accel.x == 0.0 && accel.y == 0.0 &&
         std::fabs(pos.x) < kPostX - kGoalPostRadius - radius;
}

// The ball's motion of one cycle (nobody holding it); *vel_after_accel gets its velocity after
// the accelerations. Returns true on a goal-post collision.
inline bool MoveBall(const Params& p, const StepOptions& opt, Vec2 wind, double wind_rand, Rng* rng,
                     Ball* ball, Vec2* vel_after_accel) {
  if (AtRest(ball->pos, ball->vel, ball->accel, p.ball_size)) {
    *vel_after_accel = ball->vel;
    return false;
  }
  const MotionModel model{p.ball_accel_max, p.ball_speed_max, p.ball_rand,
                          p.ball_decay,     p.ball_size,      p.ball_weight};
  Kinematics k{ball->pos, ball->vel, ball->accel};
  const bool post = MoveObject(p, opt, model, wind, wind_rand, rng, &k, vel_after_accel);
  ball->pos = k.pos;
  ball->vel = k.vel;
  ball->accel = k.accel;
  return post;
}

// A player's motion of one cycle: commits the pending angles, then moves him (with the
// slowness on top of the pitch); sets kPostCollide on a goal-post collision.
inline void MovePlayer(const Params& p, const StepOptions& opt, Vec2 wind, double wind_rand,
                       Rng* rng, Player* player) {
  Player& pl = *player;
  pl.body = pl.body_pending;
  pl.neck = pl.neck_pending;
  if (AtRest(pl.pos, pl.vel, pl.accel, pl.type.player_size)) return;
  const double slow = pl.pos.y < 0.0 ? (pl.side == Side::kLeft ? p.slowness_on_top_for_left_team
                                                               : p.slowness_on_top_for_right_team)
                                     : 1.0;
  const MotionModel model{p.player_accel_max * slow, pl.type.player_speed_max * slow,
                          PlayerRand(p, pl),         pl.type.player_decay,
                          pl.type.player_size,       p.player_weight};
  Kinematics k{pl.pos, pl.vel, pl.accel};
  if (MoveObject(p, opt, model, wind, wind_rand, rng, &k, nullptr)) pl.state_bits |= kPostCollide;
  pl.pos = k.pos;
  pl.vel = k.vel;
  pl.accel = k.accel;
}

// ---- Phase B4: stamina (PHYSICS.md §8) ----------------------------------------------------

inline void UpdateStamina(const Params& p, Player* pl) {
  if (pl->stamina <= p.recover_dec_thr * p.stamina_max) {
    if (pl->recovery > p.recover_min) pl->recovery -= p.recover_dec;
    pl->recovery = std::max(pl->recovery, p.recover_min);
  }
  if (pl->stamina <= p.effort_dec_thr * p.stamina_max) {
    if (pl->effort > pl->type.effort_min) pl->effort -= p.effort_dec;
    pl->effort = std::max(pl->effort, pl->type.effort_min);
  }
  if (pl->stamina >= p.effort_inc_thr * p.stamina_max && pl->effort < pl->type.effort_max) {
    pl->effort = std::min(pl->effort + p.effort_inc, pl->type.effort_max);
  }
  double inc = std::min(pl->recovery * pl->type.stamina_inc_max, p.stamina_max - pl->stamina);
  if (p.stamina_capacity >= 0.0) inc = std::min(inc, pl->capacity);
  pl->stamina = std::min(pl->stamina + inc, p.stamina_max);
  if (p.stamina_capacity >= 0.0) pl->capacity = std::max(0.0, pl->capacity - inc);
}

}  // namespace stormer::sim::kernels
