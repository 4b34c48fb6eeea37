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
  // The kick's effect as a client sees it: the player's fullstate flag says a kick was sent; it
  // took effect iff the ball was kickable before the step. Its departure velocity is what the
  // ball shows after one decay.
  *events = sim::StepEvents();
  bool flagged = false;
  for (const SeenPlayer& p : seen.players) {
    if (p.side == cycle.player->side && p.unum == cycle.player->unum) flagged = p.action == 'k';
  }
  const bool kickable = sim::KickModelOf(params, *cycle.player, cycle.ball).kickable;
  events->kicks = flagged && kickable && cycle.commands[0].type == sim::CommandType::kKick ? 1 : 0;
  events->ball_accelerated = events->kicks > 0;
  events->ball_vel_after_accel = after->ball.vel / params.ball_decay;
}

void PlaceMoveCycle(Session* session, const skills::MoveCycle& cycle) {
  session->Trainer(TrainerMoveBall(cycle.ball.pos, cycle.ball.vel));
  const sim::Player& p = *cycle.player;
  session->Trainer(
      TrainerMovePlayer(session->team(p.side), p.unum, p.pos, sim::Rad2Deg(p.body), p.vel));
  if (cycle.second != nullptr) {
    const sim::Player& q = *cycle.second;
    session->Trainer(
        TrainerMovePlayer(session->team(q.side), q.unum, q.pos, sim::Rad2Deg(q.body), q.vel));
  } else {
    session->Trainer(
        TrainerMovePlayer(session->team(sim::Side::kRight), 1, kParkedPlayer, 0.0, {0.0, 0.0}));
  }
  session->Trainer("(recover)");
}

}  // namespace stormer::rcss
