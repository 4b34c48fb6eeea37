// Evaluating tactical policies on fixed episodes (METHODS.md §7): episode i of held-out set k
// starts from SampleAttackStart(draw seed rl::HeldOutStartSeed(k, i), noise seed
// rl::HeldOutNoiseSeed(i)), so every policy plays the same episodes (paired comparisons) and no
// trainer ever draws them (trainers use TrainingStartSeeds). Episodes run in parallel with
// OpenMP; each thread makes its own skills (on the environment's shared nets) and policies, and
// results are kept in episode order, so every figure is identical for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "librl/eval.h"
#include "libsim/params.h"
#include "tactics/attack_env.h"
#include "tactics/attack_episode.h"
#include "tactics/attack_policy.h"
#include "tactics/attack_task.h"
#include "tactics/moves.h"

namespace stormer::tactics {

/// One policy per attacker for one thread.
using AttackPolicies = std::vector<std::unique_ptr<AttackPolicy>>;
/// Makes a fresh set of policies, one per attacker (called once per thread).
using PolicyFactory = std::function<AttackPolicies()>;
/// The policies as the episode takes them.
std::vector<AttackPolicy*> PolicyPointers(const AttackPolicies& policies);
/// A factory of one policy type per attacker, each made by make(attacker).
template <typename Make>
PolicyFactory EachAttacker(int num_attackers, Make make) {
  return [num_attackers, make]() {
    AttackPolicies p;
    for (int i = 0; i < num_attackers; ++i) p.push_back(make(i));
    return p;
  };
}

/// The start state of episode i of held-out set `set`.
sim::WorldState HeldOutAttackStart(const AttackEnv& env, uint64_t set, int i);
/// The start state of training episode `episode` of training seed `seed` (a stream disjoint
/// from the held-out sets).
sim::WorldState TrainingAttackStart(const AttackEnv& env, uint64_t seed, int64_t episode);

/// One evaluated episode.
struct AttackEpisodeRecord {
  AttackOutcome outcome = AttackOutcome::kRunning;
  int cycles = 0;
  int passes = 0;
  bool random_separation = false;  // the run separated coincident objects at a random angle
  bool goal() const { return outcome == AttackOutcome::kGoal; }
};

/// The evaluation of one policy on a set.
struct AttackEvalResult {
  std::vector<AttackEpisodeRecord> episodes;  // in episode order
  rl::SuccessSummary summary;                 // goals; mean_steps = mean cycles to goal
  int lost = 0, out = 0, timeouts = 0;        // failures by kind
  double mean_passes = 0.0;                   // per episode
  double seconds = 0.0;                       // wall time
  std::vector<bool> Goals() const;
};

/// Which episodes to play.
struct AttackEvalSettings {
  uint64_t set = 1;  // held-out set (0 = trainers' progress set, 1 = the benchmark set)
  int episodes = 1000;
  int first = 0;    // episodes first .. first + episodes - 1
  int threads = 0;  // OpenMP threads, 0 = the default
};

/// Plays the episodes with policies from `factory`. Errors (a skill file, an illegal move) are
/// rethrown after the parallel region.
AttackEvalResult EvaluateAttack(const AttackEnv& env, const PolicyFactory& factory,
                                const AttackEvalSettings& eval);

/// The same episodes played one at a time with `engine` stepping them (an engine such as the
/// server is one world). `after_episode(i)` (optional) is called after episode i and returns
/// false to stop there: the result then holds the episodes played so far. Calls engine->Pause()
/// at the end.
AttackEvalResult EvaluateAttackWith(const AttackEnv& env, const PolicyFactory& factory,
                                    const AttackEvalSettings& eval, AttackEngine* engine,
                                    const std::function<bool(int)>& after_episode = {});

}  // namespace stormer::tactics
