// The chasing opponent; see chaser.h.
#include "skills/hold_ball/chaser.h"

#include <algorithm>
#include <cmath>

namespace stormer::skills {

sim::Vec2 ChaserTarget(const sim::Params& params, const sim::Player& chaser, const sim::Ball& ball,
                       const ChaserSettings& settings) {
  const sim::PlayerType& type = chaser.type;
  const double reach_radius = type.player_size + params.ball_size + type.kickable_margin;
  const double accel =
      std::min(params.player_accel_max, settings.dash_power * type.dash_power_rate * chaser.effort);
  const double threshold = sim::Deg2Rad(settings.turn_threshold_deg);
  sim::Vec2 b = ball.pos;
  sim::Vec2 v = ball.vel;
  for (int k = 0; k <= settings.horizon; ++k) {
    const sim::Vec2 to = b - chaser.pos;
    const double dist = to.R();
    if (dist <= reach_radius) return b;
    // Distance run in k cycles: one turn cycle first if the body is off, then full dashes from
    // the current speed along the line.
    const double err = std::fabs(sim::NormalizeAngle(to.Th() - chaser.body));
    const int dash_cycles = err > threshold ? k - 1 : k;
    double speed = dist > 0.0 ? (chaser.vel.x * to.x + chaser.vel.y * to.y) / dist : 0.0;
    speed = std::max(0.0, speed);
    double run = 0.0;
    if (err > threshold && k >= 1) {  // the turn cycle: coasting
      run += speed;
      speed *= type.player_decay;
    }
    for (int i = 0; i < dash_cycles; ++i) {
      speed = std::min(speed + accel, type.player_speed_max);
      run += speed;
      speed *= type.player_decay;
    }
    if (dist - reach_radius <= run) return b;
    b += v;
    v *= params.ball_decay;
  }
  return b;
}

sim::Command ChaserCommand(const sim::Params& params, const sim::Player& chaser,
                           const sim::Ball& ball, const ChaserSettings& settings) {
  const sim::Vec2 target = ChaserTarget(params, chaser, ball, settings);
  const sim::Vec2 to = target - chaser.pos;
  const double err = sim::NormalizeAngle(to.Th() - chaser.body);
  if (to.R2() > 0.0 && std::fabs(err) > sim::Deg2Rad(settings.turn_threshold_deg)) {
    // The moment that turns the body by err: actual turn = moment / (1 + inertia |v|).
    const double moment = sim::Rad2Deg(err) * (1.0 + chaser.type.inertia_moment * chaser.vel.R());
    return sim::Command::Turn(std::clamp(moment, params.minmoment, params.maxmoment));
  }
  return sim::Command::Dash(settings.dash_power);
}

}  // namespace stormer::skills
