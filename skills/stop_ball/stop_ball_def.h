// The stop-ball move's entry in the skill table (skills/common/skill_def.h): the learned policy
// (value nets + lookahead) against the move's hand-coded baseline.
#pragma once

#include <string>

#include "skills/common/skill_def.h"
#include "skills/stop_ball/stop_ball_mdp.h"

namespace stormer::skills {

/// The stop-ball move's skill-table entry.
const SkillDef& StopBallSkillDef();

/// Every StopBallMdpSettings field as "name=value" text (checkpoints and net files).
std::string DescribeStopBallMdpSettings(const StopBallMdpSettings& m);

}  // namespace stormer::skills
