// The skill benchmark on the real rcssserver (integration; skipped where the server is not
// built): every move's shipped net and baseline, a few held-out starts each, with noise off:
// every server row sits beside its libsim row and every episode ends as in libsim. And a start
// placed where the last episode left a player is placed exactly (the server pushes overlapping
// objects apart at each trainer move).
#include "rcss/transfer/skill_transfer.h"

#include <gtest/gtest.h>

#include <string>

#include "rcss/server.h"
#include "rcss/session.h"
#include "rcss/transfer/move_transfer.h"
#include "skills/skill_table.h"
#include "tests/rcss/server_skip.h"

namespace stormer::rcss {
namespace {

TEST(SkillTransfer, WithNoiseOffEveryMovesRowsOnTheServerEndAsInLibsim) {
  SKIP_WITHOUT_SERVER(binary);
  skills::SkillBenchSettings settings;
  settings.presets = {"v19"};
  settings.episodes = 6;
  ServerBenchSettings server;
  server.binary = binary;
  server.noise = false;
  int progress = 0;
  server.progress = [&](const std::string&, int, int) { ++progress; };
  const ServerSkillBenchReport report =
      RunSkillBenchmarkOnServer(skills::AllSkills(), settings, server);
  ASSERT_EQ(report.skills.size(), skills::AllSkills().size());
  EXPECT_FALSE(report.stopped);
  int server_rows = 0;
  for (const skills::SkillBenchReport& r : report.skills) {
    for (size_t i = 0; i < r.rows.size(); ++i) {
      const skills::SkillBenchRow& row = r.rows[i];
      if (row.engine == "libsim") continue;
      ++server_rows;
      ASSERT_EQ(row.engine, "rcssserver");
      ASSERT_GT(i, 0u);
      const skills::SkillBenchRow& sim_row = r.rows[i - 1];
      EXPECT_EQ(sim_row.engine, "libsim");
      EXPECT_EQ(sim_row.policy, row.policy);
      EXPECT_EQ(row.summary.n, 6) << row.task;
      ASSERT_TRUE(row.agree.has_value());
      EXPECT_EQ(*row.agree, 6) << row.task << " " << row.policy;
      EXPECT_EQ(row.summary.successes, sim_row.summary.successes) << row.task << " " << row.policy;
    }
  }
  EXPECT_EQ(server_rows, 2 * 10);  // 10 tasks (4 kick classes, 2 stop-ball variants), 2 policies
  EXPECT_EQ(progress, server_rows * 6);
}

TEST(SkillTransfer, AStartIsPlacedExactlyWhereTheLastEpisodeLeftAPlayer) {
  SKIP_WITHOUT_SERVER(binary);
  testing::TwoPlayerServer two(binary, /*noise=*/false);
  Session& session = two.session;
  const sim::Params& params = session.params();
  ServerMoveEngine engine(&session);
  sim::WorldState w = sim::MakeWorld(params, 1);
  w.AddPlayer(params, sim::Side::kLeft, 1, {10.0, 10.0}, 0.0);
  w.AddPlayer(params, sim::Side::kRight, 1, {0.0, 0.0}, 0.0);
  skills::MoveCycle first;
  first.player = &w.players[0];
  first.second = &w.players[1];
  first.ball.pos = {20.0, 20.0};
  first.num_commands = 2;
  sim::WorldState after;
  sim::StepEvents events;
  engine.Begin(first);
  engine.Step(first, &after, &events);
  EXPECT_NEAR(after.players[1].pos.x, 0.0, 1e-4);
  engine.Pause();
  // the next start puts l1 where r1 stands, and the ball where l1 stood
  sim::Player p = w.players[0], q = w.players[1];
  p.pos = {0.1, 0.05};
  q.pos = {-5.0, 3.0};
  skills::MoveCycle next = first;
  next.player = &p;
  next.second = &q;
  next.ball.pos = {10.0, 10.0};
  engine.Begin(next);
  engine.Step(next, &after, &events);
  EXPECT_NEAR(after.players[0].pos.x, 0.1, 1e-4);
  EXPECT_NEAR(after.players[0].pos.y, 0.05, 1e-4);
  EXPECT_NEAR(after.players[1].pos.x, -5.0, 1e-4);
  EXPECT_NEAR(after.ball.pos.x, 10.0, 1e-4);
  EXPECT_NEAR(after.ball.pos.y, 10.0, 1e-4);
}

}  // namespace
}  // namespace stormer::rcss
