// The analytic intercept; see intercept_baseline.h.
#include "skills/intercept/intercept_baseline.h"

#include "skills/intercept/intercept_analytic.h"

namespace stormer::skills {

sim::Command InterceptBaselinePolicy::Act(const InterceptState& s) {
  if (settings_.one_step_check) {
    int best = -1;
    double best_d2 = 0.0;
    InterceptState next;
    for (int a = 0; a < mdp_->NumActions(); ++a) {
      mdp_->Successor(s, a, &next);
      if (mdp_->Classify(next) != rl::Terminal::kSuccess) continue;
      const double d2 = (next.ball.pos - next.player.pos).R2();
      if (best < 0 || d2 < best_d2) {
        best = a;
        best_d2 = d2;
      }
    }
    if (best >= 0) return mdp_->ActionCommand(s, best);
  }
  const double r = mdp_->SuccessRadius(s.player);
  const InterceptEstimate e = EstimateIntercept(mdp_->params(), s.ball, s.player, r,
                                                settings_.aim_fraction, settings_.max_prediction);
  return InterceptCommandTowards(s.player, e.point, r, settings_.aim_fraction);
}

}  // namespace stormer::skills
