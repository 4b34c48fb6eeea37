// The kick skill; see kick_skill.h.
#include "skills/kick/kick_skill.h"

#include <stdexcept>

#include "libsim/geometry.h"
#include "skills/common/frame.h"
#include "skills/common/skill_nets.h"
#include "skills/kick/kick_def.h"

namespace stormer::skills {

KickSkill::Class::Class(const sim::Params& params, KickEncoding encoding, std::vector<rl::Net> nets,
                        int c)
    : mdp(params, KickClassMdpSettings(c, encoding)), policy(&mdp, std::move(nets)) {}

KickSkill::Nets KickSkill::LoadNets(const sim::Params& params, const std::string& preset_label,
                                    const std::string& nets_dir) {
  Nets n;
  for (int c = 0; c < kNumKickSpeedClasses; ++c) {
    n.encodings[c] = KickEncoding::kK5;
    if (!KickClassFeasible(params, c)) continue;
    const std::string task = KickTaskName(c);
    const std::string path = SkillNetPath(nets_dir, task, preset_label);
    rl::NetFile file = LoadSkillNetFile(path, params, task);
    n.encodings[c] = KickNetEncoding(file, path);
    CheckSkillNets(file, KickMdp(params, KickClassMdpSettings(c, n.encodings[c])), path);
    n.nets[c] = std::move(file.nets);
  }
  return n;
}

KickSkill KickSkill::Load(const sim::Params& params, const std::string& preset_label,
                          const std::string& nets_dir) {
  Nets n = LoadNets(params, preset_label, nets_dir);
  return KickSkill(params, std::move(n.nets), n.encodings);
}

KickSkill::KickSkill(const sim::Params& params,
                     std::array<std::vector<rl::Net>, kNumKickSpeedClasses> nets,
                     std::array<KickEncoding, kNumKickSpeedClasses> encodings)
    : params_(params) {
  for (int c = 0; c < kNumKickSpeedClasses; ++c) {
    if (nets[c].empty()) continue;
    classes_[c] = std::make_unique<Class>(params_, encodings[c], std::move(nets[c]), c);
  }
}

KickState KickSkill::ToTargetFrame(const sim::WorldState& world, int player,
                                   double direction_rad) const {
  const sim::Player& pl = world.players[player];
  const Frame frame{pl.pos, direction_rad};
  KickState s;
  s.player = frame.Player(pl);
  s.player.pos = {0.0, 0.0};  // exactly (no -0 from the rotation)
  s.ball = frame.Ball(world.ball);
  return s;
}

KickSkill::Class& KickSkill::ClassFor(double speed) {
  const int c = KickSpeedClass(speed);
  if (!classes_[c]) throw std::invalid_argument("KickSkill: no net for " + KickTaskName(c));
  classes_[c]->mdp.set_target_speed(speed);
  return *classes_[c];
}

sim::Command KickSkill::Command(const sim::WorldState& world, int player, double direction_rad,
                                double speed) {
  Class& k = ClassFor(speed);
  return k.policy.Act(ToTargetFrame(world, player, direction_rad));
}

double KickSkill::Value(const sim::WorldState& world, int player, double direction_rad,
                        double speed) {
  Class& k = ClassFor(speed);
  const KickState s = ToTargetFrame(world, player, direction_rad);
  // A state taken from a world carries no transition verdict: the ball outside the ring is S-.
  const double r = k.mdp.RelativeDistance(s);
  if (r > k.mdp.settings().lost_rel_dist || r < k.mdp.settings().body_rel_dist) return 1.0;
  return k.policy.Value(s);
}

}  // namespace stormer::skills
