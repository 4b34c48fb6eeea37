// The iql learner (attack_learner.h): online SMDP Q-learning, one gradient step of size lr per
// transition (METHODS.md §5), no coordination tie-break.
#include <memory>

#include "tactics/attack_learner.h"

namespace stormer::tactics {
namespace {

struct IqlKnobs {
  double lr = 0.3;  // step size
};

rl::SettingsTable<IqlKnobs> IqlTable() {
  rl::SettingsTable<IqlKnobs> t;
  t.push_back(rl::NumberSetting<IqlKnobs, double>("lr", "--lr",
                                                  "iql, optimistic, lambda: online step",
                                                  rl::kSettingAll, &IqlKnobs::lr, 0.0, 10.0));
  return t;
}

// Online updates with lr_down / lr_up (iql: equal; optimistic: its own).
class OnlineLearner : public AttackLearner {
 public:
  explicit OnlineLearner(rl::OnlineQSettings settings) : settings_(settings) {}
  void Learn(const std::vector<rl::SmdpTransition>& transitions, std::span<const sim::WorldState>,
             rl::QNets* nets) override {
    if (!evaluator_) evaluator_ = std::make_unique<rl::QEvaluator>(nets);
    for (const rl::SmdpTransition& t : transitions) {
      rl::OnlineQUpdate(settings_, t, nets, evaluator_.get());
    }
  }

 private:
  rl::OnlineQSettings settings_;
  std::unique_ptr<rl::QEvaluator> evaluator_;
};

}  // namespace

std::unique_ptr<AttackLearner> MakeOnlineLearner(double lr_down, double lr_up) {
  rl::OnlineQSettings s;
  s.lr_down = lr_down;
  s.lr_up = lr_up;
  return std::make_unique<OnlineLearner>(s);
}

AttackLearnerDef IqlLearnerDef() {
  AttackLearnerDef d;
  d.name = "iql";
  d.summary = "online SMDP Q-learning, one gradient step of size lr per transition";
  const rl::SettingsTable<IqlKnobs> typed = IqlTable();
  d.knobs = KnobTable(typed, IqlKnobs{});
  d.tolerance = [](const LearnerKnobs&) { return 0.0; };
  d.make = [typed](const LearnerKnobs& knobs, const LearnerContext&) {
    const IqlKnobs k = ParseKnobs(typed, IqlKnobs{}, knobs);
    return MakeOnlineLearner(k.lr, k.lr);
  };
  return d;
}

}  // namespace stormer::tactics
