// Tactical policies: what an attacker does at its decision points (METHODS.md §3.2, §3.6, §6).
//
// A policy chooses a move in the observation frame (attack_observation.h); the episode maps it to
// the field with MirrorMove. Each attacker has its own policy object (independent learners: no
// attacker sees the other's choice). Policies are not thread-safe: one per thread and attacker.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "librl/net_file.h"
#include "librl/rng.h"
#include "librl/smdp_q.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "tactics/attack_env.h"
#include "tactics/attack_estimates.h"
#include "tactics/attack_observation.h"
#include "tactics/attack_task.h"
#include "tactics/moves.h"

namespace stormer::tactics {

/// What a policy sees at a decision point.
struct AttackDecision {
  const sim::WorldState* world = nullptr;
  int attacker = 0;
  const AttackObservation* obs = nullptr;
  int previous_move = -1;  // this attacker's last move (observation frame), -1 at the start
};

/// A tactical policy.
class AttackPolicy {
 public:
  virtual ~AttackPolicy() = default;
  /// The move (observation frame) to start; must be legal for obs->has_ball. `rng` is the
  /// episode's exploration stream (deterministic policies ignore it).
  virtual int Choose(const AttackDecision& decision, rl::Rng* rng) = 0;
};

/// The greedy baseline (METHODS.md §3.6), "gets the ball and tries to score": without the ball,
/// the attacker that reaches it first (ReachesBallFirst) intercepts and the others keep the
/// supporting position (SupportAnchor); with the ball, it shoots at the best shot variant
/// whenever that shot's earliest-reach clearance (AttackEstimates::ShotClearance: no defender
/// can reach the ball before it crosses the goal line) exceeds `shot_margin`, from any
/// distance; otherwise it dribbles in the direction nearest the goal bearing.
/// What the hand-coded policies read of the environment (copies: a policy outlives no env).
struct PolicyFrame {
  explicit PolicyFrame(const AttackEnv& env)
      : params(env.params), rules(env.rules), moves(env.moves), layout(env.settings) {}
  sim::Params params;
  MoveRules rules;
  MoveSet moves;
  ObsLayout layout;
};

/// METHODS.md §3.6's greedy: shot_margin 0 (the shot is estimated to score), frozen with the task.
struct GreedyOptions {
  double shot_margin = 0.0;  // m
  EstimateModel model;
};
class GreedyPolicy : public AttackPolicy {
 public:
  explicit GreedyPolicy(const AttackEnv& env, const GreedyOptions& options = {});
  int Choose(const AttackDecision& decision, rl::Rng* rng) override;

 private:
  PolicyFrame f_;
  GreedyOptions options_;
};

/// The off-ball move towards SupportSpot of the ball: go in the direction nearest its bearing
/// while farther than 2 m from it, else wait.
int SupportAnchor(sim::Vec2 self, sim::Vec2 ball);

/// The rules baseline: a hand-coded attack in the style of the action-chain evaluation of the
/// strongest RoboCup 2D teams, every with-ball move scored by the earliest-reach model
/// (attack_estimates.h). With the ball: shoot at the best variant if its clearance exceeds
/// shot_margin; else pass to the teammate with the best Placement if the first defender needs at
/// least pass_margin cycles more than the receiver and the receiver's Placement beats the
/// holder's by pass_gain; else dribble in the most open direction (the 8 m point inside the pitch
/// by 1 m with the best Placement + lane_weight * min(the dribble lane's defender clearance,
/// 8 m)). Without the ball: the attacker that reaches it first intercepts; the others move to
/// the point (of the eight 5 m steps or staying) that opens a pass, by Placement + lane_weight *
/// min(the pass lane's defender clearance, 8 m), points within 6 m of the ball or 2 m of a line
/// scoring 10 less.
/// The defaults are frozen with the task: chosen on calibration set 2 with the baseline alone
/// (README "Calibration"), before any learned training.
struct RulesOptions {
  double shot_margin = 0.0;  // m
  int pass_margin = 5;       // cycles
  double pass_gain = 5.0;    // m
  double lane_weight = 2.0;  // 1
  EstimateModel model;
};
class RulesPolicy : public AttackPolicy {
 public:
  explicit RulesPolicy(const AttackEnv& env, const RulesOptions& options = {});
  int Choose(const AttackDecision& decision, rl::Rng* rng) override;

 private:
  PolicyFrame f_;
  RulesOptions options_;
};

/// The script baseline, what a newcomer writes first: the attacker that has the ball at its
/// first decision passes to its nearest teammate at once; from then on whoever has the ball
/// shoots at the goal centre; without the ball, the attacker that reaches it first intercepts
/// (ReachesBallFirst) and the others wait.
class ScriptPolicy : public AttackPolicy {
 public:
  explicit ScriptPolicy(const AttackEnv& env);
  int Choose(const AttackDecision& decision, rl::Rng* rng) override;

 private:
  MoveSet moves_;
  ObsLayout layout_;
};

/// A hand-coded baseline's entry in the table the benchmark plays (in this order).
struct AttackBaselineDef {
  std::string name;     // the benchmark row, e.g. "greedy"
  std::string summary;  // one line
  std::function<std::unique_ptr<AttackPolicy>(const AttackEnv&)> make;
};
/// The hand-coded baselines: greedy, script, rules.
const std::vector<AttackBaselineDef>& AttackBaselines();
/// The baseline named `name`, or nullptr.
const AttackBaselineDef* FindAttackBaseline(const std::string& name);

/// The learned policy: greedy (epsilon = 0) or epsilon-greedy over one attacker's Q nets, with
/// the coordination tie-break (keep the previous move when its Q is within `tolerance` of the
/// least).
class QPolicy : public AttackPolicy {
 public:
  /// `nets` must outlive the policy and not change while it decides (read through an
  /// evaluator of its own).
  QPolicy(const rl::QNets* nets, double epsilon = 0.0, double tolerance = 0.0);
  int Choose(const AttackDecision& decision, rl::Rng* rng) override;
  void set_epsilon(double epsilon) { epsilon_ = epsilon; }

 private:
  rl::QEvaluator evaluator_;
  double epsilon_;
  double tolerance_;
};

/// Every agent's trained nets from a tactic net file (agent i's move nets i * moves ..), checked
/// against the task and the learner that must have trained them (so that one learner's nets are
/// never reported as another's); throws rl::FileError naming the file.
struct AttackNets {
  std::vector<rl::QNets> agents;
  rl::NetFile file;
};
AttackNets LoadAttackNets(const std::string& path, const AttackEnv& env, const rl::QFeatureMap* map,
                          const std::string& learner);
/// The same for a file already read from `path` (which the errors name).
AttackNets AttackNetsOf(rl::NetFile file, const std::string& path, const AttackEnv& env,
                        const rl::QFeatureMap* map, const std::string& learner);

}  // namespace stormer::tactics
