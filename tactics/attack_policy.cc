// Greedy and learned tactical policies (attack_policy.h).
#include "tactics/attack_policy.h"

#include <algorithm>
#include <cmath>

namespace stormer::tactics {

GreedyPolicy::GreedyPolicy(const AttackEnv& env, double shoot_distance)
    : params_(env.params),
      rules_(env.rules),
      moves_(env.moves),
      layout_(env.settings),
      shoot_distance_(shoot_distance) {}

int GreedyPolicy::Choose(const AttackDecision& d, rl::Rng*) {
  const Eigen::VectorXd& v = d.obs->v;
  if (!d.obs->has_ball) return ReachesBallFirst(*d.obs, layout_) ? kIntercept : kWait;
  // Observation frame: goal centre at the origin, the field in +x.
  const sim::Vec2 ball{v[ObsLayout::Ball()], v[ObsLayout::Ball() + 1]};
  if (ball.R() <= shoot_distance_) {
    int best = moves_.Id(MoveKind::kShoot, 1);
    double best_clear = -1.0;
    for (int shot = 0; shot < kNumShots; ++shot) {
      const sim::Vec2 target = ObsShotTarget(params_, rules_, shot);
      double clear = 1e9;
      for (int k = 0; k < layout_.num_defenders(); ++k) {
        const int i = layout_.Defender(k);
        clear = std::min(clear, SegmentDistance({v[i], v[i + 1]}, ball, target));
      }
      if (clear > best_clear) {
        best_clear = clear;
        best = moves_.Id(MoveKind::kShoot, shot);
      }
    }
    return best;
  }
  const int self = ObsLayout::Self();
  return moves_.Id(MoveKind::kDribble, DirectionTowardsGoal({v[self], v[self + 1]}));
}

ScriptPolicy::ScriptPolicy(const AttackEnv& env) : moves_(env.moves), layout_(env.settings) {}

int ScriptPolicy::Choose(const AttackDecision& d, rl::Rng*) {
  if (!d.obs->has_ball) return ReachesBallFirst(*d.obs, layout_) ? kIntercept : kWait;
  if (d.previous_move < 0) return moves_.Id(MoveKind::kPass, 0);
  return moves_.Id(MoveKind::kShoot, 1);
}

const std::vector<AttackBaselineDef>& AttackBaselines() {
  static const std::vector<AttackBaselineDef> baselines = {
      {"greedy", "METHODS §3.6: intercept if first, else wait; shoot within 18 m, else dribble",
       [](const AttackEnv& env) { return std::make_unique<GreedyPolicy>(env); }},
      {"script", "pass at once, then whoever has the ball shoots at the goal centre",
       [](const AttackEnv& env) { return std::make_unique<ScriptPolicy>(env); }},
  };
  return baselines;
}

}  // namespace stormer::tactics
