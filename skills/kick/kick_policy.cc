// Kick policies; see kick_policy.h.
#include "skills/kick/kick_policy.h"

#include <bit>
#include <cmath>
#include <limits>

#include "libsim/geometry.h"

namespace stormer::skills {

sim::Command BaselineKickPolicy::Act(const KickState& s) {
  // The one-kick solution: the exact final kick now, with its success probability under the
  // kick noise.
  double quick_cost = 1.0;
  const std::optional<sim::Command> win = QuickWin(*mdp_, s, &quick_cost);
  double best_p = win ? 1.0 - quick_cost : 0.0;
  // The two-kick solutions over the grid: a command, then the exact final kick from its model
  // successor, valued by P(the noisy step keeps the ball) x P(that final kick succeeds). A grid
  // command that succeeds by itself counts with its own success probability.
  int best = -1;
  // If no solution exists: the command after which the final kick needs the least power.
  constexpr double kRiskPenalty = 1000.0;  // power units per unit of risk: risk comes first
  int approach = 0;
  double approach_power = std::numeric_limits<double>::infinity();
  KickState next, final_state;
  for (int a = 0; a < kKickNumActions; ++a) {
    mdp_->Successor(s, a, &next);
    if (next.terminal == rl::Terminal::kFailure) continue;
    double p = 0.0;
    if (next.terminal == rl::Terminal::kSuccess) {
      p = 1.0 - next.success_cost;
    } else if (const auto exact = mdp_->ExactFinalKick(next)) {
      // Approaching: the least power, among the commands least likely to lose the ball.
      const double score = exact->second + kRiskPenalty * mdp_->FailureRisk(next);
      if (score < approach_power) {
        approach_power = score;
        approach = a;
      }
      if (exact->second <= mdp_->params().maxpower) {
        mdp_->Apply(next, exact->first, false, 0, &final_state);
        if (final_state.terminal == rl::Terminal::kSuccess) {
          p = (1.0 - mdp_->FailureRisk(next)) * (1.0 - final_state.success_cost);
        }
      }
    }
    if (p > best_p) {  // strict: the one-kick solution and lower indices win ties
      best_p = p;
      best = a;
    }
  }
  if (best >= 0) return KickActionCommand(best);
  if (win) return *win;
  return KickActionCommand(approach);
}

LearnedKickPolicy::LearnedKickPolicy(const KickMdp* mdp, std::vector<rl::Net> nets, bool quick_win,
                                     int noisy_samples)
    : LookaheadPolicy<KickMdp>(mdp, std::move(nets), quick_win,
                               rl::LookaheadSettings{.noisy_samples = noisy_samples,
                                                     .min_parallel_candidates = 1 << 30}),
      mdp_(mdp),
      quick_win_(quick_win),
      noisy_samples_(noisy_samples) {}

sim::Command LearnedKickPolicy::Act(const KickState& s) {
  // Noisy samples are seeded from the state, so the policy stays a function of the state.
  if (noisy_samples_ > 0) {
    set_sample_seed(rl::DeriveSeed(
        static_cast<uint64_t>(s.t), std::bit_cast<uint64_t>(s.ball.pos.x),
        std::bit_cast<uint64_t>(s.ball.pos.y),
        std::bit_cast<uint64_t>(s.ball.vel.x) ^ std::bit_cast<uint64_t>(s.ball.vel.y)));
  }
  return LookaheadPolicy<KickMdp>::Act(s);
}

std::unique_ptr<KickPolicy> LearnedKickPolicy::Clone() const {
  return std::make_unique<LearnedKickPolicy>(mdp_, nets(), quick_win_, noisy_samples_);
}

}  // namespace stormer::skills
