// The attack on the real rcssserver (integration; skipped where the server is not built): one
// client per player, the server's referee on. With noise off, every task's rows on the server
// sit beside the libsim ones, and every episode ends as in libsim run as the server's clients
// see it (LibsimViewAttackEngine: the policies decide on the fullstate's 6-digit numbers); the
// script (pass at once, then shoot) ends so against libsim's own run too. The reference engine
// itself, and the events a client reads from the play mode and the referee.
#include "rcss/transfer/attack_transfer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "libsim/geometry.h"
#include "libsim/step.h"
#include "rcss/server.h"
#include "tactics/attack_env.h"
#include "tactics/attack_eval.h"
#include "tests/rcss/server_skip.h"

namespace stormer::rcss {
namespace {

TEST(AttackTransfer, TheEventsAreReadFromThePlayModeAndTheReferee) {
  SeenWorld seen;
  seen.mode = sim::PlayMode::kPlayOn;
  sim::StepEvents e = ServerAttackEvents(sim::PlayMode::kPlayOn, seen, {});
  EXPECT_FALSE(e.goal_l || e.goal_r || e.ball_out || e.mode_changed);
  seen.mode = sim::PlayMode::kAfterGoalL;
  e = ServerAttackEvents(sim::PlayMode::kPlayOn, seen, {"goal_l_1"});
  EXPECT_TRUE(e.goal_l);
  EXPECT_TRUE(e.mode_changed);
  EXPECT_FALSE(e.goal_r);
  seen.mode = sim::PlayMode::kKickInR;
  e = ServerAttackEvents(sim::PlayMode::kPlayOn, seen, {"kick_in_r"});
  EXPECT_TRUE(e.ball_out);
  EXPECT_FALSE(e.goal_l);
  seen.mode = sim::PlayMode::kGoalKickR;
  EXPECT_TRUE(ServerAttackEvents(sim::PlayMode::kPlayOn, seen, {}).ball_out);
  seen.mode = sim::PlayMode::kPlayOn;  // a drop ball leaves play_on
  e = ServerAttackEvents(sim::PlayMode::kPlayOn, seen, {"drop_ball"});
  EXPECT_TRUE(e.drop_ball);
  EXPECT_FALSE(e.ball_out);
  EXPECT_FALSE(ServerAttackEvents(sim::PlayMode::kPlayOn, seen, {}).drop_ball);
  seen.mode = sim::PlayMode::kAfterGoalR;
  EXPECT_TRUE(ServerAttackEvents(sim::PlayMode::kPlayOn, seen, {}).goal_r);
}

// The reference the server's noise-free episodes are checked against: the physics runs on the
// exact world, bit for bit libsim's from the start as the trainer places it; the world the
// policies see is the fullstate's, every number as the server prints it.
TEST(AttackTransfer, TheLibsimReferenceStepsExactlyAndShowsTheFullstatesNumbers) {
  tactics::AttackEnv env = tactics::MakeAttackEnv("2v2", "v19", "");
  env.params.ball_rand = env.params.player_rand = env.params.kick_rand = 0.0;
  const sim::WorldState start = tactics::HeldOutAttackStart(env, 1, 0);
  LibsimViewAttackEngine engine(env.params);
  engine.Begin(start);
  sim::WorldState exact = start;
  for (int i = 0; i < exact.num_players; ++i) {
    sim::Player& p = exact.players[i];
    p.body = p.body_pending = TrainerPlacedBody(p.body);
  }
  sim::WorldState shown = start;
  const std::vector<sim::Command> commands = {sim::Command::Dash(100.0, 0.0),
                                              sim::Command::Turn(33.3), sim::Command::Dash(70.0),
                                              sim::Command::Dash(100.0, 45.0)};
  int rounded = 0;  // numbers the view shows other than they are
  for (int t = 0; t < 6; ++t) {
    SCOPED_TRACE(t);
    const sim::StepEvents a = engine.Step(&shown, commands);
    const sim::StepEvents b = sim::Step(env.params, &exact, commands);
    EXPECT_EQ(a.goal_l, b.goal_l);
    EXPECT_EQ(a.ball_out, b.ball_out);
    const sim::WorldState& e = engine.exact();
    EXPECT_EQ(shown.cycle, exact.cycle);
    EXPECT_EQ(shown.time, exact.time);
    EXPECT_EQ(e.ball.pos.x, exact.ball.pos.x);
    EXPECT_EQ(shown.ball.pos.x, ServerPrinted(exact.ball.pos.x));
    EXPECT_EQ(shown.ball.vel.y, ServerPrinted(exact.ball.vel.y));
    for (int i = 0; i < exact.num_players; ++i) {
      const sim::Player& x = exact.players[i];
      const sim::Player& s = shown.players[i];
      EXPECT_EQ(e.players[i].pos.x, x.pos.x) << i;
      EXPECT_EQ(e.players[i].vel.y, x.vel.y) << i;
      EXPECT_EQ(e.players[i].body, x.body) << i;
      EXPECT_EQ(s.pos.x, ServerPrinted(x.pos.x)) << i;
      EXPECT_EQ(s.pos.y, ServerPrinted(x.pos.y)) << i;
      EXPECT_EQ(s.vel.x, ServerPrinted(x.vel.x)) << i;
      EXPECT_EQ(s.stamina, ServerPrinted(x.stamina)) << i;
      EXPECT_EQ(s.body, sim::NormalizeAngle(sim::Deg2Rad(ServerPrinted(x.body * 180.0 / sim::kPi))))
          << i;
      rounded += s.pos.x != x.pos.x;
      rounded += s.body != x.body;
    }
  }
  EXPECT_GT(rounded, 0);
}

TEST(AttackTransfer, WithNoiseOffEveryTasksRowsOnTheServerEndAsInLibsim) {
  SKIP_WITHOUT_SERVER(binary);
  tactics::AttackBenchSettings settings;
  settings.tasks = {"2v1", "2v2", "3v2"};
  settings.defenders = {"chase"};
  settings.episodes = 3;
  ServerBenchSettings server;
  server.binary = binary;
  server.noise = false;
  int progress = 0;
  server.progress = [&](const std::string&, int, int) { ++progress; };
  std::vector<std::string> notes;
  const ServerAttackBenchReport report = RunAttackBenchmarkOnServer(settings, server, &notes);
  EXPECT_FALSE(report.stopped);
  int server_rows = 0, scripts = 0, played = 0;  // "learned" repeats a learner's episodes
  for (size_t i = 0; i < report.rows.size(); ++i) {
    const tactics::AttackBenchRow& row = report.rows[i];
    if (row.engine == "libsim") continue;
    ++server_rows;
    if (row.policy != "learned") ++played;
    ASSERT_EQ(row.engine, "rcssserver");
    ASSERT_GT(i, 0u);
    EXPECT_EQ(report.rows[i - 1].engine, "libsim");
    EXPECT_EQ(report.rows[i - 1].policy, row.policy);
    EXPECT_EQ(report.rows[i - 1].task, row.task);
    EXPECT_EQ(row.summary.n, 3);
    ASSERT_TRUE(row.agree.has_value() && row.random.has_value() && row.agree_exact.has_value());
    // against libsim as the clients see it, every episode ends as on the server
    EXPECT_EQ(*row.agree, 3) << row.task << " " << row.policy;
    EXPECT_EQ(*row.random, 0) << row.task << " " << row.policy;
    EXPECT_LE(*row.agree_exact, 3);
    if (row.policy == "script") {
      ++scripts;
      EXPECT_EQ(*row.agree_exact, 3) << row.task;
      EXPECT_EQ(row.summary.successes, report.rows[i - 1].summary.successes) << row.task;
    }
  }
  EXPECT_EQ(scripts, 3);
  EXPECT_GE(server_rows, 3 * 4);  // greedy, script, rules, ppq at least, per task
  EXPECT_EQ(progress, played * 3);
}

}  // namespace
}  // namespace stormer::rcss
