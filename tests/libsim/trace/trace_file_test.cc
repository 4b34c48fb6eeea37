// Tests of libsim/trace/trace_file: parsing traces files (every error path names the file and
// line), the parameter and player-type builders, the referee switch, the start score and the
// exact start state.
#include "libsim/trace/trace_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace stormer::sim::trace {
namespace {

// A small valid episode: l1 at rest kicks a ball 0.5 m ahead; two records.
// clang-format off
std::string SmallEpisode() {
  return R"json({"name": "tiny", "category": "single_kick", "split": "test", "run": "A",
 "noise": false,
 "params": {"ball_decay": 0.94, "kick_rand": 0, "ball_rand": 0, "player_rand": 0,
            "wind_none": 1, "coach": 1, "coach_w_referee": 0, "half_time": -1},
 "player_type_0": {"player_size": 0.3, "kick_rand": 0, "effort_max": 1},
 "initial": {"server_time": 40,
   "ball": {"pos": [0.5, 0.0], "vel": [0.0, 0.0]},
   "players": [{"side": "l", "unum": 1, "type": 0, "pos": [0.0, 0.0], "vel": [0.1, -0.2],
                "body": 90.0, "neck": -30.0, "stamina": 7000.5, "effort": 0.9,
                "recovery": 0.8, "capacity": 120000.0}]},
 "steps": [
   {"t": 1, "server_time": 41, "pmode": "play_on", "commands": {"l1": "(kick 100 0)"},
    "ball": {"pos": [3.08911, 0.0], "vel": [2.43376, 0.0]},
    "players": [{"side": "l", "unum": 1, "type": 0, "pos": [0.0, 0.0], "vel": [0.0, 0.0],
                 "body": 90.0, "neck": -30.0, "stamina": 7045.5, "effort": 0.9,
                 "recovery": 0.8, "capacity": 119955.0, "state": 3, "fs_flags": "k"}]},
   {"t": 2, "server_time": 42, "pmode": "play_on", "commands": {},
    "ball": {"pos": [5.52287, 0.0], "vel": [2.28774, 0.0]},
    "players": [{"side": "l", "unum": 1, "type": 0, "pos": [0.0, 0.0], "vel": [0.0, 0.0],
                 "body": 90.0, "neck": -30.0, "stamina": 7090.5, "effort": 0.9,
                 "recovery": 0.8, "capacity": 119910.0, "state": 1}],
    "score": [2, 1]}],
 "referee": [{"t": 0, "server_time": 40, "msg": "play_on"}]})json";
}
// clang-format on

// One line per episode, as in a traces file.
std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  return text;
}

// The small episode as a JSON value, to break one thing at a time.
nlohmann::json Small() { return nlohmann::json::parse(SmallEpisode()); }

// A JSON value as one traces-file line.
std::string Line(const nlohmann::json& j) { return j.dump(); }

