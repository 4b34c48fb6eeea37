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

void StepAside(Session* session, sim::Side side, int unum, int slot) {
  session->Trainer(
      TrainerMovePlayer(session->team(side), unum, {-50.0 + 4.0 * slot, 33.0}, 0.0, {0.0, 0.0}));
}

void PlacePlayer(Session* session, const sim::Player& p) {
  session->Trainer(
      TrainerMovePlayer(session->team(p.side), p.unum, p.pos, sim::Rad2Deg(p.body), p.vel));
}

void ServerMoveEngine::Begin(const skills::MoveCycle& first) {
  session_->AwaitCycle();  // the think phase the start is placed in
  // both players step aside first (StepAside), then the ball and the players take their places
  StepAside(session_, sim::Side::kLeft, 1, 0);
  StepAside(session_, sim::Side::kRight, 1, 1);
  session_->Trainer(TrainerMoveBall(first.ball.pos, first.ball.vel));
  PlacePlayer(session_, *first.player);
  if (first.second != nullptr) {
    PlacePlayer(session_, *first.second);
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
