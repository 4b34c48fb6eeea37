// The PPQ tactic ("priority and probability of success", PAPER.md §5.1, METHODS.md §6), the
// Brainstormers' competition method of 2000: every with-ball move has a success-probability net
// P_m(s), and the moves are tried in a fixed priority order; the first with P_m >= threshold is
// taken, and if none qualifies the one with the largest P_m.
//
// Our reconstruction (nothing more is published):
// - Success nets for the 13 with-ball moves, n-5-1 (tanh hidden, logistic output) on the move's
//   Q-net features (attack_observation.h), fitted by Rprop on labelled outcomes: from situations
//   where an attacker has the ball, drawn from exploring episodes on training seeds, each move is
//   executed alone (the teammate waits, and intercepts once the ball is free; the defenders run
//   their policy) and labelled 1 if it reached its own goal: a pass is received by the teammate,
//   a shot scores, a dribble or hold ends by its own rule with the ball kept.
// - With-ball priority: the best shot (largest P among the three), a pass if it goes forward (the
//   teammate nearer the goal centre than the ball), the dribble towards the goal, the other
//   dribbles by P, hold.
// - Without the ball (no nets, METHODS §6's list as a rule): intercept if this attacker reaches
//   the ball first (EarliestReach, as greedy), else go towards the goal while farther than
//   go_goal_distance from the goal centre, else wait.
// - The threshold is chosen from {0.8, 0.85, 0.9, 0.95, 0.98} by the scoring rate on the
//   progress set (held-out set 0), never on the benchmark set, and stored in the net file.
#pragma once

#include <array>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "librl/net.h"
#include "librl/net_file.h"
#include "tactics/attack_eval.h"
#include "tactics/attack_observation.h"
#include "tactics/attack_policy.h"

namespace stormer::tactics {

inline constexpr int kNumBallMoves = kNumMoves - kPass;  // 13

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
  int num_defenders_;
  Eigen::VectorXd features_;
  rl::NetWorkspace ws_;
};

/// How the PPQ nets are trained.
struct PpqTrainSettings {
  std::string task = "2v1";
  std::string preset = "v19";
  std::string nets_dir;
  uint64_t seed = 1;
  int threads = 0;
  int situations = 3000;  // labelled situations (each gives one pattern per with-ball move)
  double explore = 0.5;   // situation episodes: probability of a random move per decision
  int epochs = 300;       // Rprop epochs per net
  int hidden = 5;
  int label_max_cycles = 40;  // a pass or shot must succeed within this many cycles
  int eval_episodes = 200;    // progress-set episodes per threshold
  std::string out;            // "" = ppq-<task>-<preset label>-seed<N>.net
};

/// What training did.
struct PpqTrainResult {
  PpqTrainSettings settings;  // resolved
  PpqNets nets;
  std::vector<double> positive_rate;  // per with-ball move: the fraction of successful labels
  std::vector<std::pair<double, rl::SuccessSummary>> sweep;  // threshold -> progress-set rate
  double seconds = 0.0;
};

/// Labels, fits, sweeps the threshold and writes the net file (atomically).
PpqTrainResult TrainPpq(const PpqTrainSettings& settings,
                        const std::function<void(const std::string&)>& progress = {});

/// Loads a PPQ net file, checked against the task and physics; throws rl::FileError naming it.
PpqNets LoadPpqNets(const std::string& path, const AttackEnv& env);

}  // namespace stormer::tactics
