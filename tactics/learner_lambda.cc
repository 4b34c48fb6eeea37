// The lambda learner (attack_learner.h): SMDP Q-learning towards lambda-returns. The target of
// decision i of an episode mixes the one-step bootstrap and the rest of the episode as it was
// played (Watkins-style returns over moves, computed backwards from the episode's end with the
// nets as they are before the episode's updates):
//   G_i = cost_i + 1 (failure) | cost_i (goal)                            for the last move,
//   G_i = cost_i + (1 - lambda) min_b Q_b(s_{i+1}) + lambda G_{i+1}       before it,
// each clipped to [0, 1]; then one gradient step of size lr per decision, in episode order.
// lambda = 0 is iql; lambda = 1 the Monte-Carlo cost of the episode. The attack's episodes are a
// handful of moves with one terminal cost, so the returns carry it back at once instead of
// through a chain of bootstraps that the nets still get wrong.
#include <algorithm>
#include <memory>

#include "tactics/attack_learner.h"

namespace stormer::tactics {
namespace {

struct LambdaKnobs {
  double lr = 0.3;      // step size
  double lambda = 0.8;  // weight of the played rest of the episode
};

rl::SettingsTable<LambdaKnobs> LambdaTable() {
  using K = LambdaKnobs;
  rl::SettingsTable<K> t;
  t.push_back(rl::NumberSetting<K, double>("lr", "--lr", "iql, optimistic, lambda: online step",
                                           rl::kSettingAll, &K::lr, 0.0, 10.0));
  t.push_back(rl::NumberSetting<K, double>("lambda", "--lambda",
                                           "lambda: weight of the episode's played rest",
                                           rl::kSettingAll, &K::lambda, 0.0, 1.0));
  return t;
}

class LambdaLearner : public AttackLearner {
 public:
  explicit LambdaLearner(const LambdaKnobs& knobs) : knobs_(knobs) {}
  void Learn(const std::vector<rl::SmdpTransition>& transitions, std::span<const sim::WorldState>,
             rl::QNets* nets) override {
    if (!evaluator_) evaluator_ = std::make_unique<rl::QEvaluator>(nets);
    const size_t n = transitions.size();
    targets_.assign(n, 0.0);
    double rest = 0.0;  // G_{i+1}
    for (size_t k = n; k-- > 0;) {
      const rl::SmdpTransition& t = transitions[k];
      const double one_step = evaluator_->Target(t);  // clipped; min Q at the next decision
      double y = one_step;
      if (t.outcome == rl::SmdpOutcome::kContinue && k + 1 < n) {
        y = std::clamp(one_step + knobs_.lambda * (t.cost + rest - one_step), 0.0, 1.0);
      }
      targets_[k] = y;
      rest = y;
    }
    for (size_t k = 0; k < n; ++k) {
      const rl::SmdpTransition& t = transitions[k];
      const Eigen::VectorXd& grad = evaluator_->Gradient(t.obs, t.action, targets_[k]);
      nets->mutable_nets()[static_cast<size_t>(t.action)].mutable_params() -= knobs_.lr * grad;
    }
  }

 private:
  LambdaKnobs knobs_;
  std::unique_ptr<rl::QEvaluator> evaluator_;
  std::vector<double> targets_;
};

}  // namespace

AttackLearnerDef LambdaLearnerDef() {
  AttackLearnerDef d;
  d.name = "lambda";
  d.summary = "SMDP Q-learning towards lambda-returns over each episode's moves, step lr";
  const rl::SettingsTable<LambdaKnobs> typed = LambdaTable();
  d.knobs = KnobTable(typed, LambdaKnobs{});
  d.tolerance = [](const LearnerKnobs&) { return 0.0; };
  d.make = [typed](const LearnerKnobs& knobs, const LearnerContext&) {
    return std::make_unique<LambdaLearner>(ParseKnobs(typed, LambdaKnobs{}, knobs));
  };
  return d;
}

}  // namespace stormer::tactics
