// The attack on the real rcssserver (integration; skipped where the server is not built): one
// client per player, the server's referee on. With noise off, every task's rows on the server
// sit beside the libsim ones, and an episode ends as in libsim unless libsim's run separated
// coincident objects at a random angle (the server draws its own angle there); the script (pass
// at once, then shoot) never has such a collision, so all of its episodes agree. And the events
// a client reads from the play mode and the referee.
#include "rcss/transfer/attack_transfer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rcss/server.h"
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
  EXPECT_TRUE(ServerAttackEvents(sim::PlayMode::kPlayOn, seen, {"drop_ball"}).ball_out);
  seen.mode = sim::PlayMode::kAfterGoalR;
  EXPECT_TRUE(ServerAttackEvents(sim::PlayMode::kPlayOn, seen, {}).goal_r);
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
    ASSERT_TRUE(row.agree.has_value() && row.random.has_value());
    EXPECT_LE(*row.agree + *row.random, 3);
    if (row.policy == "script") {
      ++scripts;
      EXPECT_EQ(*row.agree, 3) << row.task;
      EXPECT_EQ(row.summary.successes, report.rows[i - 1].summary.successes) << row.task;
    }
  }
  EXPECT_EQ(scripts, 3);
  EXPECT_GE(server_rows, 3 * 4);  // greedy, script, rules, ppq at least, per task
  EXPECT_EQ(progress, played * 3);
}

}  // namespace
}  // namespace stormer::rcss
