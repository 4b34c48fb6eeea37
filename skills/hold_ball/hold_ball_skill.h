// The learned hold-ball move as an agent skill (METHODS.md §1.7): "keep the ball away from this
// opponent" from a real world state. Built once from the physics, the MDP settings and the value
// nets; each call shifts and rotates the situation into the MDP frame (origin at the holder, +x
// along its body; the features are body-relative and the physics, the chaser included, is
// invariant under the transform), decides by one-step lookahead through the noise-free model
// (the opponent modelled as the fixed chaser) and returns a body-relative command.
#pragma once

#include <vector>

#include "librl/net.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/common/move_policy.h"
#include "skills/hold_ball/hold_ball_mdp.h"

namespace stormer::skills {

/// The hold-ball skill. Not thread-safe (cached lookahead buffers): one per thread.
class HoldBallSkill {
 public:
  /// `nets` must fit the MDP (one net, 11 inputs by default); copied.
  HoldBallSkill(const sim::Params& params, const HoldBallMdpSettings& settings,
                std::vector<rl::Net> nets);

  /// The command for player `player` holding the ball against player `opponent`; `elapsed`
  /// cycles of the hold already passed (the nets value the remaining time; default: a fresh
  /// hold). Allocates nothing after the first call.
  sim::Command Command(const sim::WorldState& world, int player, int opponent, int elapsed = 0);
  /// The nets' probability of losing the ball in the remaining cycles (0 / 1 when terminal).
  double Value(const sim::WorldState& world, int player, int opponent, int elapsed = 0);

  /// The MDP state of the situation.
  HoldBallState ToMdpState(const sim::WorldState& world, int player, int opponent,
                           int elapsed) const;

  const HoldBallMdp& mdp() const { return mdp_; }

 private:
  HoldBallMdp mdp_;
  LookaheadPolicy<HoldBallMdp> policy_;
};

}  // namespace stormer::skills
