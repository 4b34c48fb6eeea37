// The go-to-position skill; see go_to_position_skill.h.
#include "skills/go_to_position/go_to_position_skill.h"

#include <utility>

namespace stormer::skills {

GoToPositionSkill::GoToPositionSkill(const sim::Params& params, std::vector<rl::Net> nets,
                                     const GoToPositionMdpSettings& settings)
    : mdp_(params, settings), policy_(&mdp_, std::move(nets)) {}

Frame GoToPositionSkill::FrameOf(const sim::WorldState& world, int player, sim::Vec2 target) {
  const sim::Player& pl = world.players[player];
  const sim::Vec2 to = target - pl.pos;
  Frame f;
  f.origin = pl.pos;
  f.angle = to.R2() > 0.0 ? to.Th() : pl.body;
  return f;
}

GoToPositionState GoToPositionSkill::ToMdpState(const sim::WorldState& world, int player,
                                                sim::Vec2 target, int obstacle) const {
  const Frame f = FrameOf(world, player, target);
  GoToPositionState s;
  s.player = f.Player(world.players[player]);
  s.target = f.Point(target);
  s.has_opponent = obstacle >= 0 && obstacle < world.num_players && obstacle != player;
  if (s.has_opponent) s.opponent = f.Player(world.players[obstacle]);
  s.t = 0;
  return s;
}

sim::Command GoToPositionSkill::Command(const sim::WorldState& world, int player, sim::Vec2 target,
                                        int obstacle) {
  return policy_.Act(ToMdpState(world, player, target, obstacle));
}

double GoToPositionSkill::Value(const sim::WorldState& world, int player, sim::Vec2 target,
                                int obstacle) {
  return policy_.Value(ToMdpState(world, player, target, obstacle));
}

}  // namespace stormer::skills
