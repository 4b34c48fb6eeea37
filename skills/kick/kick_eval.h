// Evaluation of kick policies on fixed held-out start states (METHODS.md §7): greedy policy,
// noisy simulator, success = S+ before t_max, success rate with n and a Wilson 95% interval,
// mean number of commands of the successful episodes, and (the secondary count) the successes
// whose S+ also holds on the observed next-cycle velocity / ball_decay (METHODS.md §1.2).
//
// Start states are the held-out sets of rl::HeldOutStarts (set 0: the trainer's progress set,
// set 1: the benchmark set), disjoint from training; episode i's noise is seeded 1000000 + i.
#pragma once

#include <vector>

#include "skills/common/move_eval.h"
#include "skills/kick/kick_mdp.h"
#include "skills/kick/kick_policy.h"

namespace stormer::skills {

/// Runs `policy` from every start (skills::EvaluateMovePolicy) with the observed-velocity S+ as
/// the secondary test.
inline MoveEvalResult EvaluateKickPolicy(const KickMdp& mdp, const KickPolicy& policy,
                                         const std::vector<KickState>& starts) {
  return EvaluateMovePolicy<KickMdp>(mdp, policy, starts,
                                     [](const KickState& s) { return s.success_observed; });
}

}  // namespace stormer::skills
