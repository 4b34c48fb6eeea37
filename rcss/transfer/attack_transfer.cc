#include "rcss/transfer/attack_transfer.h"

#include "rcss/server.h"
#include "rcss/transfer/move_transfer.h"
#include "tactics/attack_env.h"

namespace stormer::rcss {

sim::StepEvents ServerAttackEvents(sim::PlayMode before, const SeenWorld& seen,
                                   const std::vector<std::string>& heard) {
  using sim::PlayMode;
  sim::StepEvents ev;
  const PlayMode m = seen.mode;
  const auto said = [&heard](const char* prefix) {
    for (const std::string& h : heard) {
      if (h.rfind(prefix, 0) == 0) return true;
    }
    return false;
  };
  ev.goal_l = m == PlayMode::kAfterGoalL || said("goal_l");
  ev.goal_r = m == PlayMode::kAfterGoalR || said("goal_r");
  ev.ball_out = m == PlayMode::kKickInL || m == PlayMode::kKickInR || m == PlayMode::kCornerKickL ||
                m == PlayMode::kCornerKickR || m == PlayMode::kGoalKickL ||
                m == PlayMode::kGoalKickR;
  // the referee's drop ball leaves play_on again at once: only its message shows it (libsim
  // flags a ball out with no last toucher as both)
  ev.drop_ball = said("drop_ball");
  ev.mode_changed = m != PlayMode::kUnknown && m != before;
  return ev;
}

void ServerAttackEngine::Begin(const sim::WorldState& start) {
  session_->AwaitCycle();
  if (start.num_players != session_->num_players()) {
    throw std::logic_error("server attack: " + std::to_string(start.num_players) +
                           " players in the start, " + std::to_string(session_->num_players()) +
                           " clients");
  }
  // every player steps aside first (StepAside), then the ball and the players take their places
  for (int i = 0; i < start.num_players; ++i) {
    StepAside(session_, start.players[i].side, start.players[i].unum, i);
  }
  // rcssserver's ball-stuck referee remembers where the ball was cycles ago, across trainer
  // moves, and counts the cycles it stays within ball_stuck_area of there: one cycle of a
  // restart mode with the ball resting on its start spot resets it to that spot and 0 cycles,
  // as libsim's start has it (referee.stuck_ref).
  session_->Trainer(TrainerChangeMode(kResetMode));
  session_->Trainer(TrainerMoveBall(start.ball.pos, {0.0, 0.0}));
  session_->Done();
  server_time_ = session_->AwaitCycle().time;  // the think phase the start is placed in
  session_->Trainer(TrainerChangeMode(sim::PlayMode::kPlayOn));
  session_->Trainer(TrainerMoveBall(start.ball.pos, start.ball.vel));
  for (int i = 0; i < start.num_players; ++i) PlacePlayer(session_, start.players[i]);
  session_->Trainer("(recover)");
}

sim::StepEvents ServerAttackEngine::Step(sim::WorldState* world,
                                         std::span<const sim::Command> commands) {
  for (int i = 0; i < world->num_players; ++i) session_->Send(i, commands[i]);
  session_->Done();
  const Cycle seen = session_->AwaitCycle();
  const sim::PlayMode before = world->mode;
  const int time = world->time;
  UpdateWorld(seen.fullstate.at(0), world);
  world->time = time + (seen.time - server_time_);
  server_time_ = seen.time;
  world->cycle++;
  return ServerAttackEvents(before, seen.fullstate.at(0), seen.heard);
}

void LibsimViewAttackEngine::Begin(const sim::WorldState& start) {
  exact_ = start;
  for (int i = 0; i < exact_.num_players; ++i) {
    sim::Player& p = exact_.players[i];
    p.body = p.body_pending = TrainerPlacedBody(p.body);
  }
}

sim::StepEvents LibsimViewAttackEngine::Step(sim::WorldState* world,
                                             std::span<const sim::Command> commands) {
  const sim::StepEvents events = sim::Step(params_, &exact_, commands);
  UpdateWorld(ServerFullState(exact_), world);
  world->cycle = exact_.cycle;
  return events;
}

ServerAttackBenchReport RunAttackBenchmarkOnServer(tactics::AttackBenchSettings settings,
                                                   const ServerBenchSettings& server,
                                                   std::vector<std::string>* notes) {
  ServerAttackBenchReport report;
  const std::vector<std::string> tasks = settings.tasks;
  const sim::Params preset = sim::LoadPreset(settings.preset);
  for (const std::string& task : tasks) {
    if (server.Stopped()) break;
    const tactics::AttackEnv env = tactics::MakeAttackEnv(task, settings.preset, settings.nets_dir);
    ServerOptions options;
    options.binary = server.binary;
    options.noise = server.noise;
    options.referee = true;  // goals and outs as libsim's referee has them
    ServerProcess process = ServerProcess::Start(options);
    Session session(&process);
    for (int i = 0; i < env.settings.num_attackers; ++i) session.AddPlayer(sim::Side::kLeft, false);
    for (int i = 0; i < env.settings.num_defenders; ++i) {
      session.AddPlayer(sim::Side::kRight, false);
    }
    CheckServerPhysics(preset, settings.preset, process, session);
    session.Start();
    session.Idle();  // the libsim rows come first: the server runs on meanwhile

    ServerAttackEngine engine(&session);
    LibsimViewAttackEngine reference(session.params());
    tactics::AttackEngineBench bench;
    bench.engine = &engine;
    bench.agree = !server.noise;
    if (bench.agree) bench.reference = &reference;
    bench.progress = server.progress;
    bench.stop = server.stop;
    tactics::AttackBenchSettings one = settings;
    one.tasks = {task};
    one.physics = session.params();
    one.engine = &bench;
    for (tactics::AttackBenchRow& row : tactics::RunAttackBenchmark(one, notes)) {
      report.rows.push_back(std::move(row));
    }
    report.stopped = bench.Stopped();
    process.CheckAlive();
  }
  return report;
}

}  // namespace stormer::rcss
