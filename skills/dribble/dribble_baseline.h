// The hand-coded dribble baseline (METHODS.md §1.5): kick ahead and follow. When the ball is
// kickable and the body faces the target (within turn_tolerance), kick it with the continuous
// kick whose departure velocity rolls it to a point `lead` m ahead of the player along the
// target direction in about three cycles (unless it already rolls that way), then dash after
// it; when the body is off the target, turn towards it (the moment compensated for the turn
// inertia) if the ball is slow, else stop the ball first. Without the ball: turn towards the
// ball's next position when more than turn_tolerance off, else dash (softer when close).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "libsim/command.h"
#include "libsim/geometry.h"
#include "skills/common/move_policy.h"
#include "skills/dribble/dribble_mdp.h"

namespace stormer::skills {

/// Settings of the baseline.
struct DribbleBaselineSettings {
  double lead = 1.8;                 // m the ball is kicked ahead of the player
  double turn_tolerance_deg = 20.0;  // turn when the body is further off, deg
};

/// The continuous kick whose noise-free departure velocity is u (capped at maxpower in the same
/// acceleration direction); nullopt if the ball is not kickable.
std::optional<sim::Command> KickForVelocity(const sim::Params& params, const sim::Player& player,
                                            const sim::Ball& ball, sim::Vec2 u);

/// The baseline. Name() "baseline".
class BaselineDribblePolicy : public MovePolicy<DribbleState> {
 public:
  explicit BaselineDribblePolicy(const DribbleMdp* mdp, DribbleBaselineSettings settings = {})
      : mdp_(mdp), settings_(settings) {}
  sim::Command Act(const DribbleState& s) override;
  std::unique_ptr<MovePolicy<DribbleState>> Clone() const override {
    return std::make_unique<BaselineDribblePolicy>(mdp_, settings_);
  }
  std::string Name() const override { return "baseline"; }

 private:
  const DribbleMdp* mdp_;
  DribbleBaselineSettings settings_;
};

}  // namespace stormer::skills
