// The moves' scratch world; see move_world.h.
#include "skills/common/move_world.h"

#include <vector>

namespace stormer::skills {

sim::WorldState& MoveScratchWorld(const sim::Player& player, const sim::Player* second,
                                  const sim::Ball& ball, int t, bool noise, uint64_t noise_seed) {
  thread_local sim::WorldState world;
  sim::WorldState& w = world;
  w.num_players = second != nullptr ? 2 : 1;
  w.players[0] = player;
  if (second != nullptr) w.players[1] = *second;
  w.ball = ball;
  w.mode = sim::PlayMode::kPlayOn;
  w.time = t;
  w.referee = sim::RefereeState{};
  w.wind = {};
  w.wind_rand = 0.0;
  w.rng.Seed(noise ? noise_seed : kModelRngSeed);
  return w;
}

const sim::ModelBatch& MoveModelSuccessors(const sim::Params& params, const sim::Player& player,
                                           const sim::Player* second, const sim::Ball& ball, int t,
                                           std::span<const sim::Command> commands,
                                           const sim::Command* second_command) {
  thread_local sim::ModelBatch batch;
  const sim::WorldState& w = MoveScratchWorld(player, second, ball, t, false, 0);
  sim::Command others[2];
  const int n_others = second != nullptr && second_command != nullptr ? 2 : 0;
  if (n_others == 2) others[1] = *second_command;
  batch.Compute(params, w, 0, commands, std::span<const sim::Command>(others, n_others));
  return batch;
}

std::span<sim::Command> MoveCommandBuffer(int n) {
  thread_local std::vector<sim::Command> buffer;
  if (static_cast<int>(buffer.size()) < n) buffer.resize(n);
  return std::span<sim::Command>(buffer.data(), n);
}

sim::Player StartPlayer(const sim::Params& params, sim::Side side, double body_rad) {
  sim::WorldState w;
  w.AddPlayer(params, side, 1, {0.0, 0.0}, body_rad);
  return w.players[0];
}

sim::StepEvents ClientViewEvents(const sim::Params& params, const MoveCycle& cycle,
                                 const sim::WorldState& after, bool kick_seen) {
  sim::StepEvents events;
  const bool kickable = sim::KickModelOf(params, *cycle.player, cycle.ball).kickable;
  events.kicks = kick_seen && kickable && cycle.commands[0].type == sim::CommandType::kKick ? 1 : 0;
  events.ball_accelerated = events.kicks > 0;
  events.ball_vel_after_accel = after.ball.vel / params.ball_decay;
  return events;
}

}  // namespace stormer::skills
