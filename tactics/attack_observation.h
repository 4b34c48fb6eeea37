// What a deciding attacker sees (METHODS.md §3.1) and what each move's Q net gets (§3.5).
//
// The observation frame: origin at the centre of the attacked goal line, x axis from the goal
// into the field, y mirrored so that the ball's y >= 0 ("mirrored" when the field's ball y < 0).
// A field point (x, y) is (52.5 - x, s y) with s = -1 when mirrored, else 1; velocities and the
// body direction transform alike. Moves chosen in this frame are mapped back with MirrorMove.
//
// Observation vector (unscaled; metres, m/cycle), for the deciding attacker "self":
//   0-3     ball position, velocity
//   4-9     self position, velocity, cos and sin of the body direction
//   10-15   teammate, the same
//   16-19   nearest defender to the ball: position, velocity
//   20-23   (2v2) the other defender
//   then    self has the ball (0/1), teammate has the ball (0/1), elapsed cycles / max_cycles,
//           EarliestReach cycles of self, teammate and the nearest-reaching defender (capped at
//           reach_horizon + 1)
//
// Q-net inputs (AttackFeatureMap): the observation scaled (positions / 50, velocities / 2.7,
// reach cycles / 60), then per move:
//   pass        ball-teammate distance / 50, least defender distance to the pass segment / 20
//   shoot       ball-target distance / 50, the target's bearing from the ball relative to the
//               goal axis / pi, least defender distance to the shot segment / 20
//   dribble k   nearest defender inside the 30-deg cone in direction k / 20 (1 if none within
//               20 m), the 8 m point's distance to the goal centre / 50 and its distance inside
//               the pitch lines / 10 (negative outside)
//   go k        the 5 m point's distance to the goal centre / 50, its nearest defender / 20
//   intercept, wait, hold: nothing more
// and zeros up to kMoveFeatures entries, so that all 23 nets have the same inputs (one net
// file holds them). Distances are capped at 20 m before scaling where "/ 20" is written.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "librl/smdp_q.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "tactics/attack_task.h"
#include "tactics/moves.h"

namespace stormer::tactics {

/// Observation indices.
inline constexpr int kObsBall = 0;
inline constexpr int kObsSelf = 4;
inline constexpr int kObsMate = 10;
inline constexpr int kObsDefenders = 16;
/// Move-specific Q-net inputs after the scaled observation (zero-padded).
inline constexpr int kMoveFeatures = 3;
/// Observation length for `num_defenders` defenders.
constexpr int ObservationSize(int num_defenders) { return kObsDefenders + 4 * num_defenders + 6; }
/// Index of the first of the six trailing entries.
constexpr int ObsTail(int num_defenders) { return kObsDefenders + 4 * num_defenders; }

/// An attacker's observation.
struct AttackObservation {
  Eigen::VectorXd v;      // see the file comment
  bool mirrored = false;  // the field's ball y < 0
  bool has_ball = false;  // the ball is kickable for self
};

/// Distance from p to the segment a-b, m.
double SegmentDistance(sim::Vec2 p, sim::Vec2 a, sim::Vec2 b);
/// The direction k (0..7, observation frame) nearest the bearing from `from` to the goal centre
/// (the origin of the observation frame); ties: the lowest k.
int DirectionTowardsGoal(sim::Vec2 from);

/// The observation of attacker `self` (0 or 1).
AttackObservation Observe(const sim::Params& params, const AttackSettings& settings,
                          const sim::WorldState& world, int self);

/// The Q nets' view of the observations: 23 moves, with-ball moves legal iff self has the ball.
class AttackFeatureMap : public rl::QFeatureMap {
 public:
  AttackFeatureMap(const sim::Params& params, const AttackSettings& settings,
                   const MoveRules& rules = {});
  int NumActions() const override { return kNumMoves; }
  int ObservationSize() const override { return obs_size_; }
  int NumInputs(int action) const override;
  /// Per move; action -1 gives the names shared by all nets (move_feature_1..3 for the last).
  std::vector<std::string> FeatureNames(int action) const override;
  bool Legal(const Eigen::VectorXd& obs, int action) const override;
  void Features(const Eigen::VectorXd& obs, int action,
                Eigen::Ref<Eigen::VectorXd> out) const override;

 private:
  int num_defenders_;
  int obs_size_;
  double goal_half_width_;
  MoveRules rules_;
};

}  // namespace stormer::tactics
