// Skill net files: where a move's trained value nets live and how they are checked before use.
//
// A skill's nets for a task (e.g. "kick-2.5", "intercept") trained under a parameter preset are
// the file <nets_dir>/<task>-<preset label>.net (nets_dir defaults to DataDir()/nets; the label is
// the preset name, or a conf file's stem). A file is used only if it was trained under the same
// physics (its params_hash equals ParamsHash of the preset), holds nets of that task (its "task"
// metadata, required) learned by a skill trainer (its "trainer" metadata: rtdp or fvi) with the
// MDP's feature names, and its nets fit the MDP; anything else (a tactic or PPQ net, a bare
// librl net file) is an error naming the file.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "librl/lookahead.h"
#include "librl/mdp.h"
#include "librl/net.h"
#include "librl/net_file.h"
#include "libsim/params.h"
#include "skills/common/move_mdp.h"

namespace stormer::skills {

/// An unusable net file or bad skill settings; what() is one line and names the file where
/// there is one.
class SkillError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The preset's label: the name itself, or for a conf path ("x/old.conf") its stem ("old").
std::string PresetLabel(const std::string& preset);

/// "<task>-<preset label>.net".
std::string SkillNetName(const std::string& task, const std::string& preset);

/// <nets_dir>/<task>-<preset label>.net, nets_dir "" = DataDir()/nets.
std::string SkillNetPath(const std::string& nets_dir, const std::string& task,
                         const std::string& preset);

/// Loads a net file and checks it against the physics and the task (see the file comment).
rl::NetFile LoadSkillNetFile(const std::string& path, const sim::Params& params,
                             const std::string& task);

/// Checks that the nets of `file` (loaded from `path`) have the MDP's feature names and fit it
/// (rl::CheckValueNets); throws SkillError naming the file.
template <MoveMdp M>
void CheckSkillNets(const rl::NetFile& file, const M& mdp, const std::string& path) {
  if (file.feature_names != mdp.FeatureNames()) {
    std::string names;
    for (const std::string& n : file.feature_names) names += (names.empty() ? "" : ",") + n;
    throw SkillError(path + ": feature names [" + names + "] differ from the MDP's");
  }
  try {
    rl::CheckValueNets(mdp, file.nets);
  } catch (const std::invalid_argument& e) {
    throw SkillError(path + ": " + e.what());
  }
}

}  // namespace stormer::skills
