// Tests for libsim/params.cc: the table, single values, the conf-file syntax and its error
// messages, presets, the full listing and the hash (PHYSICS.md §2).
#include "libsim/params.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>

namespace stormer::sim {
namespace {

// The message of the ParamsError that ApplyConf throws for `text` (empty if none).
std::string ConfError(std::string_view text, std::string_view filename = "conf/bad.conf") {
  Params p;
  try {
    ApplyConf(text, filename, &p);
  } catch (const ParamsError& e) {
    return e.what();
  }
  return "";
}

Params FromConf(std::string_view text) {
  Params p;
  ApplyConf(text, "test.conf", &p);
  return p;
}

// A value of `info`'s kind that differs from its value in `params`, as conf text.
std::string OtherValue(const Params& params, const ParamInfo& info, int salt) {
  const std::string current = GetParam(params, info.name);
  switch (info.kind) {
    case ParamKind::kReal: {
      const double v = std::strtod(current.c_str(), nullptr);
      double other = v * 1.1 + 0.123456789 + salt * 1e-3;
      if (!info.range.Contains(other)) {
        // A bounded range: a tenth of the way to its middle (keeps min <= max pairs in order).
        other = v + 0.1 * (0.5 * (info.range.lo + info.range.hi) - v) + salt * 1e-6;
      }
      char buf[40];
      std::snprintf(buf, sizeof(buf), "%.17g", other);
      return buf;
    }
    case ParamKind::kInt:
      return std::to_string(std::atoi(current.c_str()) + 7 + salt);
    case ParamKind::kBool:
      return current == "true" ? "false" : "true";
    case ParamKind::kString:
      return "\"" + std::string(info.name) + " with \\\"quotes\\\", a \\\\ and # // " +
             std::to_string(salt) + "\"";
  }
  return "";
}

// Every parameter set to a non-default value.
Params Perturbed() {
  Params p;
  int salt = 0;
  for (const ParamInfo& info : ParamTable()) {
    std::string error;
    EXPECT_TRUE(SetParam(&p, info.name, OtherValue(p, info, ++salt), &error)) << error;
  }
  return p;
}

// Sets an environment variable for the lifetime of the object, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) {
      had_old_ = true;
      old_ = old;
    }
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (had_old_) {
      setenv(name_, old_.c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  bool had_old_ = false;
  std::string old_;
};

// ---------------------------------------------------------------------------------------------
// The table.

TEST(ParamTableTest, NamesUniqueServerFirstEachGroupSorted) {
  const std::vector<ParamInfo>& table = ParamTable();
  ASSERT_GT(table.size(), 200u);
  std::set<std::string_view> names;
  bool seen_player = false;
  for (size_t i = 0; i < table.size(); ++i) {
    EXPECT_TRUE(names.insert(table[i].name).second) << "duplicate " << table[i].name;
    if (table[i].is_player_param) seen_player = true;
    EXPECT_EQ(table[i].is_player_param, seen_player) << table[i].name << " out of group";
    if (i > 0 && table[i].is_player_param == table[i - 1].is_player_param) {
      EXPECT_LT(table[i - 1].name, table[i].name);
    }
  }
  EXPECT_TRUE(seen_player);
}

TEST(ParamTableTest, KindsAndGroupsOfKnownRows) {
  auto find = [](std::string_view name) -> const ParamInfo* {
    for (const ParamInfo& info : ParamTable()) {
      if (info.name == name) return &info;
    }
    return nullptr;
  };
  ASSERT_NE(find("ball_decay"), nullptr);
  EXPECT_EQ(find("ball_decay")->kind, ParamKind::kReal);
  EXPECT_FALSE(find("ball_decay")->is_player_param);
  EXPECT_EQ(find("ball_decay")->unit, "1/cycle");
  EXPECT_EQ(find("half_time")->kind, ParamKind::kInt);
  EXPECT_EQ(find("coach")->kind, ParamKind::kBool);
  EXPECT_EQ(find("game_log_dir")->kind, ParamKind::kString);
  EXPECT_TRUE(find("player_types")->is_player_param);
  EXPECT_EQ(find("no_such_param"), nullptr);
}

TEST(ParamsTest, DefaultsAreV19) {
  const Params p;
  EXPECT_EQ(p.ball_speed_max, 3.0);
  EXPECT_EQ(p.ball_decay, 0.94);
  EXPECT_EQ(p.player_speed_max, 1.05);
  EXPECT_EQ(p.stamina_max, 8000.0);
  EXPECT_EQ(p.min_dash_power, 0.0);
  EXPECT_EQ(p.half_time, 300);
  EXPECT_TRUE(p.use_offside);
  EXPECT_EQ(p.game_log_dir, "./");
}

// ---------------------------------------------------------------------------------------------
// Player type 0 (PHYSICS.md §2.7).

TEST(DefaultPlayerTypeTest, V19ValuesMatchPhysicsTable) {
  const PlayerType t = DefaultPlayerType(Params{});
  EXPECT_EQ(t, PlayerType{});
  EXPECT_EQ(t.player_speed_max, 1.05);
  EXPECT_EQ(t.stamina_inc_max, 45.0);
  EXPECT_EQ(t.player_decay, 0.4);
  EXPECT_EQ(t.inertia_moment, 5.0);
  EXPECT_EQ(t.dash_power_rate, 0.006);
  EXPECT_EQ(t.player_size, 0.3);
  EXPECT_EQ(t.kickable_margin, 0.7);
  EXPECT_EQ(t.kick_rand, 0.1);
  EXPECT_EQ(t.extra_stamina, 50.0);
  EXPECT_EQ(t.effort_max, 1.0);
  EXPECT_EQ(t.effort_min, 0.6);
  EXPECT_EQ(t.kick_power_rate, 0.027);
  EXPECT_EQ(t.foul_detect_probability, 0.5);
  EXPECT_EQ(t.catchable_area_l_stretch, 1.0);
}

TEST(DefaultPlayerTypeTest, FollowsParams) {
  Params p;
  p.player_speed_max = 1.0;
  p.stamina_inc_max = 40.0;
  p.player_decay = 0.5;
  p.inertia_moment = 4.0;
  p.dash_power_rate = 0.007;
  p.player_size = 0.35;
  p.kickable_margin = 0.8;
  p.kick_rand = 0.0;
  p.extra_stamina = 0.0;
  p.effort_init = 0.9;
  p.effort_min = 0.5;
  p.kick_power_rate = 0.03;
  p.foul_detect_probability = 0.25;
  const PlayerType t = DefaultPlayerType(p);
  EXPECT_EQ(t.player_speed_max, 1.0);
  EXPECT_EQ(t.stamina_inc_max, 40.0);
  EXPECT_EQ(t.player_decay, 0.5);
  EXPECT_EQ(t.inertia_moment, 4.0);
  EXPECT_EQ(t.dash_power_rate, 0.007);
  EXPECT_EQ(t.player_size, 0.35);
  EXPECT_EQ(t.kickable_margin, 0.8);
  EXPECT_EQ(t.kick_rand, 0.0);
  EXPECT_EQ(t.extra_stamina, 0.0);
  EXPECT_EQ(t.effort_max, 0.9);
  EXPECT_EQ(t.effort_min, 0.5);
  EXPECT_EQ(t.kick_power_rate, 0.03);
  EXPECT_EQ(t.foul_detect_probability, 0.25);
  EXPECT_EQ(t.catchable_area_l_stretch, 1.0);
}

// ---------------------------------------------------------------------------------------------
// SetParam / GetParam.

TEST(SetParamTest, RealAcceptsStrtodNumbers) {
  Params p;
  std::string error;
  const std::pair<const char*, double> cases[] = {
      {"0.5", 0.5},  {"-2.5E+2", -250.0}, {"1e-3", 1e-3},   {"+3", 3.0},  {"7", 7.0},
      {".25", 0.25}, {"5.", 5.0},         {"0x1p-2", 0.25}, {"-0", -0.0}, {"1e-310", 1e-310},
  };
  for (const auto& [text, value] : cases) {  // wind_dir: any finite value is valid
    ASSERT_TRUE(SetParam(&p, "wind_dir", text, &error)) << text << ": " << error;
    EXPECT_EQ(p.wind_dir, value) << text;
  }
}

TEST(SetParamTest, RealRejectsJunkAndNonFinite) {
  for (const char* text : {"abc", "0.5x", "0.5 ", " 0.5", "", "1,5", "inf", "-inf", "nan",
                           "infinity", "1e999", "0.5 0.6", "\"0.5\""}) {
    Params p;
    std::string error;
    EXPECT_FALSE(SetParam(&p, "ball_decay", text, &error)) << text;
    EXPECT_EQ(error,
              "bad value '" + std::string(text) + "' for ball_decay (expected a real number)");
    EXPECT_EQ(p, Params{}) << text;
  }
}

TEST(SetParamTest, IntAcceptsIntegersOnly) {
  Params p;
  std::string error;
  ASSERT_TRUE(SetParam(&p, "half_time", "-1", &error)) << error;
  EXPECT_EQ(p.half_time, -1);
  ASSERT_TRUE(SetParam(&p, "half_time", "+42", &error)) << error;
  EXPECT_EQ(p.half_time, 42);
  ASSERT_TRUE(SetParam(&p, "random_seed", "1797059041", &error)) << error;
  EXPECT_EQ(p.random_seed, 1797059041);
  for (const char* text :
       {"3.0", "3.5", "1e3", "3x", "", " 3", "+-3", "--3", "0x10", "99999999999", "true"}) {
    Params q;
    EXPECT_FALSE(SetParam(&q, "half_time", text, &error)) << text;
    EXPECT_EQ(error, "bad value '" + std::string(text) + "' for half_time (expected an integer)");
    EXPECT_EQ(q, Params{}) << text;
  }
}

TEST(SetParamTest, BoolAcceptsSixSpellingsAnyCase) {
  Params p;
  std::string error;
  for (const char* text : {"true", "TRUE", "On", "on", "1"}) {
    p.coach = false;
    ASSERT_TRUE(SetParam(&p, "coach", text, &error)) << text;
    EXPECT_TRUE(p.coach) << text;
  }
  for (const char* text : {"false", "False", "OFF", "off", "0"}) {
    p.coach = true;
    ASSERT_TRUE(SetParam(&p, "coach", text, &error)) << text;
    EXPECT_FALSE(p.coach) << text;
  }
  for (const char* text : {"yes", "no", "2", "", "truee", "t"}) {
    Params q;
    EXPECT_FALSE(SetParam(&q, "coach", text, &error)) << text;
    EXPECT_EQ(error, "bad value '" + std::string(text) +
                         "' for coach (expected a boolean: true/false/on/off/1/0)");
    EXPECT_EQ(q, Params{});
  }
}

TEST(SetParamTest, StringQuotedOrBare) {
  Params p;
  std::string error;
  ASSERT_TRUE(SetParam(&p, "game_log_dir", "\"/tmp/logs dir\"", &error)) << error;
  EXPECT_EQ(p.game_log_dir, "/tmp/logs dir");
  ASSERT_TRUE(SetParam(&p, "game_log_dir", "/tmp/x", &error)) << error;
  EXPECT_EQ(p.game_log_dir, "/tmp/x");
  ASSERT_TRUE(SetParam(&p, "game_log_dir", "'LOGDIR/A'", &error)) << error;  // rcssserver style
  EXPECT_EQ(p.game_log_dir, "LOGDIR/A");
  ASSERT_TRUE(SetParam(&p, "game_log_dir", "\"\"", &error)) << error;
  EXPECT_EQ(p.game_log_dir, "");
  ASSERT_TRUE(SetParam(&p, "game_log_dir", R"("a \"q\" \\ \n")", &error)) << error;
  EXPECT_EQ(p.game_log_dir, R"(a "q" \ \n)");
  for (const char* text :
       {"two words", "\"unterminated", "\"a\"b", "\"a\" \"b\"", "", "a\"b", "'x"}) {
    Params q;
    EXPECT_FALSE(SetParam(&q, "game_log_dir", text, &error)) << text;
    EXPECT_EQ(error, "bad value '" + std::string(text) +
                         "' for game_log_dir (expected a string: \"...\" or one word)");
    EXPECT_EQ(q, Params{});
  }
}

TEST(SetParamTest, UnknownName) {
  Params p;
  std::string error;
  EXPECT_FALSE(SetParam(&p, "ball_sise", "1", &error));
  EXPECT_EQ(error, "unknown parameter 'ball_sise'");
  EXPECT_FALSE(SetParam(&p, "server::ball_decay", "1", &error));  // SetParam takes bare names
  EXPECT_EQ(error, "unknown parameter 'server::ball_decay'");
  EXPECT_FALSE(SetParam(&p, "ball_sise", "1", nullptr));  // error may be null
  EXPECT_EQ(p, Params{});
}

TEST(GetParamTest, PrintsEachKind) {
  Params p;
  EXPECT_EQ(GetParam(p, "ball_decay"), "0.93999999999999995");  // %.17g of 0.94
  EXPECT_EQ(GetParam(p, "ball_speed_max"), "3");
  EXPECT_EQ(GetParam(p, "half_time"), "300");
  EXPECT_EQ(GetParam(p, "use_offside"), "true");
  EXPECT_EQ(GetParam(p, "coach"), "false");
  EXPECT_EQ(GetParam(p, "game_log_dir"), "\"./\"");
  EXPECT_EQ(GetParam(p, "team_l_start"), "\"\"");
  p.game_log_dir = "a\"b\\c";
  EXPECT_EQ(GetParam(p, "game_log_dir"), R"("a\"b\\c")");
  p.ball_decay = -0.0;
  EXPECT_EQ(GetParam(p, "ball_decay"), "0");
  EXPECT_THROW(GetParam(p, "ball_sise"), ParamsError);
}

TEST(GetParamTest, SetParamOfGetParamRoundTripsEveryParam) {
  const Params src = Perturbed();
  Params dst;
  for (const ParamInfo& info : ParamTable()) {
    std::string error;
    ASSERT_TRUE(SetParam(&dst, info.name, GetParam(src, info.name), &error)) << error;
  }
  EXPECT_EQ(dst, src);
}

// ---------------------------------------------------------------------------------------------
// ApplyConf: accepted syntax.

TEST(ApplyConfTest, BothStylesCommentsAndWhitespace) {
  const Params p = FromConf(
      "# a server.conf written by hand\n"
      "\n"
      "server::ball_decay = 0.5\n"
      "  player::player_types=3   \n"
      "\tball_size\t=\t0.1 # bare name, trailing comment\n"
      "stamina_max : 4000    // old style with a C++ comment\n"
      "server::kick_rand:0\n"
      "server :: kickable_margin = 0.8\n"
      "// a whole-line C++ comment\n"
      "   # an indented comment\n"
      "server::coach = on\r\n"
      "server::game_log_dir = \"./logs #1//x\"  # comment markers inside quotes are text\n"
      "server::text_log_dir = './'\n"
      "server::ball_decay = 0.25\n");  // a later line wins
  EXPECT_EQ(p.ball_decay, 0.25);
  EXPECT_EQ(p.player_types, 3);
  EXPECT_EQ(p.ball_size, 0.1);
  EXPECT_EQ(p.stamina_max, 4000.0);
  EXPECT_EQ(p.kick_rand, 0.0);
  EXPECT_EQ(p.kickable_margin, 0.8);
  EXPECT_TRUE(p.coach);
  EXPECT_EQ(p.game_log_dir, "./logs #1//x");
  EXPECT_EQ(p.text_log_dir, "./");
  Params rest = p;
  rest.ball_decay = Params{}.ball_decay;
  rest.player_types = Params{}.player_types;
  rest.ball_size = Params{}.ball_size;
  rest.stamina_max = Params{}.stamina_max;
  rest.kick_rand = Params{}.kick_rand;
  rest.kickable_margin = Params{}.kickable_margin;
  rest.coach = Params{}.coach;
  rest.game_log_dir = Params{}.game_log_dir;
  rest.text_log_dir = Params{}.text_log_dir;
  EXPECT_EQ(rest, Params{});
}

TEST(ApplyConfTest, EmptyAndCommentOnlyTextChangesNothing) {
  EXPECT_EQ(FromConf(""), Params{});
  EXPECT_EQ(FromConf("\n\n   \n"), Params{});
  EXPECT_EQ(FromConf("# only a comment"), Params{});
  EXPECT_EQ(FromConf("// only a comment\n# another\n"), Params{});
}

TEST(ApplyConfTest, AppliesOntoGivenParams) {
  Params p;
  p.ball_decay = 0.5;
  ApplyConf("kick_rand = 0", "x.conf", &p);
  EXPECT_EQ(p.ball_decay, 0.5);
  EXPECT_EQ(p.kick_rand, 0.0);
}

TEST(ApplyConfTest, SameResultInEitherStyle) {
  const Params new_style = FromConf(
      "server::ball_speed_max = 2.7\n"
      "server::stamina_max = 4000\n"
      "server::use_offside = false\n"
      "player::subs_max = 5\n"
      "server::fixed_teamname_l = \"Brainstormers\"\n");
  const Params old_style = FromConf(
      "ball_speed_max : 2.7\n"
      "stamina_max : 4000\n"
      "use_offside : 0\n"
      "subs_max : 5\n"
      "fixed_teamname_l : Brainstormers\n");
  EXPECT_EQ(new_style, old_style);
  EXPECT_EQ(new_style.ball_speed_max, 2.7);
  EXPECT_EQ(new_style.subs_max, 5);
  EXPECT_EQ(new_style.fixed_teamname_l, "Brainstormers");
}

// ---------------------------------------------------------------------------------------------
// ApplyConf: every error path, with its exact "FILE:LINE: message".

TEST(ApplyConfErrorTest, UnknownParameter) {
  EXPECT_EQ(ConfError("# c\n\n\n\n\n\n\n\n\n\n\nserver::ball_sise = 0.1\n"),
            "conf/bad.conf:12: unknown parameter 'ball_sise'");
  EXPECT_EQ(ConfError("ball_sise = 0.1"), "conf/bad.conf:1: unknown parameter 'ball_sise'");
  EXPECT_EQ(ConfError("player::ball_sise = 0.1"), "conf/bad.conf:1: unknown parameter 'ball_sise'");
  EXPECT_EQ(ConfError("foo::ball_decay = 0.1"),
            "conf/bad.conf:1: unknown parameter 'foo::ball_decay' (groups are server:: and "
            "player::)");
}

TEST(ApplyConfErrorTest, BadValues) {
  EXPECT_EQ(ConfError("# c\n\nserver::ball_decay = abc\n"),
            "conf/bad.conf:3: bad value 'abc' for ball_decay (expected a real number)");
  EXPECT_EQ(ConfError("ball_decay = 0.9 0.8"),
            "conf/bad.conf:1: bad value '0.9 0.8' for ball_decay (expected a real number)");
  EXPECT_EQ(ConfError("ball_decay = nan"),
            "conf/bad.conf:1: bad value 'nan' for ball_decay (expected a real number)");
  EXPECT_EQ(ConfError("server::half_time = 3.5"),
            "conf/bad.conf:1: bad value '3.5' for half_time (expected an integer)");
  EXPECT_EQ(ConfError("server::coach = maybe"),
            "conf/bad.conf:1: bad value 'maybe' for coach (expected a boolean: "
            "true/false/on/off/1/0)");
  EXPECT_EQ(ConfError("server::game_log_dir = two words"),
            "conf/bad.conf:1: bad value 'two words' for game_log_dir (expected a string: "
            "\"...\" or one word)");
  EXPECT_EQ(ConfError("server::game_log_dir = \"open"),
            "conf/bad.conf:1: bad value '\"open' for game_log_dir (expected a string: "
            "\"...\" or one word)");
}

TEST(ApplyConfErrorTest, SyntaxErrors) {
  for (const char* line :
       {"ball_decay 0.94", "= 0.94", "ball_decay =", "ball_decay = # no value", "server:: = 1",
        "::ball_decay = 1", "ball decay = 1", "server::ball_decay", "(ball_decay 0.94)",
        "server::player::ball_decay = 1", "ball_decay: ", "bad-name = 1"}) {
    EXPECT_EQ(ConfError(std::string("# c\n\n\n\n") + line),
              "conf/bad.conf:5: syntax error: expected 'name = value'")
        << line;
  }
}

TEST(ApplyConfErrorTest, WrongGroup) {
  EXPECT_EQ(ConfError("player::ball_decay = 0.9"),
            "conf/bad.conf:1: 'ball_decay' is a server parameter (write server::ball_decay, "
            "not player::ball_decay)");
  EXPECT_EQ(ConfError("\nserver::player_types = 3"),
            "conf/bad.conf:2: 'player_types' is a player parameter (write player::player_types, "
            "not server::player_types)");
}

TEST(ApplyConfErrorTest, MessageIsOneLineNamingTheFile) {
  const std::string msg = ConfError("ok_line_missing\n", "/some/dir/server.conf");
  EXPECT_EQ(msg, "/some/dir/server.conf:1: syntax error: expected 'name = value'");
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  // CRLF files count lines the same way and the \r does not leak into the message.
  EXPECT_EQ(ConfError("a = 1\r\n", "w.conf"), "w.conf:1: unknown parameter 'a'");
  EXPECT_EQ(ConfError("ball_decay = 1\r\nball_decay = x\r\n", "w.conf"),
            "w.conf:2: bad value 'x' for ball_decay (expected a real number)");
}

TEST(ApplyConfErrorTest, ParamsUnchangedOnError) {
  Params p;
  p.ball_decay = 0.5;
  const Params before = p;
  EXPECT_THROW(
      ApplyConf("kick_rand = 0\nstamina_max = 1\ngame_log_dir = x\nbad line\n", "bad.conf", &p),
      ParamsError);
  EXPECT_EQ(p, before);
  EXPECT_THROW(ApplyConf("kick_rand = 0\nball_decay = oops\n", "bad.conf", &p), ParamsError);
  EXPECT_EQ(p, before);
  EXPECT_THROW(ApplyConf("kick_rand = 0\nplayer::kick_rand = 1\n", "bad.conf", &p), ParamsError);
  EXPECT_EQ(p, before);
}

// ---------------------------------------------------------------------------------------------
// Valid ranges (the table's last column) and the ordered pairs.

bool IsUnusedByPhysics(const ParamInfo& info) {
  return info.doc.find("not used by the physics") != std::string_view::npos;
}

const ParamInfo& Info(std::string_view name) {
  for (const ParamInfo& info : ParamTable()) {
    if (info.name == name) return info;
  }
  ADD_FAILURE() << "no parameter " << name;
  return ParamTable().front();
}

TEST(ParamRangeTest, FormatAndContains) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(FormatRange(kAnyValue), "any finite value");
  EXPECT_EQ(FormatRange(ParamRange{0.0, kInf, true, true}), "(0, inf)");
  EXPECT_EQ(FormatRange(ParamRange{-1.0, kInf, false, true}), "[-1, inf)");
  EXPECT_EQ(FormatRange(Closed(-180, 180)), "[-180, 180]");
  EXPECT_EQ(FormatRange(OpenClosed(0, 1)), "(0, 1]");
  EXPECT_EQ(FormatRange(Closed(0.001, 1e6)), "[0.001, 1000000]");
  EXPECT_TRUE(OpenClosed(0, 1).Contains(1.0));
  EXPECT_FALSE(OpenClosed(0, 1).Contains(0.0));
  EXPECT_TRUE(Closed(0, 1).Contains(0.0));
  EXPECT_FALSE(Closed(0, 1).Contains(1.0000000000000002));
  for (const ParamRange& r : {kAnyValue, OpenClosed(0, 1), Closed(0, 1)}) {
    EXPECT_FALSE(r.Contains(std::nan(""))) << FormatRange(r);
  }
  EXPECT_TRUE(Closed(0, 1).IsFinite());
  EXPECT_FALSE(kAnyValue.IsFinite());
  EXPECT_FALSE((ParamRange{0.0, kInf, true, true}).IsFinite());
}

// The rows "not used by the physics" that still get a range: the .rcg writer writes one line
// per player type, type 0 takes foul_detect_probability, and the server's hetero-type
// generation computes from the others.
bool RangedThoughUnused(const ParamInfo& info) {
  return info.name == "player_types" || info.name == "foul_detect_probability" ||
         info.name.find("catchable_area_l_stretch") != std::string_view::npos ||
         info.name.find("_delta_") != std::string_view::npos;
}

// Every number that enters the physics, a loop or an allocation has a closed, finite range
// (params_table.h's rule): nobody may add an open-ended range (0, inf) to such a row.
TEST(ParamRangeTest, EveryNumberThatMattersHasAClosedFiniteRange) {
  int ranged = 0;
  for (const ParamInfo& info : ParamTable()) {
    const bool numeric = info.kind == ParamKind::kReal || info.kind == ParamKind::kInt;
    if (!numeric || (IsUnusedByPhysics(info) && !RangedThoughUnused(info))) {
      EXPECT_EQ(info.range, kAnyValue) << info.name;
      continue;
    }
    ++ranged;
    EXPECT_TRUE(info.range.IsFinite()) << info.name << " " << FormatRange(info.range);
    EXPECT_FALSE(info.range.lo_open || info.range.hi_open)
        << info.name << " " << FormatRange(info.range);
    EXPECT_LT(info.range.lo, info.range.hi) << info.name;
  }
  EXPECT_EQ(ranged, 109);  // 83 physics rows, player_types, foul_detect_probability, 24 hetero
  // The rules of params_table.h on representative rows.
  EXPECT_EQ(Info("ball_speed_max").range, Closed(0.01, 100));
  EXPECT_EQ(Info("ball_decay").range, Closed(0.01, 1));  // a divisor in the kick noise
  EXPECT_EQ(Info("player_decay").range, Closed(0.01, 1));
  EXPECT_EQ(Info("player_size").range, Closed(0.001, 10));
  EXPECT_EQ(Info("ball_size").range, Closed(0.001, 10));
  EXPECT_EQ(Info("kickable_margin").range, Closed(0.01, 10));
  EXPECT_EQ(Info("dash_power_rate").range, Closed(0, 1));
  EXPECT_EQ(Info("kick_rand").range, Closed(0, 10));
  EXPECT_EQ(Info("player_rand").range, Closed(0, 1));
  EXPECT_EQ(Info("maxmoment").range, Closed(-180, 180));
  EXPECT_EQ(Info("half_time").range, Closed(-1, 1e6));
  EXPECT_EQ(Info("stamina_capacity").range, Closed(-1e9, 1e9));  // negative = unlimited
  EXPECT_EQ(Info("maxpower").range, Closed(1, 1000));            // divides the kick noise
  EXPECT_EQ(Info("player_types").range, Closed(1, 32767));       // the server's Int16
}

TEST(ParamRangeTest, DefaultsPresetsAndTraceParamsAreValid) {
  EXPECT_NO_THROW(ValidateParams(Params{}));
  for (const std::string& name : PresetNames()) {
    EXPECT_NO_THROW(ValidateParams(LoadPreset(name))) << name;
  }
  EXPECT_NO_THROW(ValidateParams(Perturbed()));
}

TEST(ParamRangeTest, ImpossibleValuesInAConfNameFileLineAndRange) {
  EXPECT_EQ(ConfError("# header\nserver::ball_speed_max = 0\n"),
            "conf/bad.conf:2: ball_speed_max = 0 is outside its valid range [0.01, 100] "
            "(m/cycle)");
  EXPECT_EQ(ConfError("ball_decay : -0.1"),
            "conf/bad.conf:1: ball_decay = -0.1 is outside its valid range [0.01, 1] (1/cycle)");
  EXPECT_EQ(ConfError("kick_rand = 0\nplayer_decay = 1.5"),
            "conf/bad.conf:2: player_decay = 1.5 is outside its valid range [0.01, 1] (1/cycle)");
  EXPECT_EQ(ConfError("tackle_cycles = -3"),
            "conf/bad.conf:1: tackle_cycles = -3 is outside its valid range [0, 1000000] "
            "(cycles)");
  EXPECT_EQ(ConfError("maxneckang = 200"),
            "conf/bad.conf:1: maxneckang = 200 is outside its valid range [-180, 180] (deg)");
  EXPECT_EQ(ConfError("catch_probability = 1.01"),
            "conf/bad.conf:1: catch_probability = 1.01 is outside its valid range [0, 1] (1)");
  // The edges themselves are valid.
  EXPECT_EQ(ConfError("ball_decay = 1\nplayer_decay = 0.01\nkick_rand = 0\nmaxmoment = 180"), "");
  EXPECT_EQ(ConfError("stamina_capacity = -1\nwind_dir = -360\nmaxpower = 1000"), "");
  // Unrestricted rows take any finite value.
  EXPECT_EQ(ConfError("port = -5\nrandom_seed = 2000000000\nvisible_angle = 1e300"), "");
}

TEST(ParamRangeTest, PairsOutOfOrderNameTheLaterLine) {
  EXPECT_EQ(ConfError("minpower = 50\n# c\nmaxpower = 10\n"),
            "conf/bad.conf:3: minpower = 50 is greater than maxpower = 10 (they bound one range)");
  EXPECT_EQ(ConfError("maxpower = 10\nkick_rand = 0\nminpower = 50\n"),
            "conf/bad.conf:3: minpower = 50 is greater than maxpower = 10 (they bound one range)");
  // Against a default: the line of the one that was set.
  EXPECT_EQ(ConfError("kick_rand = 0\nmax_dash_angle = -190\n"),
            "conf/bad.conf:2: max_dash_angle = -190 is outside its valid range [-180, 180] (deg)");
  EXPECT_EQ(ConfError("kick_rand = 0\nmin_dash_power = 150\n"),
            "conf/bad.conf:2: min_dash_power = 150 is greater than max_dash_power = 100 "
            "(they bound one range)");
  EXPECT_EQ(ConfError("effort_init = 0.5"),
            "conf/bad.conf:1: effort_min = 0.59999999999999998 is greater than effort_init = 0.5 "
            "(they bound one range)");
  // Only the final values count: a pair may pass through disorder while the file is read.
  const Params p = FromConf("minpower = 150\nmaxpower = 200\n");
  EXPECT_EQ(p.minpower, 150.0);
  EXPECT_EQ(FromConf("min_dash_angle = 0\nmax_dash_angle = 0").max_dash_angle, 0.0);  // min = max
}

TEST(ParamRangeTest, RangeErrorsLeaveParamsUnchanged) {
  Params p;
  const Params before = p;
  EXPECT_THROW(ApplyConf("kick_rand = 0\nball_speed_max = 0\n", "bad.conf", &p), ParamsError);
  EXPECT_EQ(p, before);
  EXPECT_THROW(ApplyConf("kick_rand = 0\nminmoment = 90\nmaxmoment = 0\n", "bad.conf", &p),
               ParamsError);
  EXPECT_EQ(p, before);
  std::string error;
  EXPECT_FALSE(SetParam(&p, "ball_speed_max", "-3", &error));
  EXPECT_EQ(error, "ball_speed_max = -3 is outside its valid range [0.01, 100] (m/cycle)");
  EXPECT_FALSE(SetParam(&p, "simulator_step", "0", &error));
  EXPECT_EQ(p, before);
}

TEST(ParamRangeTest, ValidateParamsRefusesWhatCodeSets) {
  auto problem = [](const Params& p) -> std::string {
    try {
      ValidateParams(p);
    } catch (const ParamsError& e) {
      return e.what();
    }
    return "";
  };
  Params p;
  p.ball_speed_max = 0.0;
  EXPECT_EQ(problem(p), "ball_speed_max = 0 is outside its valid range [0.01, 100] (m/cycle)");
  p = Params{};
  p.ball_decay = std::nan("");
  EXPECT_EQ(problem(p), "ball_decay = nan is outside its valid range [0.01, 1] (1/cycle)");
  p = Params{};
  p.stamina_capacity = std::numeric_limits<double>::infinity();
  EXPECT_EQ(problem(p),
            "stamina_capacity = inf is outside its valid range [-1000000000, 1000000000] "
            "(stamina)");
  p = Params{};
  p.visible_angle = std::numeric_limits<double>::infinity();  // unrestricted, but finite
  EXPECT_EQ(problem(p), "visible_angle = inf is outside its valid range any finite value");
  p = Params{};
  p.minneckmoment = 10.0;
  p.maxneckmoment = 5.0;
  EXPECT_EQ(problem(p),
            "minneckmoment = 10 is greater than maxneckmoment = 5 (they bound one "
            "range)");
  // ApplyConf on top of invalid Params names only the file when no line of it is to blame.
  p = Params{};
  p.player_size = -1.0;
  try {
    ApplyConf("kick_rand = 0\n", "ok.conf", &p);
    ADD_FAILURE() << "no error";
  } catch (const ParamsError& e) {
    EXPECT_EQ(std::string(e.what()),
              "ok.conf: player_size = -1 is outside its valid range [0.001, 10] (m)");
  }
}

// Values that once hung the tools (a squared radius overflowing to infinity in the goal-post
// push-out, a kickable ring too thin for the kick's start sampler, one .rcg player_type line
// per type up to 2e9) or failed only downstream (a dash of 1e308 in the .rcg writer) are
// refused on the line that sets them, in a conf text and in a conf file.
TEST(ParamRangeTest, FormerHangValuesAreRefusedWhereTheyAreRead) {
  const struct {
    std::string line;
    std::string message;
  } cases[] = {
      {"server::ball_size = 1e308", "ball_size = 1e308 is outside its valid range [0.001, 10] (m)"},
      {"server::player_size = 1e200",
       "player_size = 1e200 is outside its valid range [0.001, 10] (m)"},
      {"server::kickable_margin = 1e-300",
       "kickable_margin = 1e-300 is outside its valid range [0.01, 10] (m)"},
      {"server::dash_power_rate = 1e308",
       "dash_power_rate = 1e308 is outside its valid range [0, 1] (m/cycle^2 per power)"},
      {"player::player_types = 2000000000",
       "player_types = 2000000000 is outside its valid range [1, 32767]"},
  };
  const std::string path =
      ::testing::TempDir() + "/stormer_hang_" + std::to_string(getpid()) + ".conf";
  for (const auto& c : cases) {
    const std::string text = "# hostile\n" + c.line + "\n";
    EXPECT_EQ(ConfError(text, "hang.conf"), "hang.conf:2: " + c.message);
    {
      std::ofstream out(path, std::ios::binary);
      out << text;
    }
    try {
      LoadPreset(path);
      ADD_FAILURE() << "no error for " << c.line;
    } catch (const ParamsError& e) {
      EXPECT_EQ(std::string(e.what()), path + ":2: " + c.message);
    }
  }
  std::remove(path.c_str());
}

// A 10 MB value or name in a conf gives a message of bounded length that still names the file
// and line: the text it quotes is cut (io::Clip).
TEST(ParamRangeTest, HugeValuesAndNamesGiveShortMessages) {
  const std::string big(10u << 20, '7');
  const std::string word(10u << 20, 'a');
  const std::string texts[] = {
      "server::ball_size = " + big,         // a real that overflows
      "server::ball_size = 1" + big + "x",  // not a number
      "server::ball_size = 11." + big,      // a real outside its range
      "player::player_types = " + big,      // an int that overflows
      "server::coach = " + word,            // not a boolean
      "server::" + word + " = 1",           // an unknown name
      word + "::ball_size = 1",             // an unknown group
      "kick_rand = 0\n" + word + " : 3",    // the old syntax, on line 2
      "server::game_log_dir = \"" + word,   // an unterminated string
  };
  for (const std::string& text : texts) {
    const std::string msg = ConfError(text, "big.conf");
    EXPECT_LT(msg.size(), 300u) << msg.substr(0, 300);
    EXPECT_EQ(msg.rfind("big.conf:", 0), 0u) << msg.substr(0, 300);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
  // In range after all: 0.777... (10 MB of digits) is a valid ball size.
  EXPECT_EQ(ConfError("server::ball_size = 0." + big, "big.conf"), "");
  std::string error;
  Params p;
  EXPECT_FALSE(SetParam(&p, word, "1", &error));
  EXPECT_EQ(error, "unknown parameter '" + std::string(37, 'a') + "...'");
  EXPECT_FALSE(SetParam(&p, "ball_decay", big, &error));
  EXPECT_LT(error.size(), 300u);
}

TEST(ValidatePlayerTypeTest, FieldsAreHeldToTheirRowsRanges) {
  EXPECT_NO_THROW(ValidatePlayerType(DefaultPlayerType(Params{})));
  EXPECT_NO_THROW(ValidatePlayerType(DefaultPlayerType(LoadPreset("paper"))));
  // The extremes of rcssserver 19's 18 heterogeneous types for seed 190019
  // (shared/traces/hetero/hetero-types.json, exact values), low and high.
  PlayerType low = DefaultPlayerType(Params{});
  low.player_decay = 0.31062332913834645;
  low.inertia_moment = 2.7655832284586612;
  low.dash_power_rate = 0.0051304505908756895;
  low.stamina_inc_max = 42.2887402887;
  low.kickable_margin = 0.6095494779368744;
  low.effort_max = 0.8273302621928094;
  low.effort_min = 0.42733026219280934;
  low.kick_rand = 0.0;
  EXPECT_NO_THROW(ValidatePlayerType(low));
  PlayerType high = DefaultPlayerType(Params{});
  high.player_decay = 0.4269460534519255;
  high.inertia_moment = 5.6736513362981364;
  high.dash_power_rate = 0.00645187661855;
  high.stamina_inc_max = 50.21729645474586;
  high.kickable_margin = 0.7909163045613468;
  high.extra_stamina = 93.16743445179766;
  high.catchable_area_l_stretch = 1.2768737532471346;
  EXPECT_NO_THROW(ValidatePlayerType(high));

  auto problem = [](const PlayerType& t) -> std::string {
    try {
      ValidatePlayerType(t);
    } catch (const ParamsError& e) {
      return e.what();
    }
    return "";
  };
  PlayerType t;
  t.player_size = 1e200;
  EXPECT_EQ(problem(t),
            "player_size = 9.9999999999999997e+199 is outside its valid range "
            "[0.001, 10] (m)");
  t = PlayerType{};
  t.kickable_margin = 1e-300;
  EXPECT_EQ(problem(t), "kickable_margin = 1e-300 is outside its valid range [0.01, 10] (m)");
  t = PlayerType{};
  t.effort_max = 1.5;  // held to effort_init's row
  EXPECT_EQ(problem(t), "effort_max = 1.5 is outside its valid range [0, 1] (1)");
  t = PlayerType{};
  t.dash_power_rate = std::nan("");
  EXPECT_EQ(problem(t),
            "dash_power_rate = nan is outside its valid range [0, 1] "
            "(m/cycle^2 per power)");
  t = PlayerType{};
  t.catchable_area_l_stretch = 2.5;
  EXPECT_EQ(problem(t).rfind("catchable_area_l_stretch = 2.5 is outside its valid range [0, 2]", 0),
            0u);
  t = PlayerType{};
  t.effort_min = 0.9;
  t.effort_max = 0.8;
  EXPECT_EQ(problem(t),
            "effort_min = 0.90000000000000002 is greater than effort_max = "
            "0.80000000000000004 (they bound one range)");
}

// ---------------------------------------------------------------------------------------------
// Real server values (shared/traces/server_params.json, rcssserver 19.0.0).

// Run A's command line (noise off, coach mode, no referee), one option per line.
constexpr std::string_view kRunACommandLine = R"(
server::synch_mode=true
server::coach=true
server::fullstate_l=true
server::fullstate_r=true
server::half_time=-1
server::use_offside=false
server::auto_mode=false
player::allow_mult_default_type=true
server::game_logging=true
server::game_log_version=6
server::game_log_dir=LOGDIR/A
server::game_log_fixed=true
server::game_log_fixed_name=A
server::game_log_dated=false
server::game_log_compression=0
server::text_logging=true
server::text_log_dir=LOGDIR/A
server::text_log_fixed=true
server::text_log_fixed_name=A
server::text_log_dated=false
server::text_log_compression=0
server::keepaway_logging=false
server::ball_rand=0
server::player_rand=0
server::kick_rand=0
server::wind_none=true
server::wind_force=0
server::wind_rand=0
server::coach_w_referee=false
)";

// Run C's server_param message, every parameter the physics reads, as the server sent it
// (bools as 1/0), written in the old `name : value` style.
constexpr std::string_view kRunCServerParam = R"(
back_dash_rate : 0.7
ball_accel_max : 2.7
ball_decay : 0.94
ball_rand : 0.05
ball_size : 0.085
ball_speed_max : 3
ball_stuck_area : 3
ball_weight : 0.2
catch_ban_cycle : 5
catch_probability : 1
catchable_area_l : 1.2
catchable_area_w : 1
ckick_margin : 1
coach : 1
coach_w_referee : 0
control_radius : 2
dash_angle_step : 1
dash_power_rate : 0.006
drop_ball_time : 100
effort_dec : 0.005
effort_dec_thr : 0.3
effort_inc : 0.01
effort_inc_thr : 0.6
effort_init : 1
effort_min : 0.6
extra_stamina : 50
forbid_kick_off_offside : 1
foul_cycles : 5
foul_exponent : 10
goal_width : 14.02
goalie_max_moves : 2
half_time : -1
inertia_moment : 5
kick_power_rate : 0.027
kick_rand : 0.1
kick_rand_factor_l : 1
kick_rand_factor_r : 1
kickable_margin : 0.7
max_back_tackle_power : 0
max_catch_angle : 90
max_dash_angle : 180
max_dash_power : 100
max_tackle_power : 100
maxmoment : 180
maxneckang : 90
maxneckmoment : 180
maxpower : 100
min_catch_angle : -90
min_dash_angle : -180
min_dash_power : 0
minmoment : -180
minneckang : -90
minneckmoment : -180
minpower : -100
player_accel_max : 1
player_decay : 0.4
player_rand : 0.1
player_size : 0.3
player_speed_max : 1.05
player_speed_max_min : 0.75
player_weight : 60
prand_factor_l : 1
prand_factor_r : 1
recover_dec : 0.002
recover_dec_thr : 0.3
recover_init : 1
recover_min : 0.5
side_dash_rate : 0.4
simulator_step : 100
slowness_on_top_for_left_team : 1
slowness_on_top_for_right_team : 1
stamina_capacity : 130600
stamina_inc_max : 45
stamina_max : 8000
stopped_ball_vel : 0.01
tackle_back_dist : 0
tackle_cycles : 10
tackle_dist : 2
tackle_exponent : 6
tackle_power_rate : 0.027
tackle_rand_factor : 2
tackle_width : 1.25
team_actuator_noise : 0
use_offside : 0
wind_ang : 0
wind_dir : 0
wind_force : 0
wind_none : 0
wind_rand : 0
wind_random : 0
)";

TEST(RealServerTest, RunACommandLineGivesRunAValues) {
  Params p;
  ApplyConf(kRunACommandLine, "runA.conf", &p);
  // As reported in run A's server_param / player_param messages.
  EXPECT_EQ(p.ball_rand, 0.0);
  EXPECT_EQ(p.player_rand, 0.0);
  EXPECT_EQ(p.kick_rand, 0.0);
  EXPECT_TRUE(p.wind_none);
  EXPECT_TRUE(p.coach);
  EXPECT_FALSE(p.coach_w_referee);
  EXPECT_EQ(p.half_time, -1);
  EXPECT_FALSE(p.use_offside);
  EXPECT_TRUE(p.synch_mode);
  EXPECT_TRUE(p.allow_mult_default_type);
  EXPECT_EQ(p.game_log_dir, "LOGDIR/A");
  EXPECT_EQ(p.game_log_fixed_name, "A");
  EXPECT_FALSE(p.keepaway_logging);
  // Type 0 as in run A's player_type message (kick_rand 0, the rest v19).
  PlayerType t0;
  t0.kick_rand = 0.0;
  EXPECT_EQ(DefaultPlayerType(p), t0);
  // The physics values the command line did not touch keep their v19 defaults.
  EXPECT_EQ(p.ball_decay, 0.94);
  EXPECT_EQ(p.player_speed_max, 1.05);
  EXPECT_EQ(p.stamina_capacity, 130600.0);
}

TEST(RealServerTest, RunCServerParamMatchesOurDefaults) {
  // Our defaults plus run C's command-line physics switches ...
  Params expected;
  expected.coach = true;
  expected.half_time = -1;
  expected.use_offside = false;
  // ... equal what the real server reported for every parameter the physics reads.
  Params p = expected;
  ApplyConf(kRunCServerParam, "runC_server_param.conf", &p);
  EXPECT_EQ(p, expected);
  EXPECT_EQ(ParamsHash(p), ParamsHash(expected));
}

// ---------------------------------------------------------------------------------------------
// The full listing and the hash.

TEST(ParamsToConfTest, ListsEveryParamOncePerLineWithHeader) {
  const std::string conf = ParamsToConf(Params{});
  ASSERT_FALSE(conf.empty());
  EXPECT_EQ(conf[0], '#');
  size_t assignments = 0;
  size_t pos = 0;
  while (pos < conf.size()) {
    size_t nl = conf.find('\n', pos);
    if (nl == std::string::npos) nl = conf.size();
    const std::string line = conf.substr(pos, nl - pos);
    pos = nl + 1;
    if (line.empty() || line[0] == '#') continue;
    EXPECT_TRUE(line.rfind("server::", 0) == 0 || line.rfind("player::", 0) == 0) << line;
    ++assignments;
  }
  EXPECT_EQ(assignments, ParamTable().size());
  EXPECT_NE(conf.find("\nserver::ball_decay = 0.93999999999999995\n"), std::string::npos);
  EXPECT_NE(conf.find("\nplayer::player_types = 18\n"), std::string::npos);
  EXPECT_NE(conf.find("\nserver::use_offside = true\n"), std::string::npos);
  EXPECT_NE(conf.find("\nserver::game_log_dir = \"./\"\n"), std::string::npos);
}

TEST(ParamsToConfTest, RoundTripsExactly) {
  for (const Params& p : {Params{}, Perturbed(), LoadPreset("paper")}) {
    Params q;
    ApplyConf(ParamsToConf(p), "listing.conf", &q);
    EXPECT_EQ(q, p);
    EXPECT_EQ(ParamsToConf(q), ParamsToConf(p));
  }
  // Awkward reals survive too.
  Params p;
  p.ball_decay = 0.1 + 0.2;
  p.ball_size = 1.0 / 3.0;
  p.wind_dir = 5e-324;
  p.visible_distance = 1.7976931348623157e308;  // (a row that takes any finite value)
  p.stamina_capacity = -123456.78901234567;
  Params q;
  ApplyConf(ParamsToConf(p), "listing.conf", &q);
  EXPECT_EQ(q, p);
}

TEST(ParamsHashTest, EqualParamsEqualHash) {
  EXPECT_EQ(ParamsHash(Params{}), ParamsHash(Params{}));
  EXPECT_EQ(ParamsHash(Perturbed()), ParamsHash(Perturbed()));
  Params neg_zero;
  neg_zero.wind_dir = -0.0;
  ASSERT_EQ(neg_zero, Params{});
  EXPECT_EQ(ParamsHash(neg_zero), ParamsHash(Params{}));
  EXPECT_NE(ParamsHash(Params{}), ParamsHash(Perturbed()));
}

TEST(ParamsHashTest, EverySingleParamChangesTheHash) {
  const uint64_t base = ParamsHash(Params{});
  std::set<uint64_t> seen = {base};
  for (const ParamInfo& info : ParamTable()) {
    Params p;
    std::string error;
    ASSERT_TRUE(SetParam(&p, info.name, OtherValue(p, info, 0), &error)) << error;
    ASSERT_NE(p, Params{}) << info.name;
    const uint64_t h = ParamsHash(p);
    EXPECT_NE(h, base) << info.name;
    EXPECT_TRUE(seen.insert(h).second) << info.name << " collides";
  }
}

TEST(ParamsHashTest, IsFnv1aOverNameEqualsValueLines) {
  // The documented definition: FNV-1a 64 over "name=value\n" in table order, values as GetParam
  // prints them (reals %.17g). Recomputed here independently of the library.
  for (const Params& p : {Params{}, Perturbed()}) {
    uint64_t h = 0xCBF29CE484222325ULL;
    for (const ParamInfo& info : ParamTable()) {
      const std::string line = std::string(info.name) + "=" + GetParam(p, info.name) + "\n";
      for (unsigned char c : line) h = (h ^ c) * 0x100000001B3ULL;
    }
    EXPECT_EQ(ParamsHash(p), h);
  }
}

// ---------------------------------------------------------------------------------------------
// Files, presets and the data directory.

TEST(DataDirTest, EnvironmentOverridesDefault) {
  {
    ScopedEnv env("STORMER_DATA_DIR", "/tmp/some_data_dir");
    EXPECT_EQ(DataDir(), "/tmp/some_data_dir");
  }
  {
    ScopedEnv env("STORMER_DATA_DIR", "");  // empty counts as unset
    EXPECT_FALSE(DataDir().empty());
    EXPECT_TRUE(std::filesystem::exists(DataDir() + "/params/v19.conf")) << DataDir();
  }
}

TEST(PresetTest, ShippedPresetsAreListed) {
  const std::vector<std::string> names = PresetNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "v19"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "paper"), names.end());
}

