// The optimistic learner (attack_learner.h): iql with asymmetric step sizes (lr when the target
// lowers Q, lr_up when it raises it) and the coordination tie-break (keep the previous move when
// its Q is within `tolerance` of the least): the softened Lauer-Riedmiller rule (METHODS.md §5).
#include <memory>

#include "tactics/attack_learner.h"

namespace stormer::tactics {

std::unique_ptr<AttackLearner> MakeOnlineLearner(double lr_down, double lr_up);  // learner_iql.cc

namespace {

struct OptimisticKnobs {
  double lr = 0.3;           // step when the target lowers Q
  double lr_up = 0.06;       // step when the target raises Q
  double tolerance = 0.005;  // coordination tie-break
};

rl::SettingsTable<OptimisticKnobs> OptimisticTable() {
  using K = OptimisticKnobs;
  rl::SettingsTable<K> t;
  t.push_back(rl::NumberSetting<K, double>("lr", "--lr", "iql, optimistic, lambda: online step",
                                           rl::kSettingAll, &K::lr, 0.0, 10.0));
  t.push_back(rl::NumberSetting<K, double>("lr_up", "--lr-up",
                                           "optimistic: step when the target raises Q",
                                           rl::kSettingAll, &K::lr_up, 0.0, 10.0));
  t.push_back(rl::NumberSetting<K, double>("tolerance", "--tolerance",
                                           "optimistic: keep the previous move within this of min",
                                           rl::kSettingAll, &K::tolerance, 0.0, 1.0));
  return t;
}

}  // namespace

AttackLearnerDef OptimisticLearnerDef() {
  AttackLearnerDef d;
  d.name = "optimistic";
  d.summary =
      "iql with step lr when the target lowers Q and lr_up when it raises it, and the "
      "coordination tie-break (tolerance)";
  const rl::SettingsTable<OptimisticKnobs> typed = OptimisticTable();
  d.knobs = KnobTable(typed, OptimisticKnobs{});
  d.tolerance = [typed](const LearnerKnobs& knobs) {
    return ParseKnobs(typed, OptimisticKnobs{}, knobs).tolerance;
  };
  d.make = [typed](const LearnerKnobs& knobs, const LearnerContext&) {
    const OptimisticKnobs k = ParseKnobs(typed, OptimisticKnobs{}, knobs);
    return MakeOnlineLearner(k.lr, k.lr_up);
  };
  return d;
}

}  // namespace stormer::tactics
