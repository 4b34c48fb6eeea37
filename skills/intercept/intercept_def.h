// The intercept's entry in the skill table (skills/common/skill_def.h): task "intercept", no
// variants; the learned policy (value nets + lookahead) against the analytic intercept.
#pragma once

#include <string>

#include "skills/common/skill_def.h"
#include "skills/intercept/intercept_mdp.h"

namespace stormer::skills {

/// The intercept's skill-table entry.
const SkillDef& InterceptSkillDef();

/// Every InterceptMdpSettings field as "name=value" text (checkpoints and net files).
std::string DescribeInterceptMdpSettings(const InterceptMdpSettings& m);

}  // namespace stormer::skills