TEST(PresetTest, V19IsTheBuiltInDefaults) {
  EXPECT_EQ(LoadPreset("v19"), Params{});
  EXPECT_EQ(ParamsHash(LoadPreset("v19")), ParamsHash(Params{}));
}

TEST(PresetTest, PaperValues) {
  const Params p = LoadPreset("paper");
  Params expected;
  expected.ball_speed_max = 2.7;
  expected.player_speed_max = 1.0;
  expected.kick_rand = 0.0;
  expected.stamina_max = 4000.0;
  expected.extra_stamina = 0.0;
  expected.stamina_capacity = -1.0;
  expected.min_dash_power = -100.0;
  expected.max_dash_angle = 0.0;
  expected.min_dash_angle = 0.0;
  expected.max_catch_angle = 180.0;
  expected.min_catch_angle = -180.0;
  expected.catchable_area_l = 2.0;
  expected.tackle_dist = 2.5;
  expected.tackle_back_dist = 0.5;
  EXPECT_EQ(p, expected);
  // The server-8 constants METHODS.md §0 lists are unchanged from v19.
  EXPECT_EQ(p.kickable_margin, 0.7);
  EXPECT_EQ(p.player_size, 0.3);
  EXPECT_EQ(p.ball_size, 0.085);
  EXPECT_EQ(p.kick_power_rate, 0.027);
  EXPECT_EQ(p.ball_accel_max, 2.7);
  EXPECT_EQ(p.ball_decay, 0.94);
  EXPECT_EQ(p.ball_rand, 0.05);
  EXPECT_EQ(p.player_decay, 0.4);
  EXPECT_EQ(p.player_rand, 0.1);
  EXPECT_EQ(p.dash_power_rate, 0.006);
  EXPECT_EQ(p.inertia_moment, 5.0);
  EXPECT_EQ(p.goal_width, 14.02);
  const PlayerType t = DefaultPlayerType(p);
  EXPECT_EQ(t.player_speed_max, 1.0);
  EXPECT_EQ(t.kick_rand, 0.0);
  EXPECT_EQ(t.extra_stamina, 0.0);
  EXPECT_NE(ParamsHash(p), ParamsHash(Params{}));
}

