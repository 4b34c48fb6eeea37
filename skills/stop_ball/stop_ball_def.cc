// The stop-ball move's skill-table entry; see stop_ball_def.h. Variants: "0.1" (task
// "stop-ball", the strict residual speed the benchmark uses) and "0.5" (task "stop-ball-0.5").
#include "skills/stop_ball/stop_ball_def.h"

#include <memory>

#include "librl/text.h"
#include "skills/stop_ball/stop_ball_baseline.h"

namespace stormer::skills {
namespace {

StopBallMdpSettings VariantSettings(const std::string& variant) {
  StopBallMdpSettings m;
  m.max_residual_speed = variant == "0.5" ? 0.5 : 0.1;
  return m;
}

SkillDef MakeDef() {
  MoveSkillSpec<StopBallMdp> spec;
  spec.name = "stop-ball";
  spec.summary = "stop a fast ball inside the kickable area (METHODS.md 1.6)";
  spec.variants = {"0.1", "0.5"};
  spec.bench_variants = {"0.1", "0.5"};
  spec.task = [](const std::string& v) {
    return v == "0.5" ? std::string("stop-ball-0.5") : std::string("stop-ball");
  };
  spec.make_mdp = [](const sim::Params& params, const std::string& variant) {
    return StopBallMdp(params, VariantSettings(variant));
  };
  spec.make_baseline = [](const StopBallMdp* mdp) -> std::unique_ptr<MovePolicy<StopBallState>> {
    return std::make_unique<BaselineStopBallPolicy>(mdp);
  };
  spec.describe_mdp = [](const StopBallMdp& mdp) {
    return DescribeStopBallMdpSettings(mdp.settings());
  };
  spec.defaults.trainer = "rtdp";
  spec.defaults.variant = "0.1";
  spec.defaults.learning_rate = 0.3;
  spec.defaults.hidden = "30";
  spec.defaults.trials_per_cycle = 1000;
  spec.defaults.cycles = 20;
  spec.train_target = 0.95;
  SkillDef def = MakeMoveSkillDef(spec);
  def.parse_variant = [](const std::string& text) {
    if (text == "0.1" || text == "0.10" || text == "stop-ball") return std::string("0.1");
    if (text == "0.5" || text == "0.50" || text == "stop-ball-0.5") return std::string("0.5");
    return std::string();
  };
  return def;
}

}  // namespace

const SkillDef& StopBallSkillDef() {
  static const SkillDef def = MakeDef();
  return def;
}

std::string DescribeStopBallMdpSettings(const StopBallMdpSettings& m) {
  return "max_residual_speed=" + rl::ExactText(m.max_residual_speed) +
         " safety_margin=" + rl::ExactText(m.safety_margin) +
         " step_cost=" + rl::ExactText(m.step_cost) + " max_steps=" + std::to_string(m.max_steps) +
         " start_rel_dist_min=" + rl::ExactText(m.start_rel_dist_min) +
         " start_rel_dist_max=" + rl::ExactText(m.start_rel_dist_max) +
         " start_speed_min=" + rl::ExactText(m.start_speed_min) +
         " start_speed_max=" + rl::ExactText(m.start_speed_max) +
         " exact_actions=" + std::string(m.exact_actions ? "1" : "0") +
         " settle_depth=" + rl::ExactText(m.settle_depth) +
         " settle_speed=" + rl::ExactText(m.settle_speed) +
         " price_noise=" + std::string(m.price_noise ? "1" : "0") +
         " miss_cost=" + rl::ExactText(m.miss_cost);
}

}  // namespace stormer::skills
