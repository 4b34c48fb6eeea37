// The hold-ball skill; see hold_ball_skill.h.
#include "skills/hold_ball/hold_ball_skill.h"

#include <algorithm>
#include <utility>

#include "skills/common/frame.h"

namespace stormer::skills {

HoldBallSkill::HoldBallSkill(const sim::Params& params, const HoldBallMdpSettings& settings,
                             std::vector<rl::Net> nets)
    : mdp_(params, settings), policy_(&mdp_, std::move(nets)) {}

HoldBallState HoldBallSkill::ToMdpState(const sim::WorldState& world, int player, int opponent,
                                        int elapsed) const {
  const sim::Player& pl = world.players[player];
  const Frame frame{pl.pos, pl.body};
  HoldBallState s;
  s.player = frame.Player(pl);
  s.opponent = frame.Player(world.players[opponent]);
  s.ball = frame.Ball(world.ball);
  s.t = std::clamp(elapsed, 0, mdp_.MaxSteps() - 1);
  if (mdp_.Lost(s.ball.pos, s.player, s.opponent)) s.terminal = rl::Terminal::kFailure;
  return s;
}

sim::Command HoldBallSkill::Command(const sim::WorldState& world, int player, int opponent,
                                    int elapsed) {
  return policy_.Act(ToMdpState(world, player, opponent, elapsed));
}

double HoldBallSkill::Value(const sim::WorldState& world, int player, int opponent, int elapsed) {
  return policy_.Value(ToMdpState(world, player, opponent, elapsed));
}

}  // namespace stormer::skills
