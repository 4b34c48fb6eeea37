// The protocol parsers on messages recorded from the real rcssserver 19.0.0
// (tests/rcss/fixtures/session_v19.txt: one "RECEIVER<TAB>MESSAGE" line per datagram, as received
// by players l1, l2, the goalie r1 and the trainer over five synch-mode cycles, noise off: the
// trainer places the ball and the players and sets play_on, l1 kicks, r1 dashes, l2 turns with a
// turn_neck, then r1 catches and l2 kicks at a ball out of its reach; last, a twelfth left player
// is refused). The server was started with the options of ../shared/rcssserver/README.md
// ("Run it the way a test should") and noise off.
#include "rcss/protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "libsim/step.h"
#include "rcss/server.h"

namespace stormer::rcss {
namespace {

struct Recorded {
  std::string who;
  std::string text;
};

std::vector<Recorded> Fixture() {
  std::ifstream in(std::string(STORMER_SOURCE_DIR) + "/tests/rcss/fixtures/session_v19.txt");
  std::vector<Recorded> out;
  std::string line;
  while (std::getline(in, line)) {
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) continue;
    out.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return out;
}

// The recorded messages of one receiver whose head is `head`.
std::vector<std::string> Messages(const std::vector<Recorded>& all, const std::string& who,
                                  const std::string& head) {
  std::vector<std::string> out;
  for (const Recorded& r : all) {
    if (r.who == who && r.text.rfind("(" + head + " ", 0) == 0) out.push_back(r.text);
  }
  return out;
}

// The parameters the recording server was started with that differ from its defaults.
const std::set<std::string>& CommandLineParams() {
  static const std::set<std::string> names = {"port",
                                              "coach_port",
                                              "olcoach_port",
                                              "synch_mode",
                                              "coach",
                                              "fullstate_l",
                                              "fullstate_r",
                                              "half_time",
                                              "use_offside",
                                              "auto_mode",
                                              "game_logging",
                                              "text_logging",
                                              "ball_rand",
                                              "player_rand",
                                              "kick_rand",
                                              "wind_none",
                                              "wind_force",
                                              "wind_rand",
                                              "allow_mult_default_type",
                                              "random_seed"};  // the server draws its own seed
  return names;
}

sim::Params FixtureParams(const std::vector<Recorded>& all, std::vector<std::string>* unknown) {
  sim::Params params;
  for (const char* head : {"server_param", "player_param"}) {
    const std::vector<std::string> m = Messages(all, "l1", head);
    EXPECT_EQ(m.size(), 1u) << head;
    if (m.empty()) continue;
    const sim::Sexp s = ParseMessage(m[0]);
    for (const std::string& u : ApplyParamMessage(s, &params)) unknown->push_back(u);
  }
  sim::ValidateParams(params);
  return params;
}

TEST(RcssProtocol, EveryRecordedMessageParses) {
  const std::vector<Recorded> all = Fixture();
  ASSERT_GT(all.size(), 100u) << "the fixture is missing";
  int parsed = 0;
  for (const Recorded& r : all) {
    if (r.text.empty()) continue;  // the server also sends empty datagrams
    EXPECT_NO_THROW(ParseMessage(r.text + std::string(1, '\0'))) << r.who << ": " << r.text;
    ++parsed;
  }
  EXPECT_GT(parsed, 100);
}

TEST(RcssProtocol, InitRepliesAndTheRefusal) {
  const std::vector<Recorded> all = Fixture();
  const PlayerInit l1 = ParsePlayerInit(ParseMessage(Messages(all, "l1", "init").at(0)));
  EXPECT_EQ(l1.side, sim::Side::kLeft);
  EXPECT_EQ(l1.unum, 1);
  EXPECT_EQ(l1.mode, sim::PlayMode::kBeforeKickOff);
  const PlayerInit r1 = ParsePlayerInit(ParseMessage(Messages(all, "r1", "init").at(0)));
  EXPECT_EQ(r1.side, sim::Side::kRight);
  EXPECT_EQ(r1.unum, 1);
  EXPECT_EQ(ParsePlayerInit(ParseMessage(Messages(all, "l2", "init").at(0))).unum, 2);
  const std::vector<std::string> refused = Messages(all, "refused", "error");
  ASSERT_EQ(refused.size(), 1u);
  try {
    ParsePlayerInit(ParseMessage(refused[0]));
    FAIL() << "no error";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(std::string(e.what()),
              "the server refused the player: no_more_player_or_goalie_or_illegal_client_version");
  }
}

TEST(RcssProtocol, TheServersParametersAreLibsimsDefaultsButForItsCommandLine) {
  const std::vector<Recorded> all = Fixture();
  std::vector<std::string> unknown;
  const sim::Params params = FixtureParams(all, &unknown);
  EXPECT_TRUE(unknown.empty()) << "libsim does not know " << unknown.size() << " parameters, e.g. "
                               << (unknown.empty() ? "" : unknown[0]);
  const sim::Params defaults;
  int same = 0;
  for (const sim::ParamInfo& info : sim::ParamTable()) {
    const std::string name(info.name);
    if (CommandLineParams().count(name) > 0) continue;
    EXPECT_EQ(sim::GetParam(params, name), sim::GetParam(defaults, name)) << name;
    ++same;
  }
  EXPECT_GT(same, 180);
  EXPECT_EQ(params.ball_rand, 0.0);
  EXPECT_EQ(params.kick_rand, 0.0);
  EXPECT_TRUE(params.synch_mode);
}

TEST(RcssProtocol, TheServersArgumentsSetTheParametersLibsimKnowsAndDifferencesAreNamed) {
  ServerOptions options;
  options.noise = false;
  const std::vector<std::string> args = ServerArguments(options, 6000, 6001, 6002);
  const sim::Params v19 = sim::LoadPreset("v19");
  const sim::Params p = WithServerArguments(v19, args);
  EXPECT_EQ(p.kick_rand, 0.0);
  EXPECT_EQ(p.player_rand, 0.0);
  EXPECT_TRUE(p.synch_mode);
  EXPECT_EQ(p.ball_decay, v19.ball_decay);
  const std::vector<std::string> d = sim::ParamDifferences(v19, p);
  EXPECT_FALSE(d.empty());
  bool kick_rand = false;
  for (const std::string& line : d)
    kick_rand |= line.rfind("kick_rand 0.10000000000000001 / 0", 0) == 0;
  EXPECT_TRUE(kick_rand) << d.size();
  EXPECT_TRUE(sim::ParamDifferences(p, p).empty());
  EXPECT_THROW(WithServerArguments(v19, {"server::ball_decay=2.5"}), ServerError);
  // names libsim does not know (and arguments that are not parameters) are left to the server
  EXPECT_TRUE(
      sim::ParamDifferences(WithServerArguments(v19, {"server::no_such=1", "-x"}), v19).empty());
}

TEST(RcssProtocol, PlayerTypesAreReadTypeZeroExactly) {
  const std::vector<Recorded> all = Fixture();
  std::vector<std::string> unknown;
  const sim::Params params = FixtureParams(all, &unknown);
  const std::vector<std::string> types = Messages(all, "l1", "player_type");
  ASSERT_EQ(types.size(), static_cast<size_t>(params.player_types));
  for (size_t i = 0; i < types.size(); ++i) {
    int id = -1;
    const sim::PlayerType t = ParsePlayerType(ParseMessage(types[i]), params, &id);
    EXPECT_EQ(id, static_cast<int>(i));
    if (i == 0) {
      EXPECT_EQ(t, sim::DefaultPlayerType(params));
    }
    if (i == 1) {  // printed with 6 significant digits
      EXPECT_EQ(t.player_decay, 0.454583);
      EXPECT_EQ(t.kickable_margin, 0.756204);
    }
  }
}

TEST(RcssProtocol, FullStateAndSeeGlobalAgreeAndFlagsAreRead) {
  const std::vector<Recorded> all = Fixture();
  const std::vector<std::string> fs = Messages(all, "l1", "fullstate");
  const std::vector<std::string> sg = Messages(all, "trainer", "see_global");
  ASSERT_GE(fs.size(), 5u);
  ASSERT_GE(sg.size(), 4u);
  std::map<int, SeenWorld> by_time;
  for (const std::string& m : fs) {
    const SeenWorld w = ParseFullState(ParseMessage(m));
    by_time[w.time] = w;
  }
  const SeenWorld& two = by_time.at(2);
  EXPECT_EQ(two.mode, sim::PlayMode::kPlayOn);
  EXPECT_TRUE(two.has_score);
  EXPECT_EQ(two.ball_pos.x, 11.2463);
  EXPECT_EQ(two.ball_vel.x, 1.17156);
  ASSERT_EQ(two.players.size(), 3u);
  EXPECT_EQ(two.players[0].action, 'k');  // l1 kicked in the step that made cycle 2
  EXPECT_EQ(two.players[2].side, sim::Side::kRight);
  EXPECT_TRUE(two.players[2].goalie);
  EXPECT_EQ(two.players[2].stamina, 7985.0);
  EXPECT_EQ(two.players[2].capacity, 130555.0);
  EXPECT_EQ(two.players[1].body_deg, 120.0);
  EXPECT_EQ(two.players[1].neck_deg, 20.0);
  EXPECT_EQ(by_time.at(0).mode, sim::PlayMode::kBeforeKickOff);
  int compared = 0;
  for (const std::string& m : sg) {
    const SeenWorld g = ParseSeeGlobal(ParseMessage(m), "TL");
    SCOPED_TRACE(m);
    if (by_time.count(g.time) == 0) continue;  // l1's last fullstate was not recorded
    ++compared;
    const SeenWorld& f = by_time.at(g.time);
    EXPECT_EQ(g.ball_pos.x, f.ball_pos.x);
    EXPECT_EQ(g.ball_vel.x, f.ball_vel.x);
    ASSERT_EQ(g.players.size(), f.players.size());
    for (const SeenPlayer& p : g.players) {
      bool found = false;
      for (const SeenPlayer& q : f.players) {
        if (q.side != p.side || q.unum != p.unum) continue;
        found = true;
        EXPECT_EQ(p.pos.x, q.pos.x);
        EXPECT_EQ(p.pos.y, q.pos.y);
        EXPECT_EQ(p.goalie, q.goalie);
        EXPECT_EQ(p.action, q.action);
      }
      EXPECT_TRUE(found) << p.team << " " << p.unum;
    }
  }
  EXPECT_GE(compared, 3);
}

TEST(RcssProtocol, ServerPrintedHasTheStreamsSixSignificantDigits) {
  EXPECT_EQ(ServerPrinted(12.3456789), 12.3457);
  EXPECT_EQ(ServerPrinted(-0.000123456789), -0.000123457);
  EXPECT_EQ(ServerPrinted(130555.4), 130555.0);
  EXPECT_EQ(ServerPrinted(1234567.0), 1.23457e6);
  EXPECT_EQ(ServerPrinted(0.5), 0.5);
}

// A client's world written back as the server would send it gives the server's own numbers:
// every recorded fullstate, read into a world (UpdateWorld), is ServerFullState of that world.
TEST(RcssProtocol, ServerFullStateOfTheSeenWorldIsTheRecordedFullstate) {
  const std::vector<Recorded> all = Fixture();
  std::vector<std::string> unknown;
  const sim::Params params = FixtureParams(all, &unknown);
  int compared = 0;
  for (const std::string& m : Messages(all, "l1", "fullstate")) {
    SCOPED_TRACE(m);
    const SeenWorld recorded = ParseFullState(ParseMessage(m));
    if (recorded.players.size() != 3) continue;  // before every player had connected
    sim::WorldState world = sim::MakeWorld(params, 1);
    world.AddPlayer(params, sim::Side::kLeft, 1, {});
    world.AddPlayer(params, sim::Side::kLeft, 2, {});
    const int goalie = world.AddPlayer(params, sim::Side::kRight, 1, {});
    world.players[goalie].goalie = true;
    UpdateWorld(recorded, &world);
    const SeenWorld w = ServerFullState(world);
    EXPECT_EQ(w.time, recorded.time);
    EXPECT_EQ(w.mode, recorded.mode);
    EXPECT_EQ(w.score_l, recorded.score_l);
    EXPECT_EQ(w.ball_pos.x, recorded.ball_pos.x);
    EXPECT_EQ(w.ball_pos.y, recorded.ball_pos.y);
    EXPECT_EQ(w.ball_vel.x, recorded.ball_vel.x);
    EXPECT_EQ(w.ball_vel.y, recorded.ball_vel.y);
    ASSERT_EQ(w.players.size(), recorded.players.size());
    for (size_t i = 0; i < w.players.size(); ++i) {
      const SeenPlayer& p = w.players[i];
      const SeenPlayer& r = recorded.players[i];
      EXPECT_EQ(p.side, r.side);
      EXPECT_EQ(p.unum, r.unum);
      EXPECT_EQ(p.goalie, r.goalie);
      EXPECT_EQ(p.pos.x, r.pos.x) << i;
      EXPECT_EQ(p.pos.y, r.pos.y) << i;
      EXPECT_EQ(p.vel.x, r.vel.x) << i;
      EXPECT_EQ(p.vel.y, r.vel.y) << i;
      EXPECT_EQ(p.body_deg, r.body_deg) << i;
      EXPECT_EQ(p.neck_deg, r.neck_deg) << i;
      EXPECT_EQ(p.stamina, r.stamina) << i;
      EXPECT_EQ(p.effort, r.effort) << i;
      EXPECT_EQ(p.recovery, r.recovery) << i;
      EXPECT_EQ(p.capacity, r.capacity) << i;
    }
    ++compared;
  }
  EXPECT_GE(compared, 4);
}

// The trainer places a body angle in degrees, which the server turns back into radians with
// its own factor: the angle it holds is within a bit of the one sent, and not always equal.
TEST(RcssProtocol, TheTrainerPlacedBodyIsTheServersConversionOfTheDegreesSent) {
  int differ = 0;
  for (int i = -1000; i <= 1000; ++i) {
    const double body = sim::kPi * i / 1000.0;
    const double placed = TrainerPlacedBody(body);
    EXPECT_LE(std::fabs(placed - body), 4.0 * std::numeric_limits<double>::epsilon());
    differ += placed != body;
  }
  EXPECT_GT(differ, 0);
}

// The whole path on the server's own numbers: the fullstate of cycle 1 as a libsim world,
// stepped with the commands the players sent, gives the server's fullstate of cycle 2 (within
// its print precision: 6 significant digits).
TEST(RcssProtocol, OneLibsimStepFromTheServersWorldGivesItsNextWorld) {
  const std::vector<Recorded> all = Fixture();
  std::vector<std::string> unknown;
  const sim::Params params = FixtureParams(all, &unknown);
  std::map<int, SeenWorld> by_time;
  for (const std::string& m : Messages(all, "l1", "fullstate")) {
    const SeenWorld w = ParseFullState(ParseMessage(m));
    by_time[w.time] = w;
  }
  sim::WorldState world = sim::MakeWorld(params, 1);
  world.AddPlayer(params, sim::Side::kLeft, 1, {});
  world.AddPlayer(params, sim::Side::kLeft, 2, {});
  const int goalie = world.AddPlayer(params, sim::Side::kRight, 1, {});
  world.players[goalie].goalie = true;
  UpdateWorld(by_time.at(1), &world);
  EXPECT_EQ(world.time, 1);
  EXPECT_EQ(world.players[1].body, sim::Deg2Rad(90.0));
  std::string error;
  const std::vector<sim::Command> commands = {*sim::ParseCommand("(kick 50 0)", &error),
                                              *sim::ParseCommand("(turn 30)(turn_neck 20)", &error),
                                              *sim::ParseCommand("(dash 60 0)", &error)};
  sim::Step(params, &world, commands);
  const SeenWorld& next = by_time.at(2);
  auto near = [](double a, double b) {
    return std::fabs(a - b) <= 1e-5 * std::max(1.0, std::fabs(b));
  };
  EXPECT_TRUE(near(world.ball.pos.x, next.ball_pos.x)) << world.ball.pos.x;
  EXPECT_TRUE(near(world.ball.vel.x, next.ball_vel.x)) << world.ball.vel.x;
  for (int i = 0; i < 3; ++i) {
    const sim::Player& p = world.players[i];
    const SeenPlayer& s = next.players[i];
    EXPECT_TRUE(near(p.pos.x, s.pos.x)) << i << ": " << p.pos.x << " vs " << s.pos.x;
    EXPECT_TRUE(near(p.vel.x, s.vel.x)) << i << ": " << p.vel.x << " vs " << s.vel.x;
    EXPECT_TRUE(near(sim::Rad2Deg(p.body), s.body_deg)) << i;
    EXPECT_TRUE(near(sim::Rad2Deg(p.neck), s.neck_deg)) << i;
    EXPECT_TRUE(near(p.stamina, s.stamina)) << i << ": " << p.stamina << " vs " << s.stamina;
  }
}

TEST(RcssProtocol, WhatTheServerMustNotSendIsAOneLineError) {
  const std::vector<std::string> bad = {
      "(fullstate 3 (pmode play_on) ((b) 1 2 3)",  // unclosed
      "(fullstate 3 (pmode no_such_mode) ((b) 1 2 3 4))",
      "(fullstate x (pmode play_on))",
      "(fullstate 3 ((b) 1 2 3 4))",  // no pmode
      "(fullstate 3 (pmode play_on) ((b) 1 2 3 nan))",
      "(fullstate 3 (pmode play_on) ((p x 1 0) 1 2 3 4 5 6))",
      "(fullstate 3 (pmode play_on) ((p l 1 0) 1 2 3 4 5 6 z))",
      "(see_global 3 ((p TL 1) 1 2 3 4 5 6) ((b) 0 0 0 0))",  // team not quoted
      "(see_global 3 ((g l) -52.5 0))",                       // no ball
      "(init l 12 before_kick_off)",
      "(think) (think)",
  };
  for (const std::string& text : bad) {
    try {
      const sim::Sexp m = ParseMessage(text);
      if (m.head() == "fullstate") ParseFullState(m);
      if (m.head() == "see_global") ParseSeeGlobal(m, "TL");
      if (m.head() == "init") ParsePlayerInit(m);
      ADD_FAILURE() << "no error for " << text;
    } catch (const ProtocolError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_LT(what.size(), 300u) << what;
    }
  }
  sim::Params params;
  EXPECT_THROW(ApplyParamMessage(ParseMessage("(server_param (ball_decay 5))"), &params),
               ProtocolError);
  EXPECT_THROW(ApplyParamMessage(ParseMessage("(server_param (ball_decay x))"), &params),
               ProtocolError);
  EXPECT_EQ(params.ball_decay, sim::Params().ball_decay);  // unchanged
  EXPECT_EQ(
      ApplyParamMessage(ParseMessage("(server_param (a_new_one 1)(ball_decay 0.9))"), &params),
      std::vector<std::string>{"a_new_one"});
  EXPECT_EQ(params.ball_decay, 0.9);
  sim::WorldState world;
  world.AddPlayer(params, sim::Side::kLeft, 3, {});
  try {
    UpdateWorld(ParseFullState(ParseMessage("(fullstate 7 (pmode play_on) ((b) 0 0 0 0))")),
                &world);
    FAIL() << "no error";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(std::string(e.what()), "cycle 7: player l3 is not in the server's world");
  }
}

TEST(RcssProtocol, CommandsAreWrittenExactly) {
  EXPECT_EQ(TrainerMoveBall({10, 5}, {0, 0}), "(move (ball) 10 5 0 0 0)");
  EXPECT_EQ(TrainerMovePlayer("TL", 1, {9.4, 5}, 0, {0, 0}),
            "(move (player TL 1) 9.4000000000000004 5 0 0 0)");
  EXPECT_EQ(std::stod(ExactNumber(0.1)), 0.1);
  EXPECT_EQ(std::stod(ExactNumber(-1.0 / 3.0)), -1.0 / 3.0);
  EXPECT_EQ(TrainerChangeMode(sim::PlayMode::kPlayOn), "(change_mode play_on)");
  EXPECT_EQ(TrainerChangePlayerType("TR", 2, 7), "(change_player_type TR 2 7)");
  EXPECT_EQ(PlayerInitCommand("TL", false), "(init TL (version 19))");
  EXPECT_EQ(PlayerInitCommand("TR", true), "(init TR (version 19) (goalie))");
  const sim::Command kick = sim::Command::Kick(1.0 / 3.0, -45.5);
  std::string error;
  EXPECT_EQ(sim::ParseCommand(PlayerCommand(kick), &error)->power, kick.power);
  EXPECT_EQ(Done(), "(done)");
}

}  // namespace
}  // namespace stormer::rcss
