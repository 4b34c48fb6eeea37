// The rollout planner: a reference for what the moves allow, not a baseline. At each with-ball
// decision it tries every legal move in the true simulator: `rollouts` noisy continuations per
// move, the attacker's move forced first and every attacker playing `base` (a baseline of
// AttackBaselines(), e.g. rules) from then on, and starts the move with the best mean return
// (1 - cost for a goal, 0 otherwise); off the ball it plays `base`. This is one step of policy
// iteration over `base` by Monte-Carlo rollouts (Bertsekas & Tsitsiklis' rollout algorithm). It
// reads the simulator at decision time, which no learned or hand-coded policy here does, so
// its rate is an estimate of how far a policy over these moves can get, not a competitor.
//
// The rollouts' noise is seeded from the decision's world (its cycle, ball and players), the
// attacker, the move and the rollout's index: the choice is a function of the state, identical
// for any thread count.
#pragma once

#include <memory>
#include <string>

#include "tactics/attack_env.h"
#include "tactics/attack_policy.h"

namespace stormer::tactics {

class PlannerPolicy : public AttackPolicy {
 public:
  /// Throws std::invalid_argument unless `base` names a baseline and rollouts >= 1.
  PlannerPolicy(const AttackEnv& env, const std::string& base, int rollouts);
  int Choose(const AttackDecision& decision, rl::Rng* rng) override;

 private:
  const AttackEnv* env_;
  const AttackBaselineDef* base_;
  int rollouts_;
  std::unique_ptr<AttackPolicy> own_base_;
  std::unique_ptr<AttackSkills> skills_;  // the rollouts' own (the episode's are busy)
};

}  // namespace stormer::tactics
