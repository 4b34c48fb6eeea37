// The go-to-position move's skill-table entry; see go_to_position_def.h.
#include "skills/go_to_position/go_to_position_def.h"

#include <memory>

#include "librl/text.h"
#include "skills/go_to_position/go_to_position_baseline.h"

namespace stormer::skills {
namespace {

SkillDef MakeDef() {
  MoveSkillSpec<GoToPositionMdp> spec;
  spec.name = "go-to-position";
  spec.summary = "run to a target point around a static opponent (METHODS.md 1.4)";
  spec.make_mdp = [](const sim::Params& params, const std::string&) {
    return GoToPositionMdp(params);
  };
  spec.make_baseline =
      [](const GoToPositionMdp* mdp) -> std::unique_ptr<MovePolicy<GoToPositionState>> {
    return std::make_unique<GoToPositionBaselinePolicy>(mdp);
  };
  spec.describe_mdp = [](const GoToPositionMdp& mdp) {
    return DescribeGoToPositionMdpSettings(mdp.settings());
  };
  spec.defaults.trainer = "rtdp";
  spec.defaults.learning_rate = 0.05;
  spec.defaults.hidden = "32,32";
  spec.defaults.trials_per_cycle = 300;
  spec.defaults.cycles = 80;
  spec.train_target = 0.99;
  return MakeMoveSkillDef(spec);
}

}  // namespace

const SkillDef& GoToPositionSkillDef() {
  static const SkillDef def = MakeDef();
  return def;
}

std::string DescribeGoToPositionMdpSettings(const GoToPositionMdpSettings& m) {
  return "tolerance=" + rl::ExactText(m.tolerance) +
         " collision_distance=" + rl::ExactText(m.collision_distance) +
         " step_cost=" + rl::ExactText(m.step_cost) + " max_steps=" + std::to_string(m.max_steps) +
         " target_clamp=" + rl::ExactText(m.target_clamp) +
         " obstacle_corridor=" + rl::ExactText(m.obstacle_corridor) +
         " start_max_distance=" + rl::ExactText(m.start_max_distance) +
         " start_speed_max=" + rl::ExactText(m.start_speed_max) +
         " obstacle_probability=" + rl::ExactText(m.obstacle_probability) +
         " obstacle_min_fraction=" + rl::ExactText(m.obstacle_min_fraction) +
         " obstacle_max_fraction=" + rl::ExactText(m.obstacle_max_fraction) +
         " obstacle_max_offset=" + rl::ExactText(m.obstacle_max_offset) +
         " obstacle_min_distance=" + rl::ExactText(m.obstacle_min_distance) +
         " failure_risk=" + std::string(m.failure_risk ? "1" : "0") +
         " risk_margin=" + rl::ExactText(m.risk_margin);
}

}  // namespace stormer::skills
