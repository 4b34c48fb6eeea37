// The kick skill; see kick_skill.h.
#include "skills/kick/kick_skill.h"

#include <stdexcept>

#include "skills/kick/kick_bench.h"
#include "skills/kick/kick_policy.h"
#include "skills/kick/kick_trainer.h"

namespace stormer::skills {

KickSkill KickSkill::Load(const sim::Params& params, const std::string& preset_label,
                          const std::string& nets_dir) {
  std::array<std::vector<rl::Net>, kNumKickSpeedClasses> nets;
  std::array<KickEncoding, kNumKickSpeedClasses> encodings{};
  for (int c = 0; c < kNumKickSpeedClasses; ++c) {
    encodings[c] = KickEncoding::kK5;
    if (!KickClassFeasible(params, c)) continue;
    nets[c] = LoadKickNets(KickNetPath(nets_dir, c, preset_label), params, c, &encodings[c]);
  }
  return KickSkill(params, std::move(nets), encodings);
}

KickSkill::KickSkill(const sim::Params& params,
                     std::array<std::vector<rl::Net>, kNumKickSpeedClasses> nets,
                     std::array<KickEncoding, kNumKickSpeedClasses> encodings)
    : params_(params), nets_(std::move(nets)), encodings_(encodings) {}

KickState KickSkill::ToTargetFrame(const sim::WorldState& world, int player,
                                   double direction_rad) const {
  const sim::Player& pl = world.players[player];
  KickState s;
  s.player = pl;
  s.player.pos = {0.0, 0.0};
  s.player.vel = pl.vel.Rotated(-direction_rad);
  s.player.body = sim::NormalizeAngle(pl.body - direction_rad);
  s.player.body_pending = s.player.body;
  s.ball.pos = (world.ball.pos - pl.pos).Rotated(-direction_rad);
  s.ball.vel = world.ball.vel.Rotated(-direction_rad);
  s.ball.accel = {};
  return s;
}

sim::Command KickSkill::Command(const sim::WorldState& world, int player, double direction_rad,
                                double speed) const {
  const int c = KickSpeedClass(speed);
  if (nets_[c].empty()) {
    throw std::invalid_argument("KickSkill: no net for " + KickTaskName(c));
  }
  KickMdpSettings settings;
  settings.target_speed = speed;
  settings.encoding = encodings_[c];
  const KickMdp mdp(params_, settings);
  LearnedKickPolicy policy(&mdp, nets_[c]);
  return policy.Act(ToTargetFrame(world, player, direction_rad));
}

}  // namespace stormer::skills
