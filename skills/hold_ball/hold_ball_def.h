// The hold-ball move's entry in the skill table (skills/common/skill_def.h): the learned policy
// (value nets + lookahead) against the move's hand-coded baseline.
#pragma once

#include <string>

#include "skills/common/skill_def.h"
#include "skills/hold_ball/hold_ball_mdp.h"

namespace stormer::skills {

/// The hold-ball move's skill-table entry.
const SkillDef& HoldBallSkillDef();

/// Every HoldBallMdpSettings field as "name=value" text (checkpoints and net files).
std::string DescribeHoldBallMdpSettings(const HoldBallMdpSettings& m);

}  // namespace stormer::skills
