#include "rcss/transfer/move_transfer.h"

namespace stormer::rcss {

void ServerCycleWorld(const sim::Params& params, const skills::MoveCycle& cycle,
                      const SeenWorld& seen, sim::WorldState* after, sim::StepEvents* events) {
  *after = sim::WorldState();
  after->players[0] = *cycle.player;
  after->num_players = 1;
  if (cycle.second != nullptr) {
    after->players[1] = *cycle.second;
    after->num_players = 2;
  }
  after->mode = sim::PlayMode::kPlayOn;
  UpdateWorld(seen, after);
  after->time = cycle.t + 1;
  bool flagged = false;
  for (const SeenPlayer& p : seen.players) {
    if (p.side == cycle.player->side && p.unum == cycle.player->unum) flagged = p.action == 'k';
  }
  *events = skills::ClientViewEvents(params, cycle, *after, flagged);
}

void ServerMoveEngine::Begin(const skills::MoveCycle& first) {
  session_->AwaitCycle();  // the think phase the start is placed in
  // rcssserver resolves collisions at every trainer move (Stadium::movePlayer calls
  // collisions()): a player placed onto one still standing where the last episode left it is
  // pushed off (and so is the ball). So both players first leave for spots of their own, away
  // from everything; then the ball and the players take their start places.
  for (int unum = 1; unum <= 2; ++unum) {
    const sim::Side side = unum == 1 ? sim::Side::kLeft : sim::Side::kRight;
    session_->Trainer(
        TrainerMovePlayer(session_->team(side), 1, kStagingSpots[unum - 1], 0.0, {0.0, 0.0}));
  }
  session_->Trainer(TrainerMoveBall(first.ball.pos, first.ball.vel));
  const sim::Player& p = *first.player;
  session_->Trainer(
      TrainerMovePlayer(session_->team(p.side), p.unum, p.pos, sim::Rad2Deg(p.body), p.vel));
  if (first.second != nullptr) {
    const sim::Player& q = *first.second;
    session_->Trainer(
        TrainerMovePlayer(session_->team(q.side), q.unum, q.pos, sim::Rad2Deg(q.body), q.vel));
  } else {
    session_->Trainer(
        TrainerMovePlayer(session_->team(sim::Side::kRight), 1, kParkedPlayer, 0.0, {0.0, 0.0}));
  }
  session_->Trainer("(recover)");
}

void ServerMoveEngine::Step(const skills::MoveCycle& cycle, sim::WorldState* after,
                            sim::StepEvents* events) {
  session_->Send(0, cycle.commands[0]);
  if (cycle.second != nullptr && cycle.num_commands > 1) session_->Send(1, cycle.commands[1]);
  session_->Done();
  const Cycle seen = session_->AwaitCycle();
  ServerCycleWorld(session_->params(), cycle, seen.fullstate.at(0), after, events);
}

}  // namespace stormer::rcss
