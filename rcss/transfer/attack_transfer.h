// The attack played on the real rcssserver: the server as a tactics::AttackEngine, so that an
// attack episode on the server is tactics::RunAttackEpisode with the same held-out start,
// policies, moves, defender policy and end rules as in libsim; and the attack benchmark with
// every row in libsim and on the server side by side.
//
// In a lockstep session (rcss/session.h) with one client per player (AddPlayer order = the
// world's: the attackers l1..lN, then the defenders r1..rM), the server's referee on (goals,
// outs: the rules libsim's referee reproduces):
//   Begin: in the current think phase the trainer moves every player aside (the server resolves
//     collisions at each move), sets free_kick_l with the ball resting on its start spot and
//     lets one cycle pass (its ball-stuck referee then counts from the start, as libsim's);
//     in the next it sets play_on, places the ball and each player as the start has them
//     (positions, velocities, bodies) and sends (recover);
//   Step: each client sends its player's command (the attackers' from their policies and moves,
//     the defenders' from the task's defender policy, all decided on the world as the server
//     showed it), (done); the server steps; the world after is read from l1's fullstate, the
//     events from the play mode it shows and what the referee said (goal_l / goal_r, a kick-in,
//     corner or goal kick or a drop ball: the ball went out).
// Everything the policies see after the start comes from the server.
#pragma once

#include <string>
#include <vector>

#include "rcss/protocol.h"
#include "rcss/session.h"
#include "rcss/transfer/server_bench.h"
#include "tactics/attack_bench.h"
#include "tactics/attack_engine.h"

namespace stormer::rcss {

/// The events of an attack cycle as the server shows them: `before` the mode before the step,
/// `seen` the fullstate after it, `heard` the referee's messages of the cycle.
sim::StepEvents ServerAttackEvents(sim::PlayMode before, const SeenWorld& seen,
                                   const std::vector<std::string>& heard);

/// The server as the engine of an attack (see the file comment). The session is started and has
/// one player per player of the episodes' worlds, in their order.
class ServerAttackEngine : public tactics::AttackEngine {
 public:
  /// The mode of Begin's first cycle (the ball-stuck referee's reset).
  static constexpr sim::PlayMode kResetMode = sim::PlayMode::kFreeKickL;
  explicit ServerAttackEngine(Session* session) : session_(session) {}
  void Begin(const sim::WorldState& start) override;
  sim::StepEvents Step(sim::WorldState* world, std::span<const sim::Command> commands) override;
  void Pause() override { session_->Idle(); }

 private:
  Session* session_;
  int server_time_ = 0;  // the server's time at the last cycle seen
};

/// libsim as the server's clients see it, the reference the server's noise-free episodes are
/// checked against: libsim's exact physics inside (sim::Step, noise and referee as the
/// parameters have them), the start placed as the trainer places it (bodies TrainerPlacedBody),
/// and after each step the world shown is the fullstate's (ServerFullState, read with
/// UpdateWorld as ServerAttackEngine reads the server's), so that the policies decide on the
/// same 6-digit numbers as on the server. Against libsim's own run (the policies seeing the
/// exact state) an episode can differ where a decision sits on a near-tie.
class LibsimViewAttackEngine : public tactics::AttackEngine {
 public:
  explicit LibsimViewAttackEngine(const sim::Params& params) : params_(params) {}
  void Begin(const sim::WorldState& start) override;
  sim::StepEvents Step(sim::WorldState* world, std::span<const sim::Command> commands) override;
  /// The exact world (after the last step).
  const sim::WorldState& exact() const { return exact_; }

 private:
  sim::Params params_;
  sim::WorldState exact_;
};

/// What an attack benchmark on the server found.
struct ServerAttackBenchReport {
  std::vector<tactics::AttackBenchRow> rows;
  bool stopped = false;  // interrupted: the last rows are partial
};

/// Runs the attack benchmark (settings as in-sim: tasks, defenders, episodes, test set, nets)
/// with every row also on the server: one server per task (its player count), its physics
/// checked against the preset's as the skill benchmark does (rcss/transfer/skill_transfer.h).
ServerAttackBenchReport RunAttackBenchmarkOnServer(tactics::AttackBenchSettings settings,
                                                   const ServerBenchSettings& server,
                                                   std::vector<std::string>* notes);

}  // namespace stormer::rcss
