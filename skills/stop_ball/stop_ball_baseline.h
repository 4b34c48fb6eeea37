// The hand-coded stop-ball baseline (METHODS.md §1.6): every cycle, the best one-kick stop — the
// continuous kick whose departure velocity u is the smallest one that keeps the ball inside the
// S+ disc (R_k - safety margin, less a noise margin) around the player's next position. The
// reachable departure velocities form the disc |u - v_ball| <= a_max (a_max = maxpower x
// kick_power_rate x the kick's position rate, capped at ball_accel_max), the landing constraint
// the disc |u - (p_player_next - p_ball)| <= r; the minimum-norm point of their intersection is
// computed exactly (0, a projection of 0 onto one disc that lies in the other, or a point where
// the two circles cross). If they do not intersect, the kick that slows the ball the most.
#pragma once

#include <memory>
#include <string>

#include "libsim/command.h"
#include "libsim/geometry.h"
#include "skills/common/move_policy.h"
#include "skills/stop_ball/stop_ball_mdp.h"

namespace stormer::skills {

/// The minimum-norm point of the intersection of the discs (c1, r1) and (c2, r2); false (and
/// *out untouched) if they do not intersect.
bool MinNormInDiscs(sim::Vec2 c1, double r1, sim::Vec2 c2, double r2, sim::Vec2* out);

/// The baseline (see the file comment). Name() "baseline".
class BaselineStopBallPolicy : public MovePolicy<StopBallState> {
 public:
  /// `noise_margin`: metres kept inside the S+ disc against the step's noise.
  explicit BaselineStopBallPolicy(const StopBallMdp* mdp, double noise_margin = 0.05)
      : mdp_(mdp), noise_margin_(noise_margin) {}
  sim::Command Act(const StopBallState& s) override;
  std::unique_ptr<MovePolicy<StopBallState>> Clone() const override {
    return std::make_unique<BaselineStopBallPolicy>(mdp_, noise_margin_);
  }
  std::string Name() const override { return "baseline"; }

 private:
  const StopBallMdp* mdp_;
  double noise_margin_;
};

}  // namespace stormer::skills
