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

/// The greedy baseline (METHODS.md §3.6): without the ball, the attacker that reaches it first
/// (ReachesBallFirst) intercepts and the others wait; with the ball, within shoot_distance of
/// the goal centre it shoots at the variant whose shot segment has the largest defender
/// clearance, otherwise it dribbles in the direction nearest the goal bearing.
class GreedyPolicy : public AttackPolicy {
 public:
  explicit GreedyPolicy(const AttackEnv& env, double shoot_distance = 18.0);
  int Choose(const AttackDecision& decision, rl::Rng* rng) override;

 private:
  sim::Params params_;
  MoveRules rules_;
  MoveSet moves_;
  ObsLayout layout_;
  double shoot_distance_;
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
/// The hand-coded baselines: greedy, script.
const std::vector<AttackBaselineDef>& AttackBaselines();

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

}  // namespace stormer::tactics
