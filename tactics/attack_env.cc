// The attack environment (attack_env.h).
#include "tactics/attack_env.h"

#include "libio/files.h"
#include "librl/text.h"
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

void CheckAttackNetFile(const rl::NetFile& f, const std::string& path, const AttackEnv& env,
                        const std::string& kind) {
  auto fail = [&](const std::string& what) { throw rl::FileError(path, what); };
  if (f.Metadata("kind") != kind) {
    fail("not a " + kind + " net file (kind '" + io::Clip(f.Metadata("kind")) + "')");
  }
  const std::string task = AttackTaskName(env.settings);
  if (f.Metadata("task") != task) {
    fail("nets of task '" + io::Clip(f.Metadata("task")) + "', this is " + task);
  }
  if (f.params_hash != sim::ParamsHash(env.params)) {
    fail("trained under other physics (params hash " + rl::HexText(f.params_hash) + ", this is " +
         rl::HexText(sim::ParamsHash(env.params)) + ")");
  }
  if (f.Metadata("attack_settings") != DescribeAttackSettings(env.settings)) {
    fail("trained on another attack task: " + io::Clip(f.Metadata("attack_settings")));
  }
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
