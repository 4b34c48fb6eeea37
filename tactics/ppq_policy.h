// The PPQ policy ("priority and probability of success", PAPER.md §5.1, METHODS.md §6), the
// Brainstormers' competition method of 2000: every with-ball move has a success-probability net
// P_m(s), and the moves are tried in a fixed priority order; the first with P_m >= threshold is
// taken, and if none qualifies the one with the largest P_m.
//
// Our reconstruction (nothing more is published):
// - Success nets for the with-ball moves (13 in 2v1 / 2v2: 12 + one pass per teammate), n-5-1 (tanh
// hidden, logistic output) on the move's
//   Q-net features (attack_observation.h), fitted by Rprop on labelled outcomes: from situations
//   where an attacker has the ball, drawn from exploring episodes on training seeds, each move is
//   executed alone (the teammates wait, a pass's receiver intercepts once the ball is free; the
//   defenders run their policy) and labelled 1 if it reached its own goal: a pass is received by
//   its teammate,
//   a shot scores, a dribble or hold ends by its own rule with the ball kept.
// - With-ball priority: the best shot (largest P among the three), the passes that go forward
//   (the teammate nearer the goal centre than the ball) by P, the dribble towards the goal, the
//   other dribbles by P, hold.
// - Without the ball (no nets, METHODS §6's list as a rule): intercept if this attacker reaches
//   the ball first (ReachesBallFirst, as greedy), else go towards the goal while farther than
//   go_goal_distance from the goal centre, else wait.
// - The threshold is chosen from {0.1, 0.2, ..., 0.7, 0.8, 0.85, 0.9, 0.95, 0.98} by the scoring
//   rate on the progress set (held-out set 0), never on the benchmark set, and stored in the net
//   file. (Against the slowed defenders of the first task the grid was 0.8-0.98; against
//   full-speed defenders a shot rarely has P >= 0.8, and the best threshold is 0.1-0.3.)
#pragma once

#include <string>
#include <vector>

#include "librl/net.h"
#include "tactics/attack_env.h"
#include "tactics/attack_observation.h"
#include "tactics/attack_policy.h"

namespace stormer::tactics {

/// The success nets of the with-ball moves (index m - kPass) and the chosen threshold.
struct PpqNets {
  std::vector<rl::Net> nets;
  double threshold = 0.9;
};

/// The PPQ policy. `nets` must outlive it.
class PpqPolicy : public AttackPolicy {
 public:
  PpqPolicy(const AttackEnv& env, const PpqNets* nets, double go_goal_distance = 12.0);
  int Choose(const AttackDecision& decision, rl::Rng* rng) override;
  /// P_m of with-ball move m in the observation (after the last Choose: its values).
  double Probability(const Eigen::VectorXd& obs, int move);

 private:
  AttackFeatureMap map_;
  const PpqNets* nets_;
  double go_goal_distance_;
  Eigen::VectorXd features_;
  rl::NetWorkspace ws_;
};

/// Loads a PPQ net file, checked against the task and physics; throws rl::FileError naming it.
PpqNets LoadPpqNets(const std::string& path, const AttackEnv& env);

}  // namespace stormer::tactics
