// Evaluation of kick policies on fixed held-out start states (METHODS.md §7): greedy policy,
// noisy simulator, success = S+ before t_max, success rate with n and a Wilson 95% interval,
// mean number of commands of the successful episodes.
//
// Test start states come from seed 20000 + set id through a stream the trainer never uses
// (training starts are Reset(DeriveSeed(train_seed, cycle, trial)); test starts are
// Reset(DeriveSeed(20000 + set_id, i, kTestStream))), so the sets are disjoint from training;
// the simulator noise of test episode i is seeded with 1000000 + i.
#pragma once

#include <cstdint>
#include <vector>

#include "skills/kick/kick_mdp.h"
#include "skills/kick/kick_policy.h"

namespace stormer::skills {

/// Held-out start states: set_id 0 is the trainer's progress set, 1 the benchmark set.
std::vector<KickState> KickTestStarts(const KickMdp& mdp, uint64_t set_id, int n);

/// Results of one policy on one start set.
struct KickEvalResult {
  int n = 0;                   // episodes
  int successes = 0;           // S+ reached (departure velocity u)
  int successes_observed = 0;  // ... and S+ also on the observed velocity / ball_decay
  double mean_cycles = 0.0;    // mean commands of the successful episodes
  double rate = 0.0;           // successes / n
  double ci_low = 0.0;         // Wilson 95% interval of rate
  double ci_high = 0.0;
};

/// Runs `policy` from every start (noise on, episode i seeded 1000000 + i), in parallel over
/// episodes with a clone of the policy per thread; identical results for any thread count.
KickEvalResult EvaluateKickPolicy(const KickMdp& mdp, const KickPolicy& policy,
                                  const std::vector<KickState>& starts);

}  // namespace stormer::skills
