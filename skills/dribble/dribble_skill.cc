// The dribble skill; see dribble_skill.h.
#include "skills/dribble/dribble_skill.h"

#include <utility>

#include "skills/common/frame.h"

namespace stormer::skills {

DribbleSkill::DribbleSkill(const sim::Params& params, const DribbleMdpSettings& settings,
                           std::vector<rl::Net> nets)
    : mdp_(params, settings), policy_(&mdp_, std::move(nets)) {}

DribbleState DribbleSkill::ToMdpState(const sim::WorldState& world, int player,
                                      double direction_rad) const {
  const sim::Player& pl = world.players[player];
  const Frame frame{pl.pos, direction_rad};
  DribbleState s;
  s.player = frame.Player(pl);
  s.ball = frame.Ball(world.ball);
  s.target = {mdp_.settings().target_distance, 0.0};
  s.terminal = mdp_.ClassifyWorld(s.ball, s.player, s.target);
  return s;
}

sim::Command DribbleSkill::Command(const sim::WorldState& world, int player, double direction_rad) {
  return policy_.Act(ToMdpState(world, player, direction_rad));
}

double DribbleSkill::Value(const sim::WorldState& world, int player, double direction_rad) {
  return policy_.Value(ToMdpState(world, player, direction_rad));
}

}  // namespace stormer::skills
