// The analytic intercept estimate; see intercept_analytic.h.
#include "skills/intercept/intercept_analytic.h"

#include <algorithm>
#include <cmath>

#include "libsim/geometry.h"

namespace stormer::skills {

InterceptControl InterceptControlTowards(const sim::Player& pl, sim::Vec2 target, double r,
                                         double aim_fraction) {
  const sim::Vec2 to = target - (pl.pos + pl.vel);
  const double dist = to.R();
  InterceptControl d;
  if (dist <= r) return d;  // drifting into reach: dash
  const double err = sim::NormalizeAngle(to.Th() - pl.body);
  const double tol = std::asin(std::min(1.0, aim_fraction * r / dist));
  if (std::fabs(err) <= tol) return d;
  const double inertia = 1.0 + pl.type.inertia_moment * pl.vel.R();
  d.turn = true;
  d.moment = std::clamp(sim::Rad2Deg(err) * inertia, -180.0, 180.0);
  d.actual_turn = sim::Deg2Rad(d.moment) / inertia;
  return d;
}

sim::Command InterceptCommandTowards(const sim::Player& pl, sim::Vec2 target, double r,
                                     double aim_fraction) {
  const InterceptControl d = InterceptControlTowards(pl, target, r, aim_fraction);
  return d.turn ? sim::Command::Turn(d.moment) : sim::Command::Dash(100.0);
}

int InterceptPlayerCycles(const sim::Params& params, const sim::Player& start, sim::Vec2 target,
                          double r, double aim_fraction, int cap, double* fraction) {
  sim::Player pl = start;
  const double dash =
      std::min(100.0 * pl.type.dash_power_rate * pl.effort, params.player_accel_max);
  const double speed_max = pl.type.player_speed_max;
  double prev = 0.0;  // distance before the last cycle
  for (int n = 0; n <= cap; ++n) {
    const double dist = (target - pl.pos).R();
    if (dist <= r) {
      if (fraction)
        *fraction = n == 0 ? 0.0 : n - 1 + std::clamp((prev - r) / (prev - dist), 0.0, 1.0);
      return n;
    }
    prev = dist;
    const InterceptControl d = InterceptControlTowards(pl, target, r, aim_fraction);
    if (d.turn) {
      pl.body = sim::NormalizeAngle(pl.body + d.actual_turn);
    } else {
      pl.vel += sim::Vec2::Polar(dash, pl.body);
      const double speed = pl.vel.R();
      if (speed > speed_max) pl.vel *= speed_max / speed;
    }
    pl.pos += pl.vel;
    pl.vel *= pl.type.player_decay;
  }
  if (fraction) *fraction = cap + 1;
  return cap + 1;
}

InterceptEstimate EstimateIntercept(const sim::Params& params, const sim::Ball& ball,
                                    const sim::Player& pl, double r, double aim_fraction,
                                    int max_cycles) {
  InterceptEstimate e;
  sim::Vec2 b = ball.pos;
  sim::Vec2 v = ball.vel;
  const double start_speed = pl.vel.R();
  const double speed_max = pl.type.player_speed_max;
  for (int n = 1; n <= max_cycles; ++n) {
    b += v;
    v *= params.ball_decay;
    const double reach = r + start_speed + n * speed_max;
    if ((b - pl.pos).R2() > reach * reach) continue;
    double time = 0.0;
    const int player_cycles = InterceptPlayerCycles(params, pl, b, r, aim_fraction, n, &time);
    if (player_cycles <= n) {
      e.found = true;
      e.player_cycles = player_cycles;
      e.player_time = time;
      e.cycles = n;
      e.point = b;
      return e;
    }
  }
  e.cycles = max_cycles + 1;
  e.point = b;
  return e;
}

}  // namespace stormer::skills
