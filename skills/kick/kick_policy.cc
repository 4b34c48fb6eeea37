// Kick policies; see kick_policy.h.
#include "skills/kick/kick_policy.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "libsim/geometry.h"

namespace stormer::skills {
namespace {

uint64_t Bits(double v) {
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

std::optional<sim::Command> QuickWin(const KickMdp& mdp, const KickState& s, double* cost) {
  const auto exact = mdp.ExactFinalKick(s);
  if (!exact || exact->second > mdp.params().maxpower) return std::nullopt;
  KickState next;
  mdp.Apply(s, exact->first, false, 0, &next);
  if (next.terminal != rl::Terminal::kSuccess) return std::nullopt;
  if (cost) *cost = next.success_cost;
  return exact->first;
}

sim::Command BaselineKickPolicy::Act(const KickState& s) {
  if (const std::optional<sim::Command> win = QuickWin(*mdp_, s)) return *win;
  // Over the grid: a command that succeeds at once, else the one after which the exact final
  // kick needs the least power (preparing a two-kick solution, or approaching one).
  int best = 0;
  double best_power = std::numeric_limits<double>::infinity();
  KickState next;
  for (int a = 0; a < kKickNumActions; ++a) {
    mdp_->Successor(s, a, &next);
    if (next.terminal == rl::Terminal::kSuccess) return KickActionCommand(a);
    if (next.terminal == rl::Terminal::kFailure) continue;
    const auto exact = mdp_->ExactFinalKick(next);
    if (exact && exact->second < best_power) {
      best_power = exact->second;
      best = a;
    }
  }
  return KickActionCommand(best);
}

LearnedKickPolicy::LearnedKickPolicy(const KickMdp* mdp, std::vector<rl::Net> nets, bool quick_win,
                                     int noisy_samples)
    : mdp_(mdp),
      nets_(std::move(nets)),
      quick_win_(quick_win),
      noisy_samples_(noisy_samples),
      lookahead_(mdp, rl::LookaheadSettings{.noisy_samples = noisy_samples,
                                            .min_parallel_candidates = 1 << 30}) {
  rl::CheckValueNets(*mdp_, nets_);
}

sim::Command LearnedKickPolicy::Act(const KickState& s) {
  // Noisy samples are seeded from the state, so the policy stays a function of the state.
  const uint64_t seed = noisy_samples_ > 0 ? rl::DeriveSeed(static_cast<uint64_t>(s.t),
                                                            Bits(s.ball.pos.x), Bits(s.ball.pos.y),
                                                            Bits(s.ball.vel.x) ^ Bits(s.ball.vel.y))
                                           : 0;
  const int a = lookahead_.Evaluate(nets_, s, seed);
  if (quick_win_) {
    // The quick win when its expected cost beats the lookahead's best q.
    double cost = 1.0;
    const std::optional<sim::Command> win = QuickWin(*mdp_, s, &cost);
    if (win && cost <= lookahead_.best_q()) return *win;
  }
  return mdp_->ActionCommand(s, a);
}

std::unique_ptr<KickPolicy> LearnedKickPolicy::Clone() const {
  return std::make_unique<LearnedKickPolicy>(mdp_, nets_, quick_win_, noisy_samples_);
}

}  // namespace stormer::skills
