// The learned go-to-position move as an agent skill: "run to this point, around that opponent"
// from a real world state (METHODS.md §1.4).
//
// The skill moves the situation into the MDP's frame (skills::Frame with the origin at the player
// and the x axis towards the target; along the body if the player stands on the target), puts
// the given opponent (if any) in as the MDP's obstacle, and acts by the greedy one-step
// lookahead with the value nets. The command is body-relative, so it applies unchanged in the
// real world. Built once; Command and Value allocate nothing after their first call. Not
// thread-safe (the lookahead keeps buffers): one skill per thread.
#pragma once

#include <vector>

#include "librl/net.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/common/frame.h"
#include "skills/common/move_policy.h"
#include "skills/go_to_position/go_to_position_mdp.h"

namespace stormer::skills {

/// The go-to-position skill over one value net.
class GoToPositionSkill {
 public:
  /// `nets` must fit the MDP (one net with 8 inputs; throws std::invalid_argument).
  GoToPositionSkill(const sim::Params& params, std::vector<rl::Net> nets,
                    const GoToPositionMdpSettings& settings = {});
  GoToPositionSkill(const GoToPositionSkill&) = delete;
  GoToPositionSkill& operator=(const GoToPositionSkill&) = delete;

  /// The command that advances player `player` towards `target` (global frame, m), avoiding
  /// player index `obstacle` (-1: none).
  sim::Command Command(const sim::WorldState& world, int player, sim::Vec2 target, int obstacle);
  /// The value net's cost-to-go (0 at the target, 1 on a collision): about c_step per cycle.
  double Value(const sim::WorldState& world, int player, sim::Vec2 target, int obstacle);

  /// The frame of the situation (see the file comment) and the MDP state in it.
  static Frame FrameOf(const sim::WorldState& world, int player, sim::Vec2 target);
  GoToPositionState ToMdpState(const sim::WorldState& world, int player, sim::Vec2 target,
                               int obstacle) const;

  const GoToPositionMdp& mdp() const { return mdp_; }

 private:
  GoToPositionMdp mdp_;
  LookaheadPolicy<GoToPositionMdp> policy_;
};

}  // namespace stormer::skills
