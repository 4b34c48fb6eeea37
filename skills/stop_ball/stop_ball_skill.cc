// The stop-ball skill; see stop_ball_skill.h.
#include "skills/stop_ball/stop_ball_skill.h"

#include <utility>

#include "skills/common/frame.h"

namespace stormer::skills {

StopBallSkill::StopBallSkill(const sim::Params& params, const StopBallMdpSettings& settings,
                             std::vector<rl::Net> nets)
    : mdp_(params, settings), policy_(&mdp_, std::move(nets)) {}

StopBallState StopBallSkill::ToMdpState(const sim::WorldState& world, int player) const {
  const sim::Player& pl = world.players[player];
  const Frame frame{pl.pos, pl.body};
  StopBallState s;
  s.player = frame.Player(pl);
  s.ball = frame.Ball(world.ball);
  s.t = 0;
  const double d = (s.ball.pos - s.player.pos).R();
  if (d > mdp_.KickableRadius(s)) {
    s.terminal = rl::Terminal::kFailure;
  } else if (d <= mdp_.SuccessRadius(s) && s.ball.vel.R() <= mdp_.settings().max_residual_speed) {
    s.terminal = rl::Terminal::kSuccess;
  }
  return s;
}

sim::Command StopBallSkill::Command(const sim::WorldState& world, int player) {
  return policy_.Act(ToMdpState(world, player));
}

double StopBallSkill::Value(const sim::WorldState& world, int player) {
  return policy_.Value(ToMdpState(world, player));
}

}  // namespace stormer::skills
