// The go-to-position baseline; see go_to_position_baseline.h.
#include "skills/go_to_position/go_to_position_baseline.h"

#include <algorithm>
#include <cmath>

#include "libsim/geometry.h"

namespace stormer::skills {

sim::Vec2 GoToPositionBaselinePolicy::AimPoint(const GoToPositionState& s, bool* waypoint) const {
  if (waypoint) *waypoint = false;
  if (!s.has_opponent) return s.target;
  const sim::Vec2 line = s.target - s.player.pos;
  const double len = line.R();
  if (len <= 0.0) return s.target;
  const sim::Vec2 dir = line / len;
  const sim::Vec2 rel = s.opponent.pos - s.player.pos;
  const double along = rel.Dot(dir);
  const double side = dir.x * rel.y - dir.y * rel.x;  // > 0: opponent left of the line
  if (along <= 0.0 || along >= len || std::fabs(side) >= settings_.avoid_width) return s.target;
  const sim::Vec2 left{-dir.y, dir.x};
  double away = side > 0.0 ? -1.0 : 1.0;
  if (side == 0.0) {
    away = sim::Vec2::Polar(1.0, s.player.body).Dot(left) >= 0.0 ? 1.0 : -1.0;
  }
  if (waypoint) *waypoint = true;
  return s.opponent.pos + left * (away * settings_.clearance);
}

sim::Command GoToPositionBaselinePolicy::Act(const GoToPositionState& s) {
  bool waypoint = false;
  const sim::Vec2 aim = AimPoint(s, &waypoint);
  const sim::Player& pl = s.player;
  const sim::Vec2 to = aim - (pl.pos + pl.vel);
  const double dist = to.R();
  const double radius = waypoint ? settings_.waypoint_aim_radius : settings_.target_aim_radius;
  const double err = sim::NormalizeAngle(to.Th() - pl.body);
  const double tol = dist > 0.0 ? std::asin(std::min(1.0, radius / dist)) : sim::kPi;
  const double inertia = 1.0 + pl.type.inertia_moment * pl.vel.R();
  const sim::Command turn =
      sim::Command::Turn(std::clamp(sim::Rad2Deg(err) * inertia, -180.0, 180.0));
  if (std::fabs(err) > tol) return turn;
  const sim::Command dash = sim::Command::Dash(100.0);
  if (s.has_opponent) {
    GoToPositionState next;
    mdp_->Apply(s, dash, false, 0, &next);
    if (mdp_->Classify(next) == rl::Terminal::kFailure) {
      const double opp = sim::NormalizeAngle((s.opponent.pos - pl.pos).Th() - pl.body);
      return sim::Command::Turn(opp > 0.0 ? -90.0 : 90.0);
    }
  }
  return dash;
}

}  // namespace stormer::skills
