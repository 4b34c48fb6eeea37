// Greedy and learned tactical policies (attack_policy.h).
#include "tactics/attack_policy.h"

#include <algorithm>
#include <cmath>

namespace stormer::tactics {
namespace {

double SegmentDistance(sim::Vec2 p, sim::Vec2 a, sim::Vec2 b) {
  const sim::Vec2 ab = b - a;
  const double len2 = ab.R2();
  const double t = len2 > 0.0 ? std::clamp((p - a).Dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * t)).R();
}

}  // namespace

GreedyPolicy::GreedyPolicy(const sim::Params& params, const AttackSettings& settings,
                           const MoveRules& rules, double shoot_distance)
    : params_(params), settings_(settings), rules_(rules), shoot_distance_(shoot_distance) {}

int GreedyPolicy::Choose(const AttackDecision& d, rl::Rng*) {
  const Eigen::VectorXd& v = d.obs->v;
  const int nd = settings_.num_defenders;
  const int tail = ObsTail(nd);
  if (!d.obs->has_ball) {
    const double self = v[tail + 3], mate = v[tail + 4];
    const bool fastest = self < mate || (self == mate && d.attacker == 0);
    return fastest ? kIntercept : kWait;
  }
  // Observation frame: goal centre at the origin, the field in +x.
  const sim::Vec2 ball{v[kObsBall], v[kObsBall + 1]};
  if (ball.R() <= shoot_distance_) {
    const double y = 0.5 * params_.goal_width - rules_.shot_post_offset;
    int best = kShootMiddle;
    double best_clear = -1.0;
    for (int m : {kShootLeft, kShootMiddle, kShootRight}) {
      const sim::Vec2 target{0.0, m == kShootLeft ? y : (m == kShootRight ? -y : 0.0)};
      double clear = 1e9;
      for (int k = 0; k < nd; ++k) {
        const sim::Vec2 def{v[kObsDefenders + 4 * k], v[kObsDefenders + 4 * k + 1]};
        clear = std::min(clear, SegmentDistance(def, ball, target));
      }
      if (clear > best_clear) {
        best_clear = clear;
        best = m;
      }
    }
    return best;
  }
  const sim::Vec2 self{v[kObsSelf], v[kObsSelf + 1]};
  const sim::Vec2 bearing = -self;
  int best = 0;
  double best_dot = -2.0;
  for (int k = 0; k < kNumDirections; ++k) {
    const double th = DirectionAngle(k);
    const double dot = bearing.Dot({-std::cos(th), std::sin(th)}) / std::max(bearing.R(), 1e-9);
    if (dot > best_dot + 1e-12) {
      best_dot = dot;
      best = k;
    }
  }
  return kDribble0 + best;
}

}  // namespace stormer::tactics
