// The learned stop-ball move as an agent skill (METHODS.md §1.6): "stop the arriving ball" from
// a real world state. Built once from the physics, the MDP settings and the value nets; each call
// shifts and rotates the situation into the MDP frame (origin at the player, +x along its body:
// the features are body-relative and the physics is invariant under the transform), decides by
// the learned policy (one-step lookahead through the noise-free model, the exact stop / settle
// shortcut) and returns a body-relative command that applies unchanged in the real world.
#pragma once

#include <vector>

#include "librl/net.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/common/move_policy.h"
#include "skills/stop_ball/stop_ball_mdp.h"

namespace stormer::skills {

/// The stop-ball skill. Not thread-safe (the lookahead buffers are cached): one per thread.
class StopBallSkill {
 public:
  /// `nets` must fit the MDP (one net, 6 inputs); copied.
  StopBallSkill(const sim::Params& params, const StopBallMdpSettings& settings,
                std::vector<rl::Net> nets);

  /// The command for player `player` of `world`. Allocates nothing after the first call.
  sim::Command Command(const sim::WorldState& world, int player);
  /// The nets' cost-to-go of the situation (0 / 1 when it already is in S+ / S-).
  double Value(const sim::WorldState& world, int player);

  /// The MDP state of the situation (player at the origin, body along +x).
  StopBallState ToMdpState(const sim::WorldState& world, int player) const;

  const StopBallMdp& mdp() const { return mdp_; }

 private:
  StopBallMdp mdp_;
  LookaheadPolicy<StopBallMdp> policy_;
};

}  // namespace stormer::skills
