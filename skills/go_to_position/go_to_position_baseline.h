// The hand-coded go-to-position baseline: turn-then-dash towards the target, stepping around
// the opponent (METHODS.md §1.4 and §2.2).
//
// Each cycle, from the current position: if the opponent lies ahead on the way (its projection
// on the segment player -> target strictly inside it) within avoid_width of the line, aim at a
// waypoint beside it, `clearance` metres from it perpendicular to the line on the side away from
// it (the side of the body direction when it stands on the line); otherwise aim at the target.
// Aim from the drifted position (pos + vel): turn by the error (moment = error * (1 +
// inertia_moment * speed), clamped to +-180 deg) when it exceeds asin(min(1, aim_radius /
// distance)), else dash 100; if the noise-free model says that dash collides with the opponent,
// turn away from it instead.
#pragma once

#include <memory>
#include <string>

#include "libsim/command.h"
#include "skills/common/move_policy.h"
#include "skills/go_to_position/go_to_position_mdp.h"

namespace stormer::skills {

/// Settings of the baseline.
struct GoToPositionBaselineSettings {
  double avoid_width = 1.0;          // opponents within this of the line are stepped around, m
  double clearance = 1.2;            // waypoint distance from the opponent, m
  double target_aim_radius = 0.7;    // aim tolerance radius at the target, m
  double waypoint_aim_radius = 0.3;  // aim tolerance radius at a waypoint, m
};

/// The baseline (see the file comment).
class GoToPositionBaselinePolicy : public MovePolicy<GoToPositionState> {
 public:
  explicit GoToPositionBaselinePolicy(const GoToPositionMdp* mdp,
                                      const GoToPositionBaselineSettings& settings = {})
      : mdp_(mdp), settings_(settings) {}
  sim::Command Act(const GoToPositionState& s) override;
  std::unique_ptr<MovePolicy<GoToPositionState>> Clone() const override {
    return std::make_unique<GoToPositionBaselinePolicy>(mdp_, settings_);
  }
  std::string Name() const override { return "baseline"; }

  /// The point aimed at from s (the target or the waypoint beside the opponent).
  sim::Vec2 AimPoint(const GoToPositionState& s, bool* waypoint = nullptr) const;

 private:
  const GoToPositionMdp* mdp_;
  GoToPositionBaselineSettings settings_;
};

}  // namespace stormer::skills
