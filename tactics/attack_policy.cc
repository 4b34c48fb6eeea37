// Greedy and learned tactical policies (attack_policy.h).
#include "tactics/attack_policy.h"

#include <algorithm>
#include <cmath>

namespace stormer::tactics {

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
  return kDribble0 + DirectionTowardsGoal({v[kObsSelf], v[kObsSelf + 1]});
}

}  // namespace stormer::tactics
