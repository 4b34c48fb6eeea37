// The intercept's skill-table entry; see intercept_def.h.
#include "skills/intercept/intercept_def.h"

#include <memory>

#include "librl/text.h"
#include "skills/intercept/intercept_baseline.h"

namespace stormer::skills {
namespace {

SkillDef MakeDef() {
  MoveSkillSpec<InterceptMdp> spec;
  spec.name = "intercept";
  spec.summary = "run to a rolling ball until it is safely kickable (METHODS.md 1.3)";
  spec.make_mdp = [](const sim::Params& params, const std::string&) {
    return InterceptMdp(params);
  };
  spec.make_baseline = [](const InterceptMdp* mdp) -> std::unique_ptr<MovePolicy<InterceptState>> {
    return std::make_unique<InterceptBaselinePolicy>(mdp);
  };
  spec.describe_mdp = [](const InterceptMdp& mdp) {
    return DescribeInterceptMdpSettings(mdp.settings());
  };
  spec.defaults.trainer = "rtdp";
  spec.defaults.learning_rate = 0.1;
  spec.defaults.hidden = "20";
  spec.defaults.trials_per_cycle = 200;
  spec.defaults.cycles = 10;
  spec.train_target = 0.99;
  return MakeMoveSkillDef(spec);
}

}  // namespace

const SkillDef& InterceptSkillDef() {
  static const SkillDef def = MakeDef();
  return def;
}

std::string DescribeInterceptMdpSettings(const InterceptMdpSettings& m) {
  return "success_margin=" + rl::ExactText(m.success_margin) +
         " lost_distance=" + rl::ExactText(m.lost_distance) +
         " pitch_half_length=" + rl::ExactText(m.pitch_half_length) +
         " pitch_half_width=" + rl::ExactText(m.pitch_half_width) +
         " step_cost=" + rl::ExactText(m.step_cost) + " max_steps=" + std::to_string(m.max_steps) +
         " v_range=" + rl::ExactText(m.v_range) +
         " start_half_side=" + rl::ExactText(m.start_half_side) +
         " start_min_distance=" + rl::ExactText(m.start_min_distance) +
         " start_speed_max=" + rl::ExactText(m.start_speed_max) +
         " start_align_speed=" + rl::ExactText(m.start_align_speed) +
         " start_align_deg=" + rl::ExactText(m.start_align_deg) +
         " easy_probability=" + rl::ExactText(m.easy_probability) +
         " analytic_bound=" + std::string(m.analytic_bound ? "1" : "0") +
         " bound_aim_fraction=" + rl::ExactText(m.bound_aim_fraction) +
         " bound_max_cycles=" + std::to_string(m.bound_max_cycles) +
         " fractional_bound=" + std::string(m.fractional_bound ? "1" : "0") +
         " controller_shortcut=" + std::string(m.controller_shortcut ? "1" : "0");
}

}  // namespace stormer::skills
