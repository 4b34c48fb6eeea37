// The dribble move's entry in the skill table (skills/common/skill_def.h): the learned policy
// (value nets + lookahead) against the move's hand-coded baseline.
#pragma once

#include <string>

#include "skills/common/skill_def.h"
#include "skills/dribble/dribble_mdp.h"

namespace stormer::skills {

/// The dribble move's skill-table entry.
const SkillDef& DribbleSkillDef();

/// Every DribbleMdpSettings field as "name=value" text (checkpoints and net files).
std::string DescribeDribbleMdpSettings(const DribbleMdpSettings& m);

}  // namespace stormer::skills
