// The attack environment every tactical run shares (METHODS.md §3): the task's table entry and
// settings, the physics, the moves, the skills' nets (read once, shared read-only by the threads,
// each of which makes its own runtime skills from them), where the task's shipped tactic nets are
// and the paper's figures. Trainers, PPQ, the policies, the evaluation and the benchmark all
// take it.
#pragma once

#include <memory>
#include <string>

#include "librl/net_file.h"
#include "libsim/params.h"
#include "tactics/attack_task.h"
#include "tactics/moves.h"

namespace stormer::tactics {

struct AttackEnv {
  AttackTask task;
  sim::Params params;
  std::string preset = "v19";  // the skills' nets are <skill>-<preset label>.net
  std::string nets_dir;        // the skills' nets ("" = DataDir()/nets)
  AttackSettings settings;
  MoveRules rules;
  MoveSet moves;
  std::shared_ptr<const AttackSkillNets> skill_nets;
  /// The defenders' policy: the task's (kChase) unless a robustness row sets another; not part
  /// of the settings that net files record.
  DefenderStyle defenders = DefenderStyle::kChase;

  int num_attackers() const { return settings.num_attackers; }
  /// What the moves read.
  MoveContext move_context() const { return {&params, &rules, &moves, settings.num_attackers}; }
  /// A thread's own runtime skills on the shared nets.
  std::unique_ptr<AttackSkills> MakeSkills() const {
    return AttackSkills::Make(params, *skill_nets);
  }
};

/// The environment of task `task` (a name of the task table) on a preset, with the skills' nets
/// of `nets_dir` ("" = DataDir()/nets) loaded; throws std::invalid_argument for an unknown task,
/// skills::SkillError / rl::FileError naming a skill net file.
AttackEnv MakeAttackEnv(const std::string& task, const std::string& preset,
                        const std::string& nets_dir);
/// The same for a task's settings given in full (e.g. tests on other start states).
AttackEnv MakeAttackEnv(const AttackSettings& settings, const sim::Params& params,
                        const std::string& preset = "v19", const std::string& nets_dir = "");

/// Checks that a net file read from `path` is of `kind` ("tactic", "ppq": its "kind" metadata),
/// for this environment's task, physics (params hash) and attack settings; throws rl::FileError
/// naming the file and what differs.
void CheckAttackNetFile(const rl::NetFile& file, const std::string& path, const AttackEnv& env,
                        const std::string& kind);

/// "tactic-<task>-<learner>-<preset label>.net" in dir ("" = DataDir()/nets): the shipped nets of a
/// learner that the benchmark plays.
std::string ShippedAttackNetPath(const std::string& dir, const std::string& task,
                                 const std::string& learner, const std::string& preset);
/// "ppq-<task>-<preset label>.net" in dir ("" = DataDir()/nets): the shipped PPQ success nets.
std::string ShippedPpqNetPath(const std::string& dir, const std::string& task,
                              const std::string& preset);

}  // namespace stormer::tactics
