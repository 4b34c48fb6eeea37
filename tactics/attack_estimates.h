// What the earliest-reach model (attack_task.h: ChaseBall) says about an observation (METHODS.md
// §3.6): does a shot score, does a pass arrive, how well placed is a point. The greedy and rules
// baselines decide by these estimates, and the Q nets get them as features, so that a learned
// attack knows at least what the baselines know.
//
// Everything is in the observation frame (attack_observation.h: the goal centre at the origin,
// the field in +x) and uses only the observation: every runner is of the default type at full
// power; a defender's body is taken to face the ball (the observation has none, and the
// defenders chase the ball), so a ball leaving more than turn_threshold_deg off that line costs
// it a turn cycle; a teammate's body is its observed one. A kicked ball leaves `kick_delay`
// cycles after the decision, the defenders running at the ball meanwhile (frozen at 0: the
// value where greedy scores most, README "Calibration"; the learned kick really needs 3-4
// kicks for a shot, but the defenders' pursuit also loses time to turns that this model does
// not count).
#pragma once

#include <Eigen/Core>

#include "libsim/geometry.h"
#include "libsim/params.h"
#include "tactics/attack_observation.h"
#include "tactics/attack_task.h"
#include "tactics/moves.h"

namespace stormer::tactics {

/// The model's numbers.
struct EstimateModel {
  int kick_delay = 0;                // cycles before a kicked ball leaves (frozen with greedy)
  double turn_threshold_deg = 10.0;  // as the defenders'
  int horizon = 60;                  // cycles looked ahead
};

/// An observation's ball, players and model, read once (params and rules must outlive it).
class AttackEstimates {
 public:
  AttackEstimates(const sim::Params& params, const MoveRules& rules, const ObsLayout& layout,
                  const Eigen::VectorXd& obs, const EstimateModel& model = {});

  sim::Vec2 ball() const { return ball_; }
  sim::Vec2 self() const { return self_; }
  sim::Vec2 mate(int j) const { return mates_[j].pos; }
  sim::Vec2 defender(int k) const { return defenders_[k].pos; }
  int num_mates() const { return num_mates_; }
  int num_defenders() const { return num_defenders_; }

  /// Shot variant `shot` kicked from `from` at kick_speed_max towards its target: the least
  /// slack of any defender (ChaseBall) until the ball crosses the goal line, m; > 0 means no
  /// defender can reach it in time: the shot is estimated to score. -kNoShot if the ball would
  /// stop before the line.
  double ShotClearance(sim::Vec2 from, int shot) const;
  /// The best variant from `from` (ties: the middle, then the lower index) and its clearance.
  int BestShot(sim::Vec2 from, double* clearance) const;
  /// How well placed a ball at `from` is: its best shot clearance, clipped to [-10, 10] m.
  double Placement(sim::Vec2 from) const;

  /// A pass from the ball to teammate j as the pass move kicks it: the cycles until the
  /// receiver and until the first defender could have the ball (horizon + 1: never).
  struct Pass {
    int receiver = 0;
    int defender = 0;
    int margin() const { return defender - receiver; }
  };
  Pass EstimatePass(int j) const;

  /// The least distance of any defender to the segment a-b, m.
  double LaneClearance(sim::Vec2 a, sim::Vec2 b) const;
  /// The distance of the nearest defender to `p`, m.
  double NearestDefenderDistance(sim::Vec2 p) const;

  static constexpr double kNoShot = 30.0;

 private:
  const sim::Params* params_;
  const MoveRules* rules_;
  EstimateModel model_;
  sim::Vec2 ball_, self_;
  Runner mates_[kMaxAttackers - 1];
  Runner defenders_[kMaxDefenders];
  int num_mates_ = 0, num_defenders_ = 0;
};

/// The supporting position of an attacker that does not go for the ball (greedy's and rules'
/// anchor): 8 m nearer the goal line than the ball (but at least 8 m from it) and 12 m across
/// from the ball towards the other post side, i.e. (max(8, bx - 8), by - 12) in the observation
/// frame (where by >= 0), its |y| at most 20 m.
sim::Vec2 SupportSpot(sim::Vec2 ball);

}  // namespace stormer::tactics
