// Kick policies: the hand-coded baseline and the learned skill (value nets + lookahead).
//
// Both start with the Brainstormers' "quick win" (METHODS.md §1.2): if one exact kick
// (continuous power and direction, computed analytically) turns the ball's velocity into the
// target velocity and the model says that is a success, take it.
// - Baseline: the best one- or two-kick analytic solution, searched over the same command grid:
//   the exact final kick now, or a grid command followed by the exact final kick from its model
//   successor, whichever has the higher success probability under the noise (the kick noise of
//   the final kick, and the risk that the first step loses the ball); when no solution exists,
//   the grid command after which the exact final kick needs the least power (a step towards
//   one).
// - Learned: otherwise the greedy one-step lookahead over the 536 commands with the class's
//   value net (rl::Lookahead).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "librl/lookahead.h"
#include "librl/net.h"
#include "libsim/command.h"
#include "skills/kick/kick_mdp.h"

namespace stormer::skills {

/// The quick win: the exact final kick if it is executable (power <= maxpower) and the model
/// classifies its successor as S+; with `cost` the expected cost 1 - P(S+ under kick noise).
std::optional<sim::Command> QuickWin(const KickMdp& mdp, const KickState& s,
                                     double* cost = nullptr);

/// A kick policy: a command per state. Not thread-safe; Clone() one per thread.
class KickPolicy {
 public:
  virtual ~KickPolicy() = default;
  virtual sim::Command Act(const KickState& s) = 0;
  virtual std::unique_ptr<KickPolicy> Clone() const = 0;
  virtual std::string Name() const = 0;
};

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

/// The learned skill: quick win, else greedy lookahead with the value nets.
class LearnedKickPolicy : public KickPolicy {
 public:
  /// `nets` must fit the MDP (one net for K5, one per sector for K4); copied. With
  /// noisy_samples > 0 each action is valued by that many noisy successors (seeded from the
  /// state), not by the model successor.
  LearnedKickPolicy(const KickMdp* mdp, std::vector<rl::Net> nets, bool quick_win = true,
                    int noisy_samples = 0);
  sim::Command Act(const KickState& s) override;
  std::unique_ptr<KickPolicy> Clone() const override;
  std::string Name() const override { return "learned"; }

 private:
  const KickMdp* mdp_;
  std::vector<rl::Net> nets_;
  bool quick_win_;
  int noisy_samples_;
  rl::Lookahead<KickMdp> lookahead_;
};

}  // namespace stormer::skills
