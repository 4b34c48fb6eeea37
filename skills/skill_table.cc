// The skill table; see skill_table.h.
#include "skills/skill_table.h"

#include "skills/dribble/dribble_def.h"
#include "skills/go_to_position/go_to_position_def.h"
#include "skills/hold_ball/hold_ball_def.h"
#include "skills/intercept/intercept_def.h"
#include "skills/kick/kick_def.h"
#include "skills/stop_ball/stop_ball_def.h"

namespace stormer::skills {

const std::vector<const SkillDef*>& AllSkills() {
  static const std::vector<const SkillDef*> table = {
      &KickSkillDef(),    &InterceptSkillDef(), &GoToPositionSkillDef(),
      &DribbleSkillDef(), &StopBallSkillDef(),  &HoldBallSkillDef(),
  };
  return table;
}

const SkillDef* FindSkill(const std::string& name) {
  for (const SkillDef* def : AllSkills()) {
    if (def->name == name) return def;
  }
  return nullptr;
}

std::vector<std::string> SkillNames() {
  std::vector<std::string> names;
  for (const SkillDef* def : AllSkills()) names.push_back(def->name);
  return names;
}

}  // namespace stormer::skills
