// The hold-ball baseline; see hold_ball_baseline.h.
#include "skills/hold_ball/hold_ball_baseline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace stormer::skills {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double HoldBallScore(const HoldBallMdp& mdp, const HoldBallState& s, double own_margin) {
  const sim::Params& p = mdp.params();
  const sim::Vec2 b = s.ball.pos + s.ball.vel;
  const sim::Vec2 o = s.opponent.pos + s.opponent.vel;
  const sim::Vec2 me = s.player.pos + s.player.vel;
  const double dash =
      std::min(p.player_accel_max, 100.0 * s.opponent.type.dash_power_rate * s.opponent.effort);
  const double clearance = (b - o).R() - (mdp.KickableRadius(s.opponent) + dash);
  const double own = (mdp.KickableRadius(s.player) - own_margin) - (b - me).R();
  return std::min(clearance, own);
}

double BaselineHoldBallPolicy::StateScore(const HoldBallState& s) const {
  if (s.terminal == rl::Terminal::kFailure) return -kInf;
  // The noise's price: the chance that the noisy step from here loses the ball after all (a
  // model success at t_max carries it too).
  const double risk = settings_.risk_weight > 0.0 ? settings_.risk_weight * s.failure_risk : 0.0;
  if (s.terminal == rl::Terminal::kSuccess) return risk > 0.0 ? 1e6 - risk : kInf;
  return HoldBallScore(*mdp_, s, settings_.own_margin) - risk;
}

sim::Command BaselineHoldBallPolicy::Act(const HoldBallState& s) {
  const int n = kHoldBallGridActions;  // the baseline searches the kick/turn grid only
  first_.resize(n);
  first_score_.resize(n);
  order_.resize(n);
  second_.resize(n);
  // The model successors of the grid, batched (the same states as Apply of each command).
  mdp_->Successors(s, 0, n, first_.data());
  for (int a = 0; a < n; ++a) first_score_[a] = StateScore(first_[a]);
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](int a, int b) { return first_score_[a] > first_score_[b]; });
  int best = order_[0];
  double best_value = -kInf;
  const int k = std::min(settings_.candidates, n);
  for (int i = 0; i < k; ++i) {
    const int a = order_[i];
    const HoldBallState& s1 = first_[a];
    double value = first_score_[a];
    if (s1.terminal == rl::Terminal::kNone) {
      double best2 = -kInf;
      mdp_->Successors(s1, 0, n, second_.data());
      for (int a2 = 0; a2 < n; ++a2) {
        best2 = std::max(best2, StateScore(second_[a2]));
        if (best2 == kInf) break;
      }
      value = std::min(value, best2);
    }
    if (value > best_value) {
      best_value = value;
      best = a;
    }
  }
  return mdp_->ActionCommand(s, best);
}

}  // namespace stormer::skills
