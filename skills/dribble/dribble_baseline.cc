// The dribble baseline; see dribble_baseline.h.
#include "skills/dribble/dribble_baseline.h"

#include <algorithm>
#include <cmath>

#include "libsim/step.h"

namespace stormer::skills {
namespace {

// The turn command that turns the body by `angle` rad (inertia compensated, clamped).
sim::Command TurnBy(const sim::Params& p, const sim::Player& pl, double angle) {
  const double moment = sim::Rad2Deg(angle) * (1.0 + pl.type.inertia_moment * pl.vel.R());
  return sim::Command::Turn(std::clamp(moment, p.minmoment, p.maxmoment));
}

}  // namespace

std::optional<sim::Command> KickForVelocity(const sim::Params& params, const sim::Player& player,
                                            const sim::Ball& ball, sim::Vec2 u) {
  const sim::KickModel k = sim::KickModelOf(params, player, ball);
  if (!k.kickable) return std::nullopt;
  const double per_power = k.Accel(player.type, 1.0);
  if (per_power <= 0.0) return std::nullopt;
  const sim::Vec2 a = u - ball.vel;
  const double power =
      std::min({a.R() / per_power, params.maxpower, params.ball_accel_max / per_power});
  const double dir = a.R2() > 0.0 ? sim::Rad2Deg(sim::NormalizeAngle(a.Th() - player.body)) : 0.0;
  return sim::Command::Kick(power, dir);
}

sim::Command BaselineDribblePolicy::Act(const DribbleState& s) {
  const sim::Params& p = mdp_->params();
  const sim::Player& pl = s.player;
  const double tol = sim::Deg2Rad(settings_.turn_tolerance_deg);
  const sim::Vec2 to_target = s.target - pl.pos;
  const double dist_target = to_target.R();
  const double dir = to_target.Th();
  const double err = sim::NormalizeAngle(dir - pl.body);
  const sim::Vec2 unit = sim::Vec2::Polar(1.0, dir);
  const sim::KickModel k = sim::KickModelOf(p, pl, s.ball);
  if (k.kickable) {
    if (std::fabs(err) > tol) {
      if (s.ball.vel.R() < 0.2) return TurnBy(p, pl, err);
      const auto stop = KickForVelocity(p, pl, s.ball, {0.0, 0.0});
      return stop ? *stop : TurnBy(p, pl, err);
    }
    // Roll the ball to `lead` ahead of where the player will be, in about three cycles.
    const double lead = std::clamp(dist_target, 0.5, settings_.lead);
    const double player_decay = pl.type.player_decay;
    const sim::Vec2 player_later =
        pl.pos + pl.vel * (1.0 + player_decay + player_decay * player_decay);
    const sim::Vec2 aim = player_later + unit * lead;
    const double roll = 1.0 + p.ball_decay + p.ball_decay * p.ball_decay;
    const sim::Vec2 u = (aim - s.ball.pos) / roll;
    if ((s.ball.vel - u).R() > 0.1) {
      const auto kick = KickForVelocity(p, pl, s.ball, u);
      if (kick) return *kick;
    }
    return sim::Command::Dash(100.0);
  }
  // Follow the ball.
  const sim::Vec2 next_ball = s.ball.pos + s.ball.vel;
  const sim::Vec2 to_ball = next_ball - (pl.pos + pl.vel);
  const double err_ball = sim::NormalizeAngle(to_ball.Th() - pl.body);
  if (std::fabs(err_ball) > tol && to_ball.R() > 0.5) return TurnBy(p, pl, err_ball);
  return sim::Command::Dash(to_ball.R() < 1.0 ? 50.0 : 100.0);
}

}  // namespace stormer::skills
