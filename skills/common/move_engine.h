// What steps a move's cycles: libsim (the default, inside Apply) or another engine, such as the
// real rcssserver (rcss/transfer/). A move MDP says what one cycle steps (MoveCycle) and how to
// read the next state from the stepped world (Observe, move_world.h); an engine steps it.
// skills/ knows only this interface, so the server client can sit above it.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "librl/eval.h"
#include "librl/rng.h"
#include "libsim/step.h"
#include "libsim/world_state.h"
#include "skills/common/move_eval.h"
#include "skills/common/move_mdp.h"
#include "skills/common/move_policy.h"
#include "skills/common/move_world.h"

namespace stormer::skills {

/// An engine that steps a move's cycles (see the file comment).
class MoveEngine {
 public:
  virtual ~MoveEngine() = default;
  /// An episode starts: `first` is its first cycle (the engine places its objects).
  virtual void Begin(const MoveCycle& first) = 0;
  /// Steps one cycle (its objects as the engine holds them, its commands) and returns the world
  /// after it (players in MoveCycle order) and the step's events as far as the engine shows them.
  virtual void Step(const MoveCycle& cycle, sim::WorldState* after, sim::StepEvents* events) = 0;
  /// Episode `index` of the start set begins next (an engine with noise of its own seeds it
  /// from there; the server has its own).
  virtual void Episode(size_t /*index*/) {}
  /// A pause may follow (other work, minutes of it, before the next Begin): an engine with a
  /// clock of its own (the server) lets it run on meanwhile. Called after a row of episodes.
  virtual void Pause() {}
};

/// libsim as a client on the server sees it: each cycle stepped with noise (episode i's noise
/// from rl::Rng(noise_seed_base + i), one draw per cycle, as EvaluateMovePolicy draws it), its
/// events as ClientViewEvents has them (a kick's departure velocity from the ball's observed
/// velocity). Rows on the server are compared with this, so that both measure the same thing.
class LibsimClientEngine : public MoveEngine {
 public:
  explicit LibsimClientEngine(const sim::Params& params,
                              uint64_t noise_seed_base = rl::kHeldOutNoiseSeedBase)
      : params_(params), base_(noise_seed_base), noise_(noise_seed_base) {}
  void Episode(size_t index) override { noise_ = rl::Rng(base_ + index); }
  void Begin(const MoveCycle&) override {}
  void Step(const MoveCycle& cycle, sim::WorldState* after, sim::StepEvents* events) override {
    sim::WorldState& w =
        MoveScratchWorld(*cycle.player, cycle.second, cycle.ball, cycle.t, true, noise_.NextU64());
    StepMoveWorld(params_, &w,
                  std::span<const sim::Command>(cycle.commands.data(), cycle.num_commands), true);
    *after = w;
    *events = ClientViewEvents(params_, cycle, w, /*kick_seen=*/true);
  }

 private:
  const sim::Params& params_;
  uint64_t base_;
  rl::Rng noise_;
};

/// One episode of `policy` from `start` with `engine` stepping the cycles: the same loop as
/// RunMoveEpisode (S+ / S- / MaxSteps), each next state the move's Observe of the engine's world
/// (noise=true: a real transition, no model pricing).
template <MoveMdp M>
requires CycleMdp<M> MoveEpisode RunMoveEpisodeWith(
    const M& mdp, MovePolicy<typename M::State>* policy, typename M::State s, MoveEngine* engine,
    const std::function<bool(const typename M::State&)>& secondary = {}) {
  MoveEpisode e;
  rl::Terminal terminal = mdp.Classify(s);
  typename M::State next;
  for (int t = 0; t < mdp.MaxSteps() && terminal == rl::Terminal::kNone; ++t) {
    const sim::Command c = policy->Act(s);
    const MoveCycle cycle = mdp.Cycle(s, c);
    if (t == 0) engine->Begin(cycle);
    sim::WorldState after;
    sim::StepEvents events;
    engine->Step(cycle, &after, &events);
    mdp.Observe(s, c, after, events, /*noise=*/true, &next);
    s = next;
    e.cycles = t + 1;
    terminal = mdp.Classify(s);
  }
  e.success = terminal == rl::Terminal::kSuccess;
  e.secondary = e.success && secondary && secondary(s);
  return e;
}

/// `policy` from the starts in order with `engine` (one episode at a time: an engine such as the
/// server is one world). `after_episode(i)` (optional) is called after episode i and returns
/// false to stop there: the result then holds the episodes run so far.
template <MoveMdp M>
requires CycleMdp<M> MoveEvalResult
EvaluateMovePolicyWith(const M& mdp, const MovePolicy<typename M::State>& policy,
                       const std::vector<typename M::State>& starts, MoveEngine* engine,
                       const std::function<bool(const typename M::State&)>& secondary = {},
                       const std::function<bool(size_t)>& after_episode = {}) {
  MoveEvalResult r;
  const std::unique_ptr<MovePolicy<typename M::State>> local = policy.Clone();
  for (size_t i = 0; i < starts.size(); ++i) {
    engine->Episode(i);
    r.episodes.push_back(RunMoveEpisodeWith(mdp, local.get(), starts[i], engine, secondary));
    if (after_episode && !after_episode(i)) break;
  }
  engine->Pause();
  r.Summarize();
  return r;
}

}  // namespace stormer::skills
