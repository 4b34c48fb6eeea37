// Policies of a move: a command per move-MDP state. The learned policy of every move is the
// greedy one-step lookahead through libsim's noise-free model with the move's value nets
// (METHODS.md 1.1), plus the move's analytic shortcut where it has one (the kick's quick win);
// hand-coded baselines implement the same interface, so evaluation and benchmarks treat both
// alike.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "librl/lookahead.h"
#include "librl/net.h"
#include "libsim/command.h"
#include "skills/common/move_mdp.h"

namespace stormer::skills {

/// A move policy over states of type S. Not thread-safe (policies keep scratch buffers): Clone()
/// one per thread.
template <typename S>
class MovePolicy {
 public:
  virtual ~MovePolicy() = default;
  /// The command for state s.
  virtual sim::Command Act(const S& s) = 0;
  virtual std::unique_ptr<MovePolicy> Clone() const = 0;
  /// "learned", "baseline", ...
  virtual std::string Name() const = 0;
};

/// The learned policy: greedy one-step lookahead with the value nets; with `shortcut` on and an
/// MDP that has one (ShortcutMdp), the shortcut command when its expected cost is <= the best
/// lookahead q. Allocates nothing per Act after the first call.
template <MoveMdp M>
class LookaheadPolicy : public MovePolicy<typename M::State> {
 public:
  using State = typename M::State;

  /// `nets` must fit the MDP (rl::CheckValueNets, which throws std::invalid_argument); copied.
  /// *mdp* must outlive the policy.
  LookaheadPolicy(const M* mdp, std::vector<rl::Net> nets, bool shortcut = true,
                  rl::LookaheadSettings settings = {.min_parallel_candidates = 1 << 30})
      : mdp_(mdp),
        nets_(std::move(nets)),
        shortcut_(shortcut),
        settings_(settings),
        lookahead_(mdp, settings) {
    rl::CheckValueNets(*mdp_, nets_);
  }

  sim::Command Act(const State& s) override {
    const int a = lookahead_.Evaluate(nets_, s, sample_seed_);
    if constexpr (ShortcutMdp<M>) {
      if (shortcut_) {
        double cost = 1.0;
        std::optional<sim::Command> win;
        if constexpr (SuccessorShortcutMdp<M>) {
          // With model successors (no noisy samples) the lookahead holds every action's.
          win = settings_.noisy_samples > 0 ? mdp_->Shortcut(s, &cost)
                                            : mdp_->Shortcut(s, &lookahead_.successor(0), &cost);
        } else {
          win = mdp_->Shortcut(s, &cost);
        }
        if (win && cost <= lookahead_.best_q()) return *win;
      }
    }
    return mdp_->ActionCommand(s, a);
  }

  /// J(s): the value nets' cost-to-go (terminal costs on S+ / S-).
  double Value(const State& s) { return lookahead_.Value(nets_, s); }

  /// Seed of the noisy lookahead samples of the next Act (only with noisy_samples > 0).
  void set_sample_seed(uint64_t seed) { sample_seed_ = seed; }

  std::unique_ptr<MovePolicy<State>> Clone() const override {
    return std::make_unique<LookaheadPolicy>(mdp_, nets_, shortcut_, settings_);
  }
  std::string Name() const override { return "learned"; }

  const std::vector<rl::Net>& nets() const { return nets_; }
  const rl::Lookahead<M>& lookahead() const { return lookahead_; }
  /// Points the policy at another MDP object of the same type and shape (e.g. the kick skill's
  /// MDP whose target speed changed); the nets stay.
  void set_mdp(const M* mdp) {
    mdp_ = mdp;
    lookahead_.set_mdp(mdp);
  }

 private:
  const M* mdp_;
  std::vector<rl::Net> nets_;
  bool shortcut_;
  rl::LookaheadSettings settings_;
  rl::Lookahead<M> lookahead_;
  uint64_t sample_seed_ = 0;
};

/// Fresh value nets for a move MDP: rl::NumNetsOf(mdp) nets Mlp(NumFeatures(), hidden, 1, tanh,
/// logistic) with the MDP's InputScales, initialised uniform in [-init_range, init_range] in
/// order from one rl::Rng(seed) (METHODS.md 2.1).
template <MoveMdp M>
std::vector<rl::Net> MakeValueNets(const M& mdp, const std::vector<int>& hidden, double init_range,
                                   uint64_t seed) {
  const std::vector<double> scales = mdp.InputScales();
  rl::Rng rng(seed);
  std::vector<rl::Net> nets;
  for (int k = 0; k < rl::NumNetsOf(mdp); ++k) {
    rl::Net net = rl::Net::Mlp(mdp.NumFeatures(), hidden, 1, rl::Activation::kTanh,
                               rl::Activation::kLogistic);
    for (int i = 0; i < mdp.NumFeatures(); ++i) net.SetInputScale(i, scales[i]);
    net.InitUniform(init_range, &rng);
    nets.push_back(std::move(net));
  }
  return nets;
}

}  // namespace stormer::skills
