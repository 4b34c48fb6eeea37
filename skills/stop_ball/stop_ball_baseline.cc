// The stop-ball baseline; see stop_ball_baseline.h.
#include "skills/stop_ball/stop_ball_baseline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "libsim/step.h"

namespace stormer::skills {
namespace {

// The point of the disc (c, r) closest to the origin.
sim::Vec2 ProjectOrigin(sim::Vec2 c, double r) {
  const double d = c.R();
  if (d <= r) return {0.0, 0.0};
  return c * (1.0 - r / d);
}

bool InDisc(sim::Vec2 p, sim::Vec2 c, double r) { return (p - c).R() <= r * (1.0 + 1e-12) + 1e-12; }

}  // namespace

bool MinNormInDiscs(sim::Vec2 c1, double r1, sim::Vec2 c2, double r2, sim::Vec2* out) {
  const double dist = (c2 - c1).R();
  if (dist > r1 + r2) return false;
  double best = std::numeric_limits<double>::infinity();
  sim::Vec2 best_p;
  auto consider = [&](sim::Vec2 p) {
    if (InDisc(p, c1, r1) && InDisc(p, c2, r2) && p.R() < best) {
      best = p.R();
      best_p = p;
    }
  };
  consider(ProjectOrigin(c1, r1));
  consider(ProjectOrigin(c2, r2));
  // The crossing points of the two circles (none when one disc contains the other).
  if (dist > 0.0 && dist >= std::fabs(r1 - r2)) {
    const double a = (r1 * r1 - r2 * r2 + dist * dist) / (2.0 * dist);
    const double h = std::sqrt(std::max(0.0, r1 * r1 - a * a));
    const sim::Vec2 e = (c2 - c1) / dist;
    const sim::Vec2 m = c1 + e * a;
    const sim::Vec2 n{-e.y, e.x};
    consider(m + n * h);
    consider(m - n * h);
  }
  if (!std::isfinite(best)) {
    // One disc inside the other: the projection onto the inner one is in both.
    const bool one_in_two = dist + r1 <= r2;
    best_p = one_in_two ? ProjectOrigin(c1, r1) : ProjectOrigin(c2, r2);
  }
  *out = best_p;
  return true;
}

sim::Command BaselineStopBallPolicy::Act(const StopBallState& s) {
  const sim::Params& p = mdp_->params();
  const sim::KickModel k = sim::KickModelOf(p, s.player, s.ball);
  if (!k.kickable) return sim::Command::Turn(0.0);
  const double per_power = k.Accel(s.player.type, 1.0);
  const double a_max = std::min(p.maxpower * per_power, p.ball_accel_max);
  const sim::Vec2 landing = s.player.pos + s.player.vel - s.ball.pos;
  const double r = std::max(0.0, mdp_->SuccessRadius(s) - noise_margin_);
  sim::Vec2 u;
  if (!MinNormInDiscs(landing, r, s.ball.vel, a_max, &u)) {
    u = ProjectOrigin(s.ball.vel, a_max);  // cannot keep it inside: slow it the most
  }
  const std::optional<sim::Command> kick = mdp_->KickForDeparture(s, u);
  return kick ? *kick : sim::Command::Turn(0.0);
}

}  // namespace stormer::skills
