// Skill net files; see skill_nets.h.
#include "skills/common/skill_nets.h"

#include <string_view>

#include "librl/text.h"

namespace stormer::skills {
namespace {

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

std::string PresetLabel(const std::string& preset) {
  if (preset.find('/') == std::string::npos && !EndsWith(preset, ".conf")) return preset;
  std::string stem = preset.substr(preset.find_last_of('/') + 1);  // npos + 1 == 0
  if (EndsWith(stem, ".conf")) stem.resize(stem.size() - 5);
  return stem.empty() ? "conf" : stem;
}

std::string SkillNetName(const std::string& task, const std::string& preset) {
  return task + "-" + PresetLabel(preset) + ".net";
}

std::string SkillNetPath(const std::string& nets_dir, const std::string& task,
                         const std::string& preset) {
  const std::string dir = nets_dir.empty() ? sim::DataDir() + "/nets" : nets_dir;
  return dir + "/" + SkillNetName(task, preset);
}

rl::NetFile LoadSkillNetFile(const std::string& path, const sim::Params& params,
                             const std::string& task) {
  rl::NetFile file = rl::LoadNetFile(path);
  const uint64_t hash = sim::ParamsHash(params);
  if (file.params_hash != hash) {
    throw SkillError(path + ": trained under other physics (params hash " +
                     rl::HexText(file.params_hash) + ", preset '" + file.Metadata("preset", "?") +
                     "'); this preset's hash is " + rl::HexText(hash));
  }
  const std::string stored = file.Metadata("task");
  if (stored.empty()) {
    throw SkillError(path + ": not a skill net file (no task in its metadata), expected " + task);
  }
  if (stored != task) {
    throw SkillError(path + ": holds a " + io::Clip(stored) + " net, expected " + task);
  }
  const std::string trainer = file.Metadata("trainer");
  if (trainer != "rtdp" && trainer != "fvi") {
    throw SkillError(path + ": a " + task + " net of no known trainer ('" + io::Clip(trainer) +
                     "'; skill nets are learned by rtdp or fvi)");
  }
  return file;
}

}  // namespace stormer::skills
