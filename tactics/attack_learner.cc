// The table of attack learners (attack_learner.h).
#include "tactics/attack_learner.h"

#include <stdexcept>

#include "libio/files.h"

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

}  // namespace stormer::tactics
