// Against the real rcssserver 19 (integration): runs only where the server is built
// (scripts/rcssserver.sh: build/rcssserver/) or RCSS_SERVER names it; skipped with a message
// otherwise. Each test starts its own server on free ports.
#include "rcss/server.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "libsim/step.h"
#include "rcss/protocol.h"
#include "rcss/session.h"
#include "tests/rcss/server_skip.h"

namespace stormer::rcss {
namespace {

bool Near(double a, double b) { return std::fabs(a - b) <= 1e-5 * std::max(1.0, std::fabs(b)); }

TEST(RcssServer, AKickOnTheServerIsTheKickInLibsimCycleByCycle) {
  SKIP_WITHOUT_SERVER(binary);
  ServerOptions options;
  options.binary = binary;
  options.noise = false;
  ServerProcess server = ServerProcess::Start(options);
  Session session(&server);
  const int p = session.AddPlayer(sim::Side::kLeft, false);
  EXPECT_TRUE(session.unknown_params().empty());
  session.Start();
  const sim::Params& params = session.params();
  EXPECT_EQ(params.kick_rand, 0.0);
  EXPECT_EQ(session.types().size(), static_cast<size_t>(params.player_types));
  Cycle c = session.AwaitCycle();
  // the trainer sets the start exactly; the player kicks from it in the same think phase
  sim::WorldState world = sim::MakeWorld(params, 1);
  world.AddPlayer(params, sim::Side::kLeft, 1, {10.0, 5.0}, sim::Deg2Rad(30.0));
  world.ball.pos = {10.55, 5.2};
  world.ball.vel = {0.3, -0.1};
  session.Trainer(TrainerMoveBall(world.ball.pos, world.ball.vel));
  session.Trainer(TrainerMovePlayer(session.team(sim::Side::kLeft), 1, world.players[0].pos, 30.0,
                                    world.players[0].vel));
  session.Trainer("(recover)");
  for (int t = 0; t < 12; ++t) {
    const sim::Command command =
        t == 0 ? sim::Command::Kick(80.0, -20.0)
               : (t % 3 == 1 ? sim::Command::Dash(60.0, 0.0) : sim::Command::Turn(15.0));
    session.Send(p, command);
    session.Done();
    const sim::Command one[1] = {command};
    sim::Step(params, &world, one);
    c = session.AwaitCycle();
    SCOPED_TRACE("cycle " + std::to_string(t + 1));
    const SeenWorld& fs = c.fullstate[0];
    EXPECT_TRUE(Near(world.ball.pos.x, fs.ball_pos.x)) << world.ball.pos.x << " " << fs.ball_pos.x;
    EXPECT_TRUE(Near(world.ball.pos.y, fs.ball_pos.y)) << world.ball.pos.y << " " << fs.ball_pos.y;
    EXPECT_TRUE(Near(world.ball.vel.x, fs.ball_vel.x));
    ASSERT_EQ(fs.players.size(), 1u);
    EXPECT_TRUE(Near(world.players[0].pos.x, fs.players[0].pos.x));
    EXPECT_TRUE(Near(world.players[0].pos.y, fs.players[0].pos.y));
    EXPECT_TRUE(Near(sim::Rad2Deg(world.players[0].body), fs.players[0].body_deg))
        << sim::Rad2Deg(world.players[0].body) << " " << fs.players[0].body_deg;
    EXPECT_TRUE(Near(world.players[0].stamina, fs.players[0].stamina));
    ASSERT_TRUE(c.global.has_value());
    EXPECT_EQ(c.global->ball_pos.x, fs.ball_pos.x);
    // libsim continues from the server's numbers (as a client would)
    UpdateWorld(fs, &world);
  }
  EXPECT_TRUE(server.Alive());
}

TEST(RcssServer, AMissingServerIsAOneLineErrorThatSaysHowToGetIt) {
  ServerOptions options;
  options.binary = "";
  try {
    ServerProcess::Start(options);
    FAIL() << "no error";
  } catch (const ServerError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scripts/rcssserver.sh"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
  options.binary = "/nonexistent/rcssserver";
  EXPECT_THROW(ServerProcess::Start(options), ServerError);
}

TEST(RcssServer, AServerThatDiesOrHangsIsAnErrorNeverAHang) {
  SKIP_WITHOUT_SERVER(binary);
  ServerOptions options;
  options.binary = binary;
  {
    ServerProcess server = ServerProcess::Start(options);
    Session::Settings settings;
    settings.timeout_ms = 1500;
    Session session(&server, settings);
    session.AddPlayer(sim::Side::kLeft, false);
    session.Start();
    session.AwaitCycle();
    ::kill(server.pid(), SIGKILL);
    session.Done();
    const auto start = std::chrono::steady_clock::now();
    try {
      session.AwaitCycle();
      FAIL() << "no error";
    } catch (const ServerError& e) {
      EXPECT_NE(std::string(e.what()).find("killed by signal 9"), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  }
  {
    ServerProcess server = ServerProcess::Start(options);
    Session::Settings settings;
    settings.timeout_ms = 1000;
    Session session(&server, settings);
    session.AddPlayer(sim::Side::kLeft, false);
    session.Start();
    session.AwaitCycle();
    ::kill(server.pid(), SIGSTOP);  // alive, but silent
    session.Done();
    try {
      session.AwaitCycle();
      FAIL() << "no error";
    } catch (const ServerError& e) {
      EXPECT_NE(std::string(e.what()).find("stopped answering"), std::string::npos) << e.what();
    }
    ::kill(server.pid(), SIGCONT);
  }
}

TEST(RcssServer, ARelativeBinaryPathStartsTheServerAndItReportsThePresetsPhysics) {
  SKIP_WITHOUT_SERVER(binary);
  ServerOptions options;
  // The server runs in its own folder: a path relative to ours must still name it.
  options.binary = std::filesystem::relative(binary).string();
  options.noise = false;
  ServerProcess server = ServerProcess::Start(options);
  Session session(&server);
  session.AddPlayer(sim::Side::kLeft, false);
  // What the server says it runs is v19 as its arguments change it, parameter for parameter.
  const sim::Params expected = WithServerArguments(sim::LoadPreset("v19"), server.arguments());
  EXPECT_EQ(expected.kick_rand, 0.0);
  EXPECT_EQ(sim::ParamDifferences(expected, session.params()), std::vector<std::string>());
  EXPECT_FALSE(sim::ParamDifferences(sim::LoadPreset("v19"), session.params()).empty());
}

TEST(RcssServer, AnIdleSessionLetsTheServerRunOnAndResumesInStep) {
  SKIP_WITHOUT_SERVER(binary);
  testing::TwoPlayerServer two(binary, /*noise=*/true);
  Session& session = two.session;
  const int t0 = session.AwaitCycle().time;
  for (int round = 0; round < 2; ++round) {
    // longer than the server waits for an answer (1.25 s): without Idle it would step on alone
    session.Idle();
    std::this_thread::sleep_for(std::chrono::milliseconds(3000));
    const Cycle c = session.AwaitCycle();
    EXPECT_GT(c.time, t0 + 20 * (round + 1)) << "the server's clock ran on";
    session.Trainer(TrainerMoveBall({1.0, 2.0}, {0.0, 0.0}));
    session.Done();
    const Cycle next = session.AwaitCycle();
    EXPECT_EQ(next.time, c.time + 1);
    ASSERT_EQ(next.fullstate.size(), 2u);
    EXPECT_NEAR(next.fullstate[0].ball_pos.x, 1.0, 1e-4);
  }
  EXPECT_TRUE(two.server.Alive());
}

}  // namespace
}  // namespace stormer::rcss
