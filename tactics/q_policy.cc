// The learned tactical policy over Q nets (attack_policy.h).
#include "tactics/attack_policy.h"

namespace stormer::tactics {

QPolicy::QPolicy(const rl::QNets* nets, double epsilon, double tolerance)
    : evaluator_(nets), epsilon_(epsilon), tolerance_(tolerance) {}

int QPolicy::Choose(const AttackDecision& d, rl::Rng* rng) {
  if (epsilon_ > 0.0 && rng != nullptr) {
    return evaluator_.EpsilonGreedy(d.obs->v, epsilon_, rng, d.previous_move, tolerance_);
  }
  return evaluator_.Greedy(d.obs->v, nullptr, d.previous_move, tolerance_);
}

}  // namespace stormer::tactics
