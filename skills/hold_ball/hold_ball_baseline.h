// The hand-coded hold-ball baseline, after the 2005 Brainstormers' analytic two-step hold
// (METHODS.md §1.7, [C:onetwo_holdturn_bms.c] as described there): search one command over the
// grid and then one more from its model successor (the chaser's deterministic reaction included),
// keeping the ball inside one's own kickable area and as far as possible from the opponent's
// reach — its position next cycle plus its kickable radius and one dash — i.e. on the side away
// from the opponent. A situation's score (metres, larger is safer) is
//   min( |b - o| - (R_k,opp + dash accel),  (R_k - own_margin) - |b - p| )
// with b, o, p the ball's, the opponent's and the holder's positions one cycle on (coasting). The
// first command maximises min(score after it, best score after a second command); the second
// step is searched for the `candidates` best first commands only. Reaching t_max counts as
// +infinity, a model failure as -infinity.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "libsim/command.h"
#include "skills/common/move_policy.h"
#include "skills/hold_ball/hold_ball_mdp.h"

namespace stormer::skills {

/// Settings of the baseline.
struct HoldBallBaselineSettings {
  int candidates = 8;        // first commands whose second step is searched
  double own_margin = 0.15;  // keep the ball this far inside one's own kickable radius, m
  // The price of the noise, m per unit of failure probability: a step's value is its score minus
  // risk_weight times the MDP's failure risk of the model successor (the probability that the
  // noisy step loses the ball; 1 on a failure). 0: the noise-blind search. 30 was chosen on
  // held-out set 2 (v19, 1000 starts: 0: 568 held, 1: 733, 3: 742, 10: 743, 30 and 100: 745).
  double risk_weight = 30.0;
};

/// The score of a non-terminal state (see the file comment).
double HoldBallScore(const HoldBallMdp& mdp, const HoldBallState& s, double own_margin);

/// The baseline. Name() "baseline".
class BaselineHoldBallPolicy : public MovePolicy<HoldBallState> {
 public:
  explicit BaselineHoldBallPolicy(const HoldBallMdp* mdp, HoldBallBaselineSettings settings = {})
      : mdp_(mdp), settings_(settings) {}
  sim::Command Act(const HoldBallState& s) override;
  std::unique_ptr<MovePolicy<HoldBallState>> Clone() const override {
    return std::make_unique<BaselineHoldBallPolicy>(mdp_, settings_);
  }
  std::string Name() const override { return "baseline"; }

 private:
  double StateScore(const HoldBallState& s) const;

  const HoldBallMdp* mdp_;
  HoldBallBaselineSettings settings_;
  std::vector<HoldBallState> first_;   // successors of the first commands
  std::vector<HoldBallState> second_;  // successors of one first successor
  std::vector<double> first_score_;
  std::vector<int> order_;
};

}  // namespace stormer::skills