TEST(PresetTest, UnknownPresetListsKnownOnes) {
  try {
    LoadPreset("v7");
    FAIL() << "no error";
  } catch (const ParamsError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("unknown preset 'v7' (known presets: ", 0), 0u) << msg;
    EXPECT_NE(msg.find("paper"), std::string::npos) << msg;
    EXPECT_NE(msg.find("v19"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(PresetTest, LoadsAConfFileByPath) {
  const std::string path = std::string(STORMER_SOURCE_DIR) + "/data/params/paper.conf";
  EXPECT_EQ(LoadPreset(path), LoadPreset("paper"));
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / "stormer_params_test_preset.conf";
  {
    std::ofstream out(tmp);
    out << "server::ball_decay = 0.5\n";
  }
  Params expected;
  expected.ball_decay = 0.5;
  EXPECT_EQ(LoadPreset(tmp.string()), expected);
  std::filesystem::remove(tmp);
}

TEST(ApplyConfFileTest, DirectoryIsAnErrorNamingIt) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  Params p;
  try {
    ApplyConfFile(dir, &p);
    FAIL() << "a directory was read as an empty conf";
  } catch (const ParamsError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory, not a regular file");
  }
  EXPECT_THROW(LoadPreset(dir + "/"), ParamsError);
}

TEST(ApplyConfFileTest, MissingFile) {
  Params p;
  try {
    ApplyConfFile("/nonexistent/dir/server.conf", &p);
    FAIL() << "no error";
  } catch (const ParamsError& e) {
    EXPECT_STREQ(
        e.what(),
        "/nonexistent/dir/server.conf: cannot open for reading: No such file or directory");
  }
  EXPECT_EQ(p, Params{});
  EXPECT_THROW(LoadPreset("/nonexistent/dir/x.conf"), ParamsError);
}

TEST(ApplyConfFileTest, AByteOrderMarkAtTheStartIsAccepted) {
  // Such files exist in the wild (Windows editors); with CRLF line ends too.
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() / "stormer_bom.conf";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << "\xEF\xBB\xBFserver::ball_decay = 0.5\r\n# comment\r\nserver::player_decay = 0.3\r\n";
  }
  Params p;
  ApplyConfFile(tmp.string(), &p);
  EXPECT_EQ(p.ball_decay, 0.5);
  EXPECT_EQ(p.player_decay, 0.3);
  // ApplyConf on text (a traces file's params, a test) skips it too; anywhere else it is text.
  Params q;
  ApplyConf(
      "\xEF\xBB\xBF"
      "ball_decay : 0.25\n",
      "mem.conf", &q);
  EXPECT_EQ(q.ball_decay, 0.25);
  EXPECT_THROW(ApplyConf("ball_decay = 0.25\n\xEF\xBB\xBF"
                         "ball_decay = 0.5\n",
                         "mem.conf", &q),
               ParamsError);
  std::filesystem::remove(tmp);
}

TEST(ApplyConfFileTest, DevicesPipesAndHugeFilesAreRefusedBeforeReading) {
  // --preset /dev/zero used to read until memory ran out.
  for (const char* path : {"/dev/zero", "/dev/null"}) {
    try {
      LoadPreset(path);
      ADD_FAILURE() << path;
    } catch (const ParamsError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string(path) + ": is a character device, not a regular file");
    }
  }
  const std::filesystem::path fifo = std::filesystem::temp_directory_path() / "stormer_fifo.conf";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(LoadPreset(fifo.string()), ParamsError);  // without blocking on the open
  std::filesystem::remove(fifo);
  // A file larger than the cap, even a sparse one, is refused naming its size.
  const std::filesystem::path big = std::filesystem::temp_directory_path() / "stormer_big.conf";
  std::filesystem::remove(big);
  { std::ofstream(big.string()) << "# big\n"; }
  std::filesystem::resize_file(big, kMaxConfBytes + 1);
  try {
    LoadPreset(big.string());
    ADD_FAILURE() << "a file over the cap was read";
  } catch (const ParamsError& e) {
    EXPECT_NE(std::string(e.what()).find(big.string() + ": is larger than the 1.0 MiB"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(big);
}

TEST(ApplyConfFileTest, ErrorsNameThePath) {
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / "stormer_params_test_bad.conf";
  {
    std::ofstream out(tmp);
    out << "# header\nserver::ball_decay = 0.5\nserver::ball_sise = 1\n";
  }
  Params p;
  try {
    ApplyConfFile(tmp.string(), &p);
    FAIL() << "no error";
  } catch (const ParamsError& e) {
    EXPECT_EQ(std::string(e.what()), tmp.string() + ":3: unknown parameter 'ball_sise'");
  }
  EXPECT_EQ(p, Params{});
  std::filesystem::remove(tmp);
}

}  // namespace
}  // namespace stormer::sim