std::string WriteTemp(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

// The TraceError message of reading `content` as file `name`.
std::string ReadError(const std::string& name, const std::string& content) {
  const std::string path = WriteTemp(name, content);
  std::string msg;
  try {
    ReadTraceFile(path);
    ADD_FAILURE() << "no TraceError for " << name;
  } catch (const TraceError& e) {
    // The message relative to the temp directory, so expectations read "NAME:LINE: ...".
    msg = e.what();
    if (msg.rfind(path, 0) == 0) msg = name + msg.substr(path.size());
  }
  std::remove(path.c_str());
  return msg;
}

TEST(TraceFileTest, ParsesEveryField) {
  const TraceEpisode ep = ParseEpisode(SmallEpisode(), "mem.jsonl", 7);
  EXPECT_EQ(ep.file, "mem.jsonl");
  EXPECT_EQ(ep.line, 7);
  EXPECT_EQ(ep.Where(), "mem.jsonl:7");
  EXPECT_EQ(ep.name, "tiny");
  EXPECT_EQ(ep.category, "single_kick");
  EXPECT_EQ(ep.split, "test");
  EXPECT_EQ(ep.run, "A");
  EXPECT_FALSE(ep.noise);
  EXPECT_EQ(ep.repeat, -1);
  ASSERT_EQ(ep.params.size(), 8u);
  EXPECT_EQ(ep.params[0].first, "ball_decay");
  EXPECT_EQ(ep.params[0].second, "0.93999999999999995");  // 17 digits, reads back exactly
  EXPECT_EQ(ep.params[4].first, "half_time");             // in name order
  EXPECT_EQ(ep.params[4].second, "-1");
  EXPECT_EQ(ep.params[7].first, "wind_none");
  EXPECT_EQ(ep.params[7].second, "1");
  ASSERT_EQ(ep.player_type_0.size(), 3u);
  EXPECT_EQ(ep.initial_server_time, 40);
  EXPECT_EQ(ep.initial_ball.pos.x, 0.5);
  ASSERT_EQ(ep.initial_players.size(), 1u);
  const TracePlayer& p = ep.initial_players[0];
  EXPECT_EQ(p.side, Side::kLeft);
  EXPECT_EQ(p.unum, 1);
  EXPECT_EQ(p.vel.y, -0.2);
  EXPECT_EQ(p.body, 90.0);
  EXPECT_EQ(p.neck, -30.0);
  EXPECT_EQ(p.stamina, 7000.5);
  EXPECT_FALSE(p.state.has_value());
  ASSERT_EQ(ep.steps.size(), 2u);
  const TraceStep& s1 = ep.steps[0];
  EXPECT_EQ(s1.t, 1);
  EXPECT_EQ(s1.server_time, 41);
  EXPECT_EQ(s1.mode, PlayMode::kPlayOn);
  ASSERT_EQ(s1.commands.size(), 1u);
  EXPECT_EQ(s1.commands[0].player, "l1");
  EXPECT_EQ(s1.commands[0].player_index, 0);
  EXPECT_EQ(s1.commands[0].text, "(kick 100 0)");
  EXPECT_EQ(s1.commands[0].command.type, CommandType::kKick);
  EXPECT_EQ(s1.commands[0].command.power, 100.0);
  ASSERT_TRUE(s1.players[0].state.has_value());
  EXPECT_EQ(*s1.players[0].state, 3u);
  EXPECT_EQ(s1.players[0].fs_flags, "k");
  EXPECT_EQ(s1.score_l, 0);
  EXPECT_EQ(ep.steps[1].score_l, 2);
  EXPECT_EQ(ep.steps[1].score_r, 1);
  ASSERT_EQ(ep.referee.size(), 1u);
  EXPECT_EQ(ep.referee[0].msg, "play_on");
}

TEST(TraceFileTest, ReadsFileSkippingBlankLines) {
  const std::string path =
      WriteTemp("two.jsonl", OneLine(SmallEpisode()) + "\n\n" + OneLine(SmallEpisode()) + "\r\n");
  const auto eps = ReadTraceFile(path);
  std::remove(path.c_str());
  ASSERT_EQ(eps.size(), 2u);
  EXPECT_EQ(eps[0].line, 1);
  EXPECT_EQ(eps[1].line, 3);
}

TEST(TraceFileTest, AByteOrderMarkAtTheStartIsSkipped) {
  // Some editors start a UTF-8 file with EF BB BF; CRLF line ends keep working with it.
  const std::string path = WriteTemp("bom.jsonl", "\xEF\xBB\xBF" + OneLine(SmallEpisode()) +
                                                      "\r\n" + OneLine(SmallEpisode()) + "\r\n");
  const auto eps = ReadTraceFile(path);
  std::remove(path.c_str());
  ASSERT_EQ(eps.size(), 2u);
  EXPECT_EQ(eps[0].name, "tiny");
  EXPECT_EQ(eps[1].line, 2);
}

TEST(TraceFileTest, DevicesAndPipesAreRefusedWithoutReading) {
  // /dev/zero never ends and a pipe without a writer never answers: both refused at once.
  for (const std::string& path : {std::string("/dev/zero"), ::testing::TempDir()}) {
    try {
      ReadTraceFile(path);
      ADD_FAILURE() << path;
    } catch (const TraceError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": is a ", 0), 0u) << e.what();
    }
  }
  const std::string fifo = ::testing::TempDir() + "/traces_fifo.jsonl";
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    ReadTraceFile(fifo);
    ADD_FAILURE() << "a FIFO was read";
  } catch (const TraceError& e) {
    EXPECT_EQ(std::string(e.what()), fifo + ": is a named pipe (FIFO), not a regular file");
  }
  std::remove(fifo.c_str());
}

