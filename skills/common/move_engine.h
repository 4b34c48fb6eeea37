// What steps a move's cycles: libsim (the default, inside Apply) or another engine, such as the
// real rcssserver (rcss/transfer/). A move MDP says what one cycle steps (MoveCycle) and how to
// read the next state from the stepped world (Observe, move_world.h); an engine steps it.
// skills/ knows only this interface, so the server client can sit above it.
#pragma once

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
};

/// One episode of `policy` from `start` with `engine` stepping the cycles: the same loop as
/// RunMoveEpisode (S+ / S- / MaxSteps), each next state the move's Observe of the engine's world
/// (noise=true: a real transition, no model pricing).
template <MoveMdp M>
requires CycleMdp<M> MoveEpisode RunMoveEpisodeWith(const M& mdp,
                                                    MovePolicy<typename M::State>* policy,
                                                    typename M::State s, MoveEngine* engine) {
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
  return e;
}

}  // namespace stormer::skills
