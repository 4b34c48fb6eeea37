// The rollout planner (planner_policy.h).
#include "tactics/planner_policy.h"

#include <stdexcept>

#include "librl/rng.h"
#include "tactics/rollout.h"

namespace stormer::tactics {

PlannerPolicy::PlannerPolicy(const AttackEnv& env, const std::string& base, int rollouts)
    : env_(&env), base_(FindAttackBaseline(base)), rollouts_(rollouts) {
  if (base_ == nullptr) throw std::invalid_argument("planner: no baseline '" + base + "'");
  if (rollouts < 1) throw std::invalid_argument("planner: rollouts must be at least 1");
  own_base_ = base_->make(env);
  skills_ = env.MakeSkills();
}

int PlannerPolicy::Choose(const AttackDecision& d, rl::Rng* rng) {
  if (!d.obs->has_ball) return own_base_->Choose(d, rng);
  const uint64_t key = DecisionKey(*d.world, d.attacker);
  int best = -1;
  double best_value = -1.0;
  for (int m = kPass; m < env_->moves.size(); ++m) {
    double value = 0.0;
    for (int k = 0; k < rollouts_; ++k) {
      const AttackEpisodeResult r =
          Rollout(*env_, skills_.get(), *d.world, d.attacker, m, *base_,
                  rl::DeriveSeed(key, static_cast<uint64_t>(m), static_cast<uint64_t>(k)));
      if (r.outcome == AttackOutcome::kGoal) value += 1.0 - r.cost;
    }
    if (value > best_value) {
      best_value = value;
      best = m;
    }
  }
  return best;
}

}  // namespace stormer::tactics
