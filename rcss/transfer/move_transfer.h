// A move played on the real rcssserver: the server as a skills::MoveEngine, so that a move's
// episode on the server is skills::RunMoveEpisodeWith with the same held-out start, policy and
// end rules as in libsim.
//
// In a lockstep session (rcss/session.h) whose players are l1 (the move's player) and r1 (a
// second player: the move's opponent, else parked at kParkedPlayer):
//   Begin: in the current think phase the trainer moves both players aside (the server resolves
//     collisions at each move), then places the ball and the players of the move's first cycle
//     (MoveCycle: positions, velocities, bodies) and sends (recover) (start-of-half stamina, as
//     StartPlayer's);
//   Step: the players send the cycle's commands (the policy's for l1, the move's rule's for its
//     opponent), (done); the server steps; the world after is read from l1's fullstate (6
//     significant digits), and the step's events as a client sees them: a kick took effect iff
//     l1's fullstate flags it and the ball was kickable; its departure velocity is the observed
//     ball velocity / ball_decay;
//   Pause: the session idles (the server's clock runs on) until the next Begin.
// Everything the policy sees after the start comes from the server.
#pragma once

#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/world_state.h"
#include "rcss/protocol.h"
#include "rcss/session.h"
#include "skills/common/move_engine.h"
#include "skills/common/move_world.h"

namespace stormer::rcss {

/// Where the second player waits when the move has none.
inline constexpr sim::Vec2 kParkedPlayer = {-40.0, -30.0};
/// rcssserver resolves collisions at every trainer move (Stadium::movePlayer calls
/// collisions()): a player placed onto one still standing where the last episode left it is
/// pushed off (and so is the ball). So before a start is placed, each of the session's players
/// steps aside: player `slot` (its AddPlayer index) to a spot of its own, 4 m apart along the
/// far touch line.
void StepAside(Session* session, sim::Side side, int unum, int slot);

/// The trainer places player `p` (its side and number) as `p` has it: position, body, velocity.
void PlacePlayer(Session* session, const sim::Player& p);

/// The world of a move's cycle as the server shows it after the step (see the file comment).
void ServerCycleWorld(const sim::Params& params, const skills::MoveCycle& cycle,
                      const SeenWorld& seen, sim::WorldState* after, sim::StepEvents* events);

/// The server as the engine of a move (see the file comment). The session has players l1
/// (index 0) and r1 (index 1) and is started.
class ServerMoveEngine : public skills::MoveEngine {
 public:
  explicit ServerMoveEngine(Session* session) : session_(session) {}
  void Begin(const skills::MoveCycle& first) override;
  void Step(const skills::MoveCycle& cycle, sim::WorldState* after,
            sim::StepEvents* events) override;
  void Pause() override { session_->Idle(); }

 private:
  Session* session_;
};

}  // namespace stormer::rcss
