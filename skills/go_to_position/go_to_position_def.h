// The go-to-position move's entry in the skill table (skills/common/skill_def.h): task
// "go-to-position", no variants; the learned policy against the turn-then-dash baseline that
// steps around the obstacle.
#pragma once

#include <string>

#include "skills/common/skill_def.h"
#include "skills/go_to_position/go_to_position_mdp.h"

namespace stormer::skills {

/// The go-to-position move's skill-table entry.
const SkillDef& GoToPositionSkillDef();

/// Every GoToPositionMdpSettings field as "name=value" text (checkpoints and net files).
std::string DescribeGoToPositionMdpSettings(const GoToPositionMdpSettings& m);

}  // namespace stormer::skills
