// The learned intercept as an agent skill: "get the ball" from a real world state
// (METHODS.md §1.3).
//
// The skill moves the situation into the intercept MDP's frame (skills::Frame with the origin at
// the ball and the x axis along the ball's velocity, or along ball -> player for a ball at rest),
// where the ball sits at the origin rolling along +x as in the MDP's start states, and acts by
// the greedy one-step lookahead with the value nets. The command is body-relative, so it applies
// unchanged in the real world. Built once; Command and Value allocate nothing after their first
// call. Not thread-safe (the lookahead keeps buffers): one skill per thread.
#pragma once

#include <vector>

#include "librl/net.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/common/frame.h"
#include "skills/common/move_policy.h"
#include "skills/intercept/intercept_mdp.h"

namespace stormer::skills {

/// The intercept skill over one value net.
class InterceptSkill {
 public:
  /// `nets` must fit the intercept MDP (one net with 6 inputs; throws std::invalid_argument).
  InterceptSkill(const sim::Params& params, std::vector<rl::Net> nets,
                 const InterceptMdpSettings& settings = {});
  InterceptSkill(const InterceptSkill&) = delete;
  InterceptSkill& operator=(const InterceptSkill&) = delete;

  /// The command that advances player `player`'s intercept of the world's ball.
  sim::Command Command(const sim::WorldState& world, int player);
  /// The value net's cost-to-go of the situation (0 when already in S+, 1 in S-): about c_step
  /// per cycle still needed.
  double Value(const sim::WorldState& world, int player);

  /// The frame of the situation (see the file comment) and the MDP state in it.
  static Frame FrameOf(const sim::WorldState& world, int player);
  InterceptState ToMdpState(const sim::WorldState& world, int player) const;

  const InterceptMdp& mdp() const { return mdp_; }

 private:
  InterceptMdp mdp_;
  LookaheadPolicy<InterceptMdp> policy_;
};

}  // namespace stormer::skills