TEST(TraceFileTest, BrokenJsonLineNamesFileAndLine) {
  const std::string good = OneLine(SmallEpisode());
  const std::string msg =
      ReadError("broken.jsonl", good + "\n" + good + "\n{\"name\": \"x\", oops\n");
  EXPECT_NE(msg.find("broken.jsonl:3: invalid JSON"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
}

TEST(TraceFileTest, NumberOverflowingADoubleNamesFileAndLine) {
  const std::string good = OneLine(SmallEpisode());
  const std::string msg = ReadError("big.jsonl", good + "\n{\"name\": \"x\", \"v\": 1e999}\n");
  EXPECT_NE(msg.find("big.jsonl:2: invalid JSON"), std::string::npos) << msg;
  EXPECT_NE(msg.find("overflow"), std::string::npos) << msg;
}

TEST(TraceFileTest, TruncatedLineIsAnError) {
  const std::string good = OneLine(SmallEpisode());
  const std::string msg = ReadError("trunc.jsonl", good + "\n" + good.substr(0, good.size() / 2));
  EXPECT_NE(msg.find("trunc.jsonl:2: invalid JSON"), std::string::npos) << msg;
}

TEST(TraceFileTest, MissingFieldNamesPath) {
  nlohmann::json j = Small();
  j["steps"][0]["ball"].erase("vel");
  EXPECT_EQ(ReadError("missing.jsonl", Line(Small()) + "\n" + Line(j) + "\n"),
            "missing.jsonl:2: episode 'tiny': steps[0].ball.vel: missing field");
  j = Small();
  j.erase("noise");
  EXPECT_EQ(ReadError("nonoise.jsonl", Line(j)),
            "nonoise.jsonl:1: episode 'tiny': noise: missing field");
  j = Small();
  j.erase("name");
  EXPECT_EQ(ReadError("noname.jsonl", Line(j)), "noname.jsonl:1: name: missing field");
}

TEST(TraceFileTest, IllTypedFields) {
  nlohmann::json j = Small();
  j["initial"]["ball"]["pos"] = {0.5};
  EXPECT_EQ(ReadError("t1.jsonl", Line(j)),
            "t1.jsonl:1: episode 'tiny': initial.ball.pos: expected an array of 2 numbers, got "
            "[0.5]");
  j = Small();
  j["initial"]["players"][0]["stamina"] = "full";
  EXPECT_EQ(ReadError("t2.jsonl", Line(j)),
            "t2.jsonl:1: episode 'tiny': initial.players[0].stamina: expected a number, got "
            "string");
  j = Small();
  j["steps"][0]["server_time"] = 41.5;
  EXPECT_EQ(ReadError("t3.jsonl", Line(j)),
            "t3.jsonl:1: episode 'tiny': steps[0].server_time: expected an integer, got 41.5");
  j = Small();
  j["steps"][0]["players"][0]["side"] = "x";
  EXPECT_EQ(ReadError("t4.jsonl", Line(j)),
            "t4.jsonl:1: episode 'tiny': steps[0].players[0].side: expected \"l\" or \"r\", got "
            "\"x\"");
  j = Small();
  j["steps"][1]["pmode"] = "playing";
  EXPECT_EQ(ReadError("t5.jsonl", Line(j)),
            "t5.jsonl:1: episode 'tiny': steps[1].pmode: unknown play mode \"playing\"");
  j = Small();
  j["steps"][1]["t"] = 3;
  EXPECT_EQ(ReadError("t6.jsonl", Line(j)),
            "t6.jsonl:1: episode 'tiny': steps[1].t: is 3, expected 2 (one record per cycle, t = "
            "1..N)");
  EXPECT_EQ(ReadError("t7.jsonl", "[1, 2]\n"),
            "t7.jsonl:1: episode: expected an object, got array");
  j = Small();
  j["steps"][1]["score"] = {1};
  EXPECT_EQ(ReadError("t8.jsonl", Line(j)),
            "t8.jsonl:1: episode 'tiny': steps[1].score: expected an array of 2 integers, got [1]");
  j = Small();
  j["steps"] = nlohmann::json::array();
  EXPECT_EQ(ReadError("t9.jsonl", Line(j)), "t9.jsonl:1: episode 'tiny': steps: no records");
}

TEST(TraceFileTest, BadCommandNamesPlayerAndText) {
  nlohmann::json j = Small();
  j["steps"][0]["commands"]["l1"] = "(kik 100 0)";
  const std::string msg = ReadError("badcmd.jsonl", Line(j) + "\n");
  EXPECT_EQ(msg.rfind("badcmd.jsonl:1: episode 'tiny': steps[0].commands.l1: cannot parse "
                      "command \"(kik 100 0)\"",
                      0),
            0u)
      << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  j["steps"][0]["commands"]["l1"] = 5;
  EXPECT_EQ(ReadError("badcmd2.jsonl", Line(j)),
            "badcmd2.jsonl:1: episode 'tiny': steps[0].commands.l1: expected a string, got number");
}

TEST(TraceFileTest, CommandForUnknownPlayer) {
  nlohmann::json j = Small();
  j["steps"][0]["commands"] = {{"r1", "(kick 100 0)"}};
  EXPECT_EQ(ReadError("p1.jsonl", Line(j)),
            "p1.jsonl:1: episode 'tiny': steps[0].commands.r1: no such player in "
            "initial.players");
  j["steps"][0]["commands"] = {{"goalie", "(kick 100 0)"}};
  EXPECT_EQ(ReadError("p2.jsonl", Line(j)),
            "p2.jsonl:1: episode 'tiny': steps[0].commands.goalie: bad player key (expected "
            "l1..l11 or r1..r11)");
}

TEST(TraceFileTest, RecordPlayersMustMatchInitialPlayers) {
  nlohmann::json j = Small();
  j["steps"][1]["players"][0]["unum"] = 2;
  EXPECT_EQ(ReadError("pl.jsonl", Line(j)),
            "pl.jsonl:1: episode 'tiny': steps[1].players[0]: l2 is not in initial.players");
  j = Small();
  j["steps"][1]["players"] = nlohmann::json::array();
  EXPECT_EQ(ReadError("pl2.jsonl", Line(j)),
            "pl2.jsonl:1: episode 'tiny': steps[1].players: has 0 players, initial.players has 1");
}

TEST(TraceFileTest, UnknownParameterIsAnError) {
  nlohmann::json j = Small();
  j["params"]["ball_dekay"] = 0.94;
  EXPECT_EQ(ReadError("param.jsonl", Line(j)),
            "param.jsonl:1: episode 'tiny': params.ball_dekay: unknown server parameter");
  j = Small();
  j["params"]["ball_decay"] = "fast";
  EXPECT_EQ(ReadError("param2.jsonl", Line(j))
                .rfind("param2.jsonl:1: episode 'tiny': params.ball_decay: bad value", 0),
            0u);
}

TEST(TraceFileTest, ParametersOutsideTheirValidRangeAreErrors) {
  nlohmann::json j = Small();
  j["params"]["ball_speed_max"] = 0;
  EXPECT_EQ(ReadError("range.jsonl", Line(j)),
            "range.jsonl:1: episode 'tiny': params.ball_speed_max: bad value 0 (ball_speed_max = "
            "0 is outside its valid range [0.01, 100] (m/cycle))");
  j = Small();
  j["params"]["minpower"] = 50;
  j["params"]["maxpower"] = 10;
  EXPECT_EQ(ReadError("pair.jsonl", Line(j)),
            "pair.jsonl:1: episode 'tiny': params: minpower = 50 is greater than maxpower = 10 "
            "(they bound one range)");
}

// Values that once hung the tools are refused where the traces file is read, naming the file
// and the line: in "params" and in "player_type_0" (whose values were not checked at all).
TEST(TraceFileTest, FormerHangValuesAreRefusedNamingFileAndLine) {
  const std::string ok = Line(Small());
  const struct {
    const char* group;
    const char* name;
    nlohmann::json value;
    std::string message;
  } cases[] = {
      {"params", "ball_size", 1e308,
       "params.ball_size: bad value 1e+308 (ball_size = 1e+308 is outside its valid range "
       "[0.001, 10] (m))"},
      {"params", "player_size", 1e200,
       "params.player_size: bad value 9.9999999999999997e+199 (player_size = "
       "9.9999999999999997e+199 is outside its valid range [0.001, 10] (m))"},
      {"params", "kickable_margin", 1e-300,
       "params.kickable_margin: bad value 1e-300 (kickable_margin = 1e-300 is outside its valid "
       "range [0.01, 10] (m))"},
      {"params", "dash_power_rate", 1e308,
       "params.dash_power_rate: bad value 1e+308 (dash_power_rate = 1e+308 is outside its valid "
       "range [0, 1] (m/cycle^2 per power))"},
      {"params", "player_types", 2000000000,
       "params.player_types: bad value 2000000000 (player_types = 2000000000 is outside its "
       "valid range [1, 32767])"},
      {"player_type_0", "player_size", 1e200,
       "player_type_0: player_size = 9.9999999999999997e+199 is outside its valid range "
       "[0.001, 10] (m)"},
      {"player_type_0", "kickable_margin", 1e-300,
       "player_type_0: kickable_margin = 1e-300 is outside its valid range [0.01, 10] (m)"},
      {"player_type_0", "dash_power_rate", 1e308,
       "player_type_0: dash_power_rate = 1e+308 is outside its valid range "
       "[0, 1] (m/cycle^2 per power)"},
  };
  for (const auto& c : cases) {
    nlohmann::json j = Small();
    j[c.group][c.name] = c.value;
    EXPECT_EQ(ReadError("hang.jsonl", ok + "\n" + Line(j) + "\n"),
              "hang.jsonl:2: episode 'tiny': " + c.message);
  }
}

// A 10 MB name, key, value or command in an episode gives a message of bounded length that
// still names the file and line: the text it quotes is cut (io::Clip).
TEST(TraceFileTest, HugeTextGivesAShortMessage) {
  const std::string big(10u << 20, 'x');
  std::vector<nlohmann::json> cases;
  auto add = [&](auto change) {
    nlohmann::json j = Small();
    change(j);
    cases.push_back(std::move(j));
  };
  add([&](nlohmann::json& j) {
    j["name"] = big;
    j["steps"][0]["pmode"] = "nope";
  });
  add([&](nlohmann::json& j) { j["params"][big] = 1; });
  add([&](nlohmann::json& j) { j["params"]["ball_decay"] = big; });
  add([&](nlohmann::json& j) { j["player_type_0"][big] = 1; });
  add([&](nlohmann::json& j) { j["steps"][0]["commands"]["l1"] = "(" + big + ")"; });
  add([&](nlohmann::json& j) { j["steps"][0]["commands"][big] = "(turn 1)"; });
  add([&](nlohmann::json& j) { j["steps"][0]["pmode"] = big; });
  add([&](nlohmann::json& j) { j["initial"]["players"][0]["side"] = big; });
  add([&](nlohmann::json& j) {
    j["steps"][0]["ball"][big] = 1;
    j["steps"][0]["ball"].erase("vel");
  });
  for (const nlohmann::json& j : cases) {
    std::string msg;
    try {
      ParseEpisode(Line(j), "big.jsonl", 3);
      ADD_FAILURE() << "no TraceError";
    } catch (const TraceError& e) {
      msg = e.what();
    }
    EXPECT_LT(msg.size(), 300u) << msg.substr(0, 300);
    EXPECT_EQ(msg.rfind("big.jsonl:3: ", 0), 0u) << msg.substr(0, 300);
  }
}

TEST(TraceFileTest, UnknownPlayerTypeFieldIsAnError) {
  nlohmann::json j = Small();
  j["player_type_0"]["player_sise"] = 0.3;
  EXPECT_EQ(ReadError("type.jsonl", Line(j)),
            "type.jsonl:1: episode 'tiny': player_type_0.player_sise: unknown player type field");
  j = Small();
  j["initial"]["players"][0]["type"] = 3;
  EXPECT_EQ(ReadError("type2.jsonl", Line(j))
                .rfind("type2.jsonl:1: episode 'tiny': initial.players[0].type: only heterogeneous "
                       "type 0",
                       0),
            0u);
}

TEST(TraceFileTest, MissingAndEmptyFiles) {
  try {
    ReadTraceFile(::testing::TempDir() + "/does_not_exist.jsonl");
    FAIL();
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.jsonl: cannot open for reading"),
              std::string::npos);
  }
  EXPECT_NE(ReadError("empty.jsonl", "\n\n").find("empty.jsonl: no episodes"), std::string::npos);
}

TEST(TraceFileTest, ParamsForAppliesEveryEntry) {
  const TraceEpisode ep = ParseEpisode(SmallEpisode(), "mem", 1);
  const Params p = ParamsFor(ep);
  EXPECT_EQ(p.ball_decay, 0.94);
  EXPECT_EQ(p.kick_rand, 0.0);
  EXPECT_EQ(p.ball_rand, 0.0);
  EXPECT_TRUE(p.wind_none);  // given as 1
  EXPECT_TRUE(p.coach);
  EXPECT_FALSE(p.coach_w_referee);
  EXPECT_EQ(p.half_time, -1);
  EXPECT_EQ(p.ball_size, Params{}.ball_size);  // not listed: v19 default
  EXPECT_FALSE(RefereeOn(p));

  const PlayerType t = PlayerTypeFor(ep, p);
  EXPECT_EQ(t.kick_rand, 0.0);
  EXPECT_EQ(t.player_size, 0.3);
  EXPECT_EQ(t.player_decay, p.player_decay);  // not listed: from the params
}

TEST(TraceFileTest, RefereeSwitch) {
  Params p;
  p.coach = false;
  EXPECT_TRUE(RefereeOn(p));  // a normal game
  p.coach = true;
  p.coach_w_referee = false;
  EXPECT_FALSE(RefereeOn(p));  // runs A, C, D
  p.coach_w_referee = true;
  EXPECT_TRUE(RefereeOn(p));  // run B
}

TEST(TraceFileTest, InitialScoreIsCumulativeAndSkipsAFirstRecordGoal) {
  TraceEpisode ep = ParseEpisode(SmallEpisode(), "mem", 1);
  EXPECT_EQ(InitialScore(ep), std::make_pair(0, 0));
  ep.steps[0].score_l = 3;
  ep.steps[0].score_r = 2;
  EXPECT_EQ(InitialScore(ep), std::make_pair(3, 2));
  ep.steps[0].mode = PlayMode::kAfterGoalR;  // the first step scored for the right team
  EXPECT_EQ(InitialScore(ep), std::make_pair(3, 1));
}

TEST(TraceFileTest, InitialStateIsExact) {
  const TraceEpisode ep = ParseEpisode(SmallEpisode(), "mem", 1);
  const Params params = ParamsFor(ep);
  const WorldState s = InitialState(ep, params, 5);
  EXPECT_EQ(s.time, 40);
  EXPECT_EQ(s.cycle, 0);
  EXPECT_EQ(s.mode, PlayMode::kPlayOn);
  EXPECT_EQ(s.score_l, 0);
  EXPECT_EQ(s.ball.pos.x, 0.5);
  EXPECT_EQ(s.ball.vel.x, 0.0);
  EXPECT_EQ(s.referee.prev_ball_pos.x, 0.5);
  ASSERT_EQ(s.num_players, 1);
  const Player& p = s.players[0];
  EXPECT_EQ(p.side, Side::kLeft);
  EXPECT_EQ(p.unum, 1);
  EXPECT_EQ(p.type_id, 0);
  EXPECT_EQ(p.type, PlayerTypeFor(ep, params));
  EXPECT_EQ(p.pos.x, 0.0);
  EXPECT_EQ(p.vel.x, 0.1);
  EXPECT_EQ(p.vel.y, -0.2);
  EXPECT_EQ(p.body, Deg2Rad(90.0));
  EXPECT_EQ(p.body_pending, p.body);
  EXPECT_EQ(p.neck, Deg2Rad(-30.0));
  EXPECT_EQ(p.stamina, 7000.5);
  EXPECT_EQ(p.effort, 0.9);
  EXPECT_EQ(p.recovery, 0.8);
  EXPECT_EQ(p.capacity, 120000.0);
  EXPECT_EQ(p.state_bits, kStand);

  // Same seed, same world; another seed only changes the RNG.
  EXPECT_TRUE(InitialState(ep, params, 5) == s);
  EXPECT_FALSE(InitialState(ep, params, 6) == s);
}

TEST(TraceFileTest, CommandsForIndexesLikeInitialPlayers) {
  const TraceEpisode ep = ParseEpisode(SmallEpisode(), "mem", 1);
  const auto c1 = CommandsFor(ep, ep.steps[0]);
  ASSERT_EQ(c1.size(), 1u);
  EXPECT_EQ(c1[0].type, CommandType::kKick);
  const auto c2 = CommandsFor(ep, ep.steps[1]);
  ASSERT_EQ(c2.size(), 1u);
  EXPECT_EQ(c2[0].type, CommandType::kNone);
}

TEST(TraceFileTest, ShippedFilesParse) {
  const std::string dir = std::string(STORMER_SOURCE_DIR) + "/data/traces/rcssserver-19/";
  const auto pub = ReadTraceFile(dir + "public.jsonl");
  EXPECT_EQ(pub.size(), 63u);
  const auto noisy = ReadTraceFile(dir + "noisy.jsonl");
  EXPECT_EQ(noisy.size(), 600u);
  for (const TraceEpisode& ep : noisy) EXPECT_TRUE(ep.noise);
}

}  // namespace
}  // namespace stormer::sim::trace
