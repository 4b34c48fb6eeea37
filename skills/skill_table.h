// The table of skills the apps dispatch on: `train-skill --skill NAME`, `benchmark --skill NAME`
// and `benchmark --train NAME` find the move's SkillDef here. Adding a move = its folder plus one
// line in skill_table.cc.
#pragma once

#include <string>
#include <vector>

#include "skills/common/skill_def.h"

namespace stormer::skills {

/// Every skill, in benchmark order.
const std::vector<const SkillDef*>& AllSkills();

/// The skill named `name`, or nullptr.
const SkillDef* FindSkill(const std::string& name);

/// The names of all skills, in table order.
std::vector<std::string> SkillNames();

}  // namespace stormer::skills
