// What a deciding attacker sees (METHODS.md §3.1) and what each move's Q net gets (§3.5).
//
// The observation frame: origin at the centre of the attacked goal line, x axis from the goal
// into the field, y mirrored so that the ball's y >= 0 ("mirrored" when the field's ball y < 0).
// A field point (x, y) is (52.5 - x, s y) with s = -1 when mirrored, else 1; velocities and the
// body direction transform alike. Moves chosen in this frame are mapped back with MirrorMove.
//
// Observation vector (unscaled; metres, m/cycle), for the deciding attacker "self" of N attackers
// against M defenders (ObsLayout gives every index):
//   0-3     ball position, velocity
//   4-9     self position, velocity, cos and sin of the body direction
//   then    each teammate, nearest to self first (SortedTeammates), the same 6 entries
//   then    each defender, nearest to the ball first (ties: index order): position, velocity
//   then    self has the ball (0/1), each teammate has the ball (0/1, same order), elapsed cycles
//           / max_cycles, EarliestReach cycles of self, of each teammate (same order) and of the
//           nearest-reaching defender (capped at reach_horizon + 1)
// In 2v1 / 2v2 that is the paper's layout: 10-15 the teammate, 16-19 (20-23) the defenders.
//
// Q-net inputs (AttackFeatureMap): the observation scaled (positions / 50, velocities / 2.7,
// reach cycles / 60), then per move:
//   pass j      ball-teammate j distance / 50, least defender distance to the pass segment / 20,
//               the pass's reach margin (defender minus receiver cycles, attack_estimates.h,
//               clipped to +-20) / 10
//   shoot       ball-target distance / 50, the target's bearing from the ball relative to the
//               goal axis / pi, least defender distance to the shot segment / 20, the shot's
//               earliest-reach clearance (AttackEstimates::ShotClearance) / 10
//   dribble k   nearest defender inside the 30-deg cone in direction k / 20 (1 if none within
//               20 m), the 8 m point's distance to the goal centre / 50, its distance inside
//               the pitch lines / 10 (negative outside) and its Placement / 10
//   go k        the 5 m point's distance to the goal centre / 50, its nearest defender / 20, its
//               Placement / 10
//   intercept, wait, hold: nothing more
// and zeros up to kMoveFeatures entries, so that all nets have the same inputs (one net file
// holds them). Distances are capped at 20 m before scaling where "/ 20" is written.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "librl/smdp_q.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "tactics/attack_task.h"
#include "tactics/moves.h"

namespace stormer::tactics {

/// The observation's indices for N attackers and M defenders (the file comment).
class ObsLayout {
 public:
  ObsLayout(int num_attackers, int num_defenders)
      : na_(num_attackers), nd_(num_defenders), tail_(10 + 6 * (na_ - 1) + 4 * nd_) {}
  explicit ObsLayout(const AttackSettings& s) : ObsLayout(s.num_attackers, s.num_defenders) {}
  int num_attackers() const { return na_; }
  int num_mates() const { return na_ - 1; }
  int num_defenders() const { return nd_; }
  static constexpr int Ball() { return 0; }
  static constexpr int Self() { return 4; }
  int Mate(int j) const { return 10 + 6 * j; }
  int Defender(int k) const { return 10 + 6 * (na_ - 1) + 4 * k; }
  int SelfBall() const { return tail_; }
  int MateBall(int j) const { return tail_ + 1 + j; }
  int Time() const { return tail_ + na_; }
  int ReachSelf() const { return tail_ + na_ + 1; }
  int ReachMate(int j) const { return tail_ + na_ + 2 + j; }
  int ReachDefender() const { return tail_ + 2 * na_ + 1; }
  int Size() const { return tail_ + 2 * na_ + 2; }

 private:
  int na_, nd_, tail_;
};

/// Move-specific Q-net inputs after the scaled observation (zero-padded).
inline constexpr int kMoveFeatures = 4;

/// An attacker's observation.
struct AttackObservation {
  Eigen::VectorXd v;                           // see the file comment
  bool mirrored = false;                       // the field's ball y < 0
  bool has_ball = false;                       // the ball is kickable for self
  int self = 0;                                // the player index of self
  std::array<int, kMaxAttackers - 1> mates{};  // the teammates' player indices, in their order
};

/// Distance from p to the segment a-b, m.
double SegmentDistance(sim::Vec2 p, sim::Vec2 a, sim::Vec2 b);
/// The direction k (0..7, observation frame) nearest the bearing from `from` to `to`; ties: the
/// lowest k.
int DirectionTowards(sim::Vec2 from, sim::Vec2 to);
/// The same towards the goal centre (the origin of the observation frame).
inline int DirectionTowardsGoal(sim::Vec2 from) { return DirectionTowards(from, {0.0, 0.0}); }
/// Direction k's unit vector in the observation frame.
sim::Vec2 ObsDirection(int k);
/// Distance of an observation-frame point inside the pitch lines (negative outside), m.
double ObsInsidePitch(sim::Vec2 p);

/// The observation of attacker `self` (0..N-1).
AttackObservation Observe(const sim::Params& params, const AttackSettings& settings,
                          const sim::WorldState& world, int self);

/// True iff self reaches the ball first among the attackers by the observation's EarliestReach
/// cycles (ties: the lowest player index): the attacker that greedy and PPQ send to intercept.
bool ReachesBallFirst(const AttackObservation& obs, const ObsLayout& layout);

/// The observation-frame target of shot variant `shot` (the goal centre at the origin).
sim::Vec2 ObsShotTarget(const sim::Params& params, const MoveRules& rules, int shot);

/// The Q nets' view of the observations: one net per move of the task's MoveSet, with-ball moves
/// legal iff self has the ball.
class AttackFeatureMap : public rl::QFeatureMap {
 public:
  AttackFeatureMap(const sim::Params& params, const AttackSettings& settings,
                   const MoveRules& rules = {});
  int NumActions() const override { return moves_.size(); }
  int ObservationSize() const override { return layout_.Size(); }
  const ObsLayout& layout() const { return layout_; }
  const MoveSet& moves() const { return moves_; }
  int NumInputs(int action) const override;
  /// Per move; action -1 gives the names shared by all nets (move_feature_1..3 for the last).
  /// 2v1 / 2v2 name the teammate "mate"; larger tasks "mate1", "mate2", ...
  std::vector<std::string> FeatureNames(int action) const override;
  bool Legal(const Eigen::VectorXd& obs, int action) const override;
  void Features(const Eigen::VectorXd& obs, int action,
                Eigen::Ref<Eigen::VectorXd> out) const override;

 private:
  ObsLayout layout_;
  MoveSet moves_;
  sim::Params params_;
  MoveRules rules_;
};

}  // namespace stormer::tactics
