// The hand-coded intercept baseline: the analytic intercept from ball-decay prediction, the
// standard one of agent2d-style teams (METHODS.md §1.3 and §2.2, the Brainstormers' own test
// opponent [C:do_test]); the estimate and the controller are in intercept_analytic.h.
//
// Each cycle:
// 1. One-step check: if some command of the grid reaches S+ in the noise-free model next cycle,
//    take the one that ends closest to the ball (the most noise-tolerant).
// 2. Otherwise the analytic intercept point (the earliest predicted ball position the
//    controller reaches in time; the last prediction if none) and the controller's command
//    towards it: turn when the aim error exceeds the tolerance the reach radius allows, else
//    dash 100.
#pragma once

#include <memory>
#include <string>

#include "libsim/command.h"
#include "skills/common/move_policy.h"
#include "skills/intercept/intercept_mdp.h"

namespace stormer::skills {

/// Settings of the analytic intercept.
struct InterceptBaselineSettings {
  int max_prediction = 150;  // cycles of ball prediction searched
  // Aim tolerance uses this fraction of the S+ radius (measured on held-out set 0, n = 1000:
  // mean cycles 16.54 / 15.98 / 15.89 for 0.6 / 0.9 / 1.0, all 100 % successful).
  double aim_fraction = 1.0;
  bool one_step_check = true;  // step 1 of the file comment
};

/// The analytic intercept (see the file comment).
class InterceptBaselinePolicy : public MovePolicy<InterceptState> {
 public:
  explicit InterceptBaselinePolicy(const InterceptMdp* mdp,
                                   const InterceptBaselineSettings& settings = {})
      : mdp_(mdp), settings_(settings) {}
  sim::Command Act(const InterceptState& s) override;
  std::unique_ptr<MovePolicy<InterceptState>> Clone() const override {
    return std::make_unique<InterceptBaselinePolicy>(mdp_, settings_);
  }
  std::string Name() const override { return "baseline"; }

 private:
  const InterceptMdp* mdp_;
  InterceptBaselineSettings settings_;
};

}  // namespace stormer::skills
