// Evaluation of move policies on fixed held-out start states (METHODS.md 2.2 and 7): the policy
// acts, the move MDP applies its command with noise on, until S+ / S- or t_max (a timeout is a
// failure). Episode i's noise comes from rl::Rng(noise_seed_base + i) (by default
// rl::HeldOutNoiseSeed(i) = 1000000 + i), one draw per cycle, so every policy faces the same
// noise sequence on the same start: comparisons are paired (McNemar).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "librl/eval.h"
#include "librl/mdp.h"
#include "librl/rng.h"
#include "skills/common/move_mdp.h"
#include "skills/common/move_policy.h"

namespace stormer::skills {

/// One evaluation episode.
struct MoveEpisode {
  bool success = false;    // S+ reached before t_max
  bool secondary = false;  // success and the MDP's secondary test (e.g. the kick's observed-
                           // velocity S+) on the final state
  int cycles = 0;          // commands executed
};

/// The episodes of one policy on one start set and their summary.
struct MoveEvalResult {
  std::vector<MoveEpisode> episodes;  // in start order
  rl::SuccessSummary summary;         // n, successes, rate, Wilson 95 %, mean success cycles
  int64_t secondary = 0;              // episodes with `secondary` set
  /// Sets summary and secondary from the episodes.
  void Summarize() {
    rl::SuccessStats stats;
    secondary = 0;
    for (const MoveEpisode& e : episodes) {
      stats.Add(e.success, e.cycles);
      secondary += e.secondary ? 1 : 0;
    }
    summary = stats.Summary();
  }
  /// The success flag of every episode (McNemar input).
  std::vector<bool> SuccessFlags() const {
    std::vector<bool> flags;
    flags.reserve(episodes.size());
    for (const MoveEpisode& e : episodes) flags.push_back(e.success);
    return flags;
  }
};

/// Runs one episode of `policy` from `start`.
template <MoveMdp M>
MoveEpisode RunMoveEpisode(const M& mdp, MovePolicy<typename M::State>* policy, typename M::State s,
                           uint64_t noise_seed,
                           const std::function<bool(const typename M::State&)>& secondary = {}) {
  MoveEpisode e;
  rl::Rng noise(noise_seed);
  typename M::State next;
  rl::Terminal terminal = mdp.Classify(s);
  for (int t = 0; t < mdp.MaxSteps() && terminal == rl::Terminal::kNone; ++t) {
    const sim::Command c = policy->Act(s);
    mdp.Apply(s, c, true, noise.NextU64(), &next);
    s = next;
    e.cycles = t + 1;
    terminal = mdp.Classify(s);
  }
  e.success = terminal == rl::Terminal::kSuccess;
  e.secondary = e.success && secondary && secondary(s);
  return e;
}

/// Runs `policy` from every start (episode i's noise seeded noise_seed_base + i), in parallel over
/// episodes with a clone of the policy per thread; identical results for any thread count.
template <MoveMdp M>
MoveEvalResult EvaluateMovePolicy(
    const M& mdp, const MovePolicy<typename M::State>& policy,
    const std::vector<typename M::State>& starts,
    const std::function<bool(const typename M::State&)>& secondary = {},
    uint64_t noise_seed_base = rl::kHeldOutNoiseSeedBase) {
  const int n = static_cast<int>(starts.size());
  MoveEvalResult r;
  r.episodes.resize(starts.size());
#pragma omp parallel if (n > 1)
  {
    std::unique_ptr<MovePolicy<typename M::State>> local = policy.Clone();
#pragma omp for schedule(dynamic, 4)
    for (int i = 0; i < n; ++i) {
      r.episodes[i] = RunMoveEpisode(mdp, local.get(), starts[i],
                                     noise_seed_base + static_cast<uint64_t>(i), secondary);
    }
  }
  r.Summarize();
  return r;
}

}  // namespace stormer::skills
