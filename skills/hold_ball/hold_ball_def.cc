// The hold-ball move's skill-table entry; see hold_ball_def.h.
#include "skills/hold_ball/hold_ball_def.h"

#include <memory>

#include "librl/text.h"
#include "skills/hold_ball/hold_ball_baseline.h"

namespace stormer::skills {
namespace {

std::string DescribeChaserSettings(const ChaserSettings& c) {
  return "turn_threshold_deg=" + rl::ExactText(c.turn_threshold_deg) +
         " dash_power=" + rl::ExactText(c.dash_power) + " horizon=" + std::to_string(c.horizon);
}

SkillDef MakeDef() {
  MoveSkillSpec<HoldBallMdp> spec;
  spec.name = "hold-ball";
  spec.summary = "keep the ball for 30 cycles against a chasing opponent (METHODS.md 1.7)";
  spec.make_mdp = [](const sim::Params& params, const std::string&) {
    return HoldBallMdp(params, HoldBallMdpSettings{});
  };
  spec.make_baseline = [](const HoldBallMdp* mdp) -> std::unique_ptr<MovePolicy<HoldBallState>> {
    return std::make_unique<BaselineHoldBallPolicy>(mdp);
  };
  spec.describe_mdp = [](const HoldBallMdp& mdp) {
    return DescribeHoldBallMdpSettings(mdp.settings());
  };
  spec.defaults.trainer = "rtdp";
  spec.defaults.learning_rate = 0.1;
  spec.defaults.hidden = "30";
  spec.defaults.trials_per_cycle = 200;
  spec.defaults.cycles = 10;
  spec.defaults.keep_best = true;
  spec.train_target = 0.90;
  return MakeMoveSkillDef(spec);
}

}  // namespace

const SkillDef& HoldBallSkillDef() {
  static const SkillDef def = MakeDef();
  return def;
}

std::string DescribeHoldBallMdpSettings(const HoldBallMdpSettings& m) {
  return "max_steps=" + std::to_string(m.max_steps) + " step_cost=" + rl::ExactText(m.step_cost) +
         " dashes=" + std::string(m.dashes ? "1" : "0") +
         " exact_actions=" + std::string(m.exact_actions ? "1" : "0") +
         " start_rel_dist_min=" + rl::ExactText(m.start_rel_dist_min) +
         " start_rel_dist_max=" + rl::ExactText(m.start_rel_dist_max) +
         " start_opp_dist_min=" + rl::ExactText(m.start_opp_dist_min) +
         " start_opp_dist_max=" + rl::ExactText(m.start_opp_dist_max) +
         " start_opp_clearance=" + rl::ExactText(m.start_opp_clearance) +
         " failure_risk=" + std::string(m.failure_risk ? "1" : "0") +
         " player_noise_risk=" + std::string(m.player_noise_risk ? "1" : "0") +
         " opponent_body=" + std::string(m.opponent_body ? "1" : "0") + " chaser=(" +
         DescribeChaserSettings(m.chaser) + ")";
}

}  // namespace stormer::skills
