// The intercept skill; see intercept_skill.h.
#include "skills/intercept/intercept_skill.h"

#include <utility>

namespace stormer::skills {

InterceptSkill::InterceptSkill(const sim::Params& params, std::vector<rl::Net> nets,
                               const InterceptMdpSettings& settings)
    : mdp_(params, settings), policy_(&mdp_, std::move(nets)) {}

Frame InterceptSkill::FrameOf(const sim::WorldState& world, int player) {
  const sim::Vec2 v = world.ball.vel;
  const sim::Vec2 away = world.ball.pos - world.players[player].pos;
  Frame f;
  f.origin = world.ball.pos;
  f.angle = v.R2() > 0.0 ? v.Th() : (-away).Th();
  return f;
}

InterceptState InterceptSkill::ToMdpState(const sim::WorldState& world, int player) const {
  const Frame f = FrameOf(world, player);
  InterceptState s;
  s.ball = f.Ball(world.ball);
  s.player = f.Player(world.players[player]);
  s.t = 0;
  return s;
}

sim::Command InterceptSkill::Command(const sim::WorldState& world, int player) {
  return policy_.Act(ToMdpState(world, player));
}

double InterceptSkill::Value(const sim::WorldState& world, int player) {
  return policy_.Value(ToMdpState(world, player));
}

}  // namespace stormer::skills
