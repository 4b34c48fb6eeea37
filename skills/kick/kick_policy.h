// Kick policies: the hand-coded baseline and the learned skill (value nets + lookahead).
//
// Both start with the Brainstormers' "quick win" (METHODS.md §1.2, KickMdp::Shortcut): if one
// exact kick (continuous power and direction, computed analytically) turns the ball's velocity
// into the target velocity and the model says that is a success, take it.
// - Baseline: the best one- or two-kick analytic solution, searched over the same command grid:
//   the exact final kick now, or a grid command followed by the exact final kick from its model
//   successor, whichever has the higher success probability under the noise (the kick noise of
//   the final kick, and the risk that the first step loses the ball); when no solution exists,
//   the grid command after which the exact final kick needs the least power (a step towards
//   one).
// - Learned: otherwise the greedy one-step lookahead over the 536 commands with the class's
//   value net (skills::LookaheadPolicy).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "librl/net.h"
#include "libsim/command.h"
#include "skills/common/move_policy.h"
#include "skills/kick/kick_mdp.h"

namespace stormer::skills {

/// The quick win (KickMdp::Shortcut).
inline std::optional<sim::Command> QuickWin(const KickMdp& mdp, const KickState& s,
                                            double* cost = nullptr) {
  return mdp.Shortcut(s, cost);
}

/// A kick policy: a command per state. Not thread-safe; Clone() one per thread.
using KickPolicy = MovePolicy<KickState>;

/// The hand-coded baseline.
class BaselineKickPolicy : public KickPolicy {
 public:
  explicit BaselineKickPolicy(const KickMdp* mdp) : mdp_(mdp) {}
  sim::Command Act(const KickState& s) override;
  std::unique_ptr<KickPolicy> Clone() const override {
    return std::make_unique<BaselineKickPolicy>(mdp_);
  }
  std::string Name() const override { return "baseline"; }

 private:
  const KickMdp* mdp_;
};

/// The learned skill: quick win, else greedy lookahead with the value nets. With
/// noisy_samples > 0 each action is valued by that many noisy successors, seeded from the state
/// (so the policy stays a function of the state), not by the model successor.
class LearnedKickPolicy : public LookaheadPolicy<KickMdp> {
 public:
  /// `nets` must fit the MDP (one net for K5, one per sector for K4); copied.
  LearnedKickPolicy(const KickMdp* mdp, std::vector<rl::Net> nets, bool quick_win = true,
                    int noisy_samples = 0);
  sim::Command Act(const KickState& s) override;
  std::unique_ptr<KickPolicy> Clone() const override;

 private:
  const KickMdp* mdp_;
  bool quick_win_;
  int noisy_samples_;
};

}  // namespace stormer::skills
