// The table of attack learners (attack_learner.h).
#include "tactics/attack_learner.h"

#include <stdexcept>

#include "libio/files.h"
#include "librl/net_file.h"

namespace stormer::tactics {

// One function per learner file (tactics/learner_<name>.cc).
AttackLearnerDef IqlLearnerDef();
AttackLearnerDef OptimisticLearnerDef();
AttackLearnerDef NfqLearnerDef();
AttackLearnerDef LambdaLearnerDef();
AttackLearnerDef RolloutLearnerDef();

const std::vector<AttackLearnerDef>& AttackLearners() {
  static const std::vector<AttackLearnerDef> learners = {
      IqlLearnerDef(),    OptimisticLearnerDef(), NfqLearnerDef(),
      LambdaLearnerDef(), RolloutLearnerDef(),
  };
  return learners;
}

std::string AttackLearnerNames() {
  std::string names;
  for (const AttackLearnerDef& d : AttackLearners()) names += (names.empty() ? "" : ", ") + d.name;
  return names;
}

const AttackLearnerDef& FindAttackLearner(const std::string& name) {
  for (const AttackLearnerDef& d : AttackLearners()) {
    if (d.name == name) return d;
  }
  throw std::invalid_argument("learner '" + io::Clip(name) + "': one of " + AttackLearnerNames());
}

void LearnerKnobs::Set(const std::string& key, const std::string& text) {
  for (auto& [k, v] : values) {
    if (k == key) {
      v = text;
      return;
    }
  }
  values.emplace_back(key, text);
}

std::unique_ptr<AttackPolicy> LearnedNets::Policy(int i) const {
  return std::make_unique<QPolicy>(&q.agents.at(static_cast<size_t>(i)), 0.0, tolerance);
}

LearnedNets LoadLearnedNets(const std::string& path, const AttackEnv& env,
                            const rl::QFeatureMap* map, const std::string& learner) {
  rl::NetFile file = rl::LoadNetFile(path);
  const std::string name = learner.empty() ? file.Metadata("learner") : learner;
  const AttackLearnerDef* def = nullptr;
  try {
    def = &FindAttackLearner(name);
  } catch (const std::invalid_argument& e) {
    throw rl::FileError(path, std::string("nets of ") + e.what());
  }
  LearnedNets out;
  out.learner = name;
  out.q = AttackNetsOf(std::move(file), path, env, map, name);
  try {
    out.progress_rate =
        rl::ParseSettingNumber<double>(out.q.file.Metadata("progress_rate", "-1"), -1.0, 1.0);
    // The learner's policy with the knobs it was trained with (its tie-break).
    LearnerKnobs knobs;
    for (const rl::Setting<LearnerKnobs>& k : def->knobs) {
      const std::string v = out.q.file.Metadata(k.key);
      if (!v.empty()) k.set(&knobs, v);
    }
    out.tolerance = def->tolerance(knobs);
  } catch (const rl::SettingError& err) {
    throw rl::FileError(path, std::string("metadata: ") + err.what());
  }
  return out;
}

}  // namespace stormer::tactics
