// The dribble move's skill-table entry; see dribble_def.h. Training learns on a curriculum of
// start states (target distance U[1.5, 8] m instead of the fixed 8 m) after a warm start from the
// kick-ahead-and-follow baseline's Monte-Carlo cost-to-go; evaluation and benchmarks use the
// METHODS.md 1.5 sampler (8 m).
#include "skills/dribble/dribble_def.h"

#include <memory>

#include "librl/text.h"
#include "skills/dribble/dribble_baseline.h"

namespace stormer::skills {
namespace {

SkillDef MakeDef() {
  MoveSkillSpec<DribbleMdp> spec;
  spec.name = "dribble";
  spec.summary = "carry the ball to a point 8 m away (METHODS.md 1.5)";
  spec.make_mdp = [](const sim::Params& params, const std::string&) {
    return DribbleMdp(params, DribbleMdpSettings{});
  };
  spec.make_train_mdp = [](const sim::Params& params, const std::string&) {
    DribbleMdpSettings curriculum;
    curriculum.start_target_min = 1.5;
    return DribbleMdp(params, curriculum);
  };
  spec.make_baseline = [](const DribbleMdp* mdp) -> std::unique_ptr<MovePolicy<DribbleState>> {
    return std::make_unique<BaselineDribblePolicy>(mdp);
  };
  spec.describe_mdp = [](const DribbleMdp& mdp) {
    return DescribeDribbleMdpSettings(mdp.settings());
  };
  spec.defaults.trainer = "rtdp";
  spec.defaults.learning_rate = 0.3;
  spec.defaults.hidden = "20";
  spec.defaults.trials_per_cycle = 500;
  spec.defaults.cycles = 16;
  spec.defaults.keep_best = true;
  spec.defaults.warm_start_episodes = 1000;
  spec.defaults.warm_start_epochs = 200;
  spec.train_target = 0.90;
  return MakeMoveSkillDef(spec);
}

}  // namespace

const SkillDef& DribbleSkillDef() {
  static const SkillDef def = MakeDef();
  return def;
}

std::string DescribeDribbleMdpSettings(const DribbleMdpSettings& m) {
  return "target_distance=" + rl::ExactText(m.target_distance) +
         " target_tolerance=" + rl::ExactText(m.target_tolerance) +
         " lost_distance=" + rl::ExactText(m.lost_distance) +
         " step_cost=" + rl::ExactText(m.step_cost) + " max_steps=" + std::to_string(m.max_steps) +
         " start_speed_max=" + rl::ExactText(m.start_speed_max) +
         " start_body_max_deg=" + rl::ExactText(m.start_body_max_deg) +
         " start_rel_dist_min=" + rl::ExactText(m.start_rel_dist_min) +
         " start_rel_dist_max=" + rl::ExactText(m.start_rel_dist_max) +
         " start_target_min=" + rl::ExactText(m.start_target_min) +
         " start_broad=" + std::string(m.start_broad ? "1" : "0") +
         " start_broad_ball=" + rl::ExactText(m.start_broad_ball);
}

}  // namespace stormer::skills
