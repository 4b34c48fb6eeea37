// The learned dribble as an agent skill (METHODS.md §1.5): "dribble in this direction" from a
// real world state, towards the point 8 m away in that direction. Built once from the physics,
// the MDP settings and the value nets; each call shifts and rotates the situation into the MDP
// frame (origin at the player, the dribble direction along +x, the target at (8, 0)), decides by
// one-step lookahead through the noise-free model and returns a body-relative command. (The MDP's
// out-of-pitch failure is not seen through the skill: the frame drops the pitch position.)
#pragma once

#include <vector>

#include "librl/net.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/common/move_policy.h"
#include "skills/dribble/dribble_mdp.h"

namespace stormer::skills {

/// The dribble skill. Not thread-safe (cached lookahead buffers): one per thread.
class DribbleSkill {
 public:
  /// `nets` must fit the MDP (one net, 8 inputs); copied.
  DribbleSkill(const sim::Params& params, const DribbleMdpSettings& settings,
               std::vector<rl::Net> nets);

  /// The command for player `player` dribbling towards direction `direction_rad` (global).
  /// Allocates nothing after the first call.
  sim::Command Command(const sim::WorldState& world, int player, double direction_rad);
  /// The nets' cost-to-go of the situation.
  double Value(const sim::WorldState& world, int player, double direction_rad);

  /// The MDP state of the situation (player at the origin, target at (8, 0)).
  DribbleState ToMdpState(const sim::WorldState& world, int player, double direction_rad) const;

  const DribbleMdp& mdp() const { return mdp_; }

 private:
  DribbleMdp mdp_;
  LookaheadPolicy<DribbleMdp> policy_;
};

}  // namespace stormer::skills
