// A move played on the real rcssserver (the transfer of issue "Play on the real rcssserver"):
// the same held-out start, policy and end rules as in libsim (skills/common/move_eval.h), with
// the server stepping the world.
//
// One episode, from start state s0, in a lockstep session (rcss/session.h) whose players are l1
// (the move's player) and r1 (a second player: the move's opponent, else parked far away):
//   1. in a think phase, the trainer places the ball and the players of the move's first cycle
//      (MoveCycle: positions, velocities, bodies; the unused r1 at (-40, -30)) and sends
//      (recover) (start-of-half stamina, as StartPlayer's); the policy acts on s0;
//   2. each cycle: the players send the cycle's commands (the policy's for l1, the move's rule's
//      for its opponent), (done); the server steps; the next state is the move's Observe of the
//      world read from l1's fullstate (6 significant digits) and the step's events as the server
//      shows them (a kick took effect iff l1's fullstate flags it and the ball was kickable; its
//      departure velocity is the observed ball velocity / ball_decay); the policy acts on it;
//   3. until the MDP classifies the state S+ or S-, or after MaxSteps cycles (a failure), as in
//      libsim.
// Everything the policy sees comes from the server; only the start is ours.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/world_state.h"
#include "rcss/protocol.h"
#include "rcss/session.h"
#include "skills/common/move_eval.h"
#include "skills/common/move_mdp.h"
#include "skills/common/move_policy.h"
#include "skills/common/move_world.h"

namespace stormer::rcss {

/// Where the second player waits when the move has none.
inline constexpr sim::Vec2 kParkedPlayer = {-40.0, -30.0};

/// The world of a move's cycle as the server shows it after the step: the cycle's players (index
/// 0 the move's player, 1 the second if any) with their types and flags from the cycle, their
/// motion from the fullstate; the step's events as far as a client can see them.
void ServerCycleWorld(const sim::Params& params, const skills::MoveCycle& cycle,
                      const SeenWorld& seen, sim::WorldState* after, sim::StepEvents* events);

/// Places the objects of a move's first cycle with the trainer (and parks r1 without a second
/// player), then (recover).
void PlaceMoveCycle(Session* session, const skills::MoveCycle& cycle);

/// One episode of `policy` from `start` on the server (see the file comment). The session has
/// players l1 (index 0) and r1 (index 1) and is started.
template <skills::MoveMdp M>
requires skills::CycleMdp<M> skills::MoveEpisode RunMoveEpisodeOnServer(
    Session* session, const M& mdp, skills::MovePolicy<typename M::State>* policy,
    typename M::State s) {
  skills::MoveEpisode e;
  session->AwaitCycle();
  rl::Terminal terminal = mdp.Classify(s);
  bool placed = false;
  typename M::State next;
  for (int t = 0; t < mdp.MaxSteps() && terminal == rl::Terminal::kNone; ++t) {
    const sim::Command c = policy->Act(s);
    const skills::MoveCycle cycle = mdp.Cycle(s, c);
    if (!placed) {
      PlaceMoveCycle(session, cycle);
      placed = true;
    }
    session->Send(0, cycle.commands[0]);
    if (cycle.second != nullptr && cycle.num_commands > 1) session->Send(1, cycle.commands[1]);
    session->Done();
    const Cycle seen = session->AwaitCycle();
    sim::WorldState after;
    sim::StepEvents events;
    ServerCycleWorld(mdp.params(), cycle, seen.fullstate.at(0), &after, &events);
    mdp.Observe(s, c, after, events, /*noise=*/true, &next);
    s = next;
    e.cycles = t + 1;
    terminal = mdp.Classify(s);
  }
  e.success = terminal == rl::Terminal::kSuccess;
  return e;
}

}  // namespace stormer::rcss
