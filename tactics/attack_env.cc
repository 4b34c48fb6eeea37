// The attack environment (attack_env.h).
#include "tactics/attack_env.h"

#include "skills/common/skill_nets.h"

namespace stormer::tactics {

AttackEnv MakeAttackEnv(const AttackSettings& settings, const sim::Params& params,
                        const std::string& preset, const std::string& nets_dir) {
  ValidateAttackSettings(settings);
  AttackEnv env;
  env.task = {AttackTaskName(settings), settings.num_attackers, settings.num_defenders};
  for (const AttackTask& t : AttackTasks()) {
    if (t.num_attackers == settings.num_attackers && t.num_defenders == settings.num_defenders) {
      env.task = t;
    }
  }
  env.params = params;
  env.preset = preset;
  env.nets_dir = nets_dir;
  env.settings = settings;
  env.moves = MoveSet(settings.num_attackers);
  env.skill_nets = AttackSkillNets::Load(params, preset, nets_dir);
  return env;
}

AttackEnv MakeAttackEnv(const std::string& task, const std::string& preset,
                        const std::string& nets_dir) {
  const AttackTask& t = FindAttackTask(task);
  return MakeAttackEnv(t.Settings(), sim::LoadPreset(preset), preset, nets_dir);
}

namespace {
std::string NetsDir(const std::string& dir) { return dir.empty() ? sim::DataDir() + "/nets" : dir; }
}  // namespace

std::string ShippedAttackNetPath(const std::string& dir, const std::string& task,
                                 const std::string& learner, const std::string& preset) {
  return NetsDir(dir) + "/tactic-" + task + "-" + learner + "-" + skills::PresetLabel(preset) +
         ".net";
}

std::string ShippedPpqNetPath(const std::string& dir, const std::string& task,
                              const std::string& preset) {
  return NetsDir(dir) + "/ppq-" + task + "-" + skills::PresetLabel(preset) + ".net";
}

}  // namespace stormer::tactics
