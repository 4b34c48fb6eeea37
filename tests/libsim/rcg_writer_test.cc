// Tests of libsim/rcg_writer: the parameter, player-type and show lines against RCG.md's
// verbatim examples, a hand-made episode (ball moving, a goal with the clock standing still, a
// score change, messages) written in v6 and v5 and read back, and the atomic-file guarantees.
#include "libsim/rcg_writer.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/world_state.h"

namespace stormer::sim {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

bool Exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::vector<std::string> ListDir(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") names.push_back(n);
    }
    ::closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// A fresh scratch directory per test.
class RcgWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = ::testing::TempDir() + "/rcg_writer_test.XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    for (const std::string& n : ListDir(dir_)) {
      const std::string p = dir_ + "/" + n;
      ::chmod(p.c_str(), 0700);
      for (const std::string& m : ListDir(p)) ::unlink((p + "/" + m).c_str());
      ::rmdir(p.c_str());
      ::unlink(p.c_str());
    }
    ::rmdir(dir_.c_str());
  }
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }

  std::string dir_;
};

RcgSettings FixedSettings(int version = 6) {
  RcgSettings s;
  s.version = version;
  s.start_date = "202612120704";
  return s;
}

// The parameter names of a `(record (name value)...)` line, in order.
std::vector<std::string> GroupNames(const std::string& line) {
  std::vector<std::string> names;
  for (size_t i = line.find("(", 1); i != std::string::npos; i = line.find(")(", i)) {
    if (line[i] == ')') ++i;
    const size_t sp = line.find(' ', i);
    names.push_back(line.substr(i + 1, sp - i - 1));
    i = sp;
  }
  return names;
}

TEST(RcgParamLineTest, ServerParamsAreCompleteSortedAndPrintedAsTheServerDoes) {
  const Params params;
  const std::string line = RcgServerParamLine(params);
  EXPECT_EQ(line.rfind("(server_param (", 0), 0u);
  EXPECT_EQ(line.back(), ')');
  for (const char* g :
       {"(ball_decay 0.94)", "(ball_speed_max 3)", "(audio_cut_dist 50)", "(auto_mode 0)",
        "(back_passes 1)", "(land_dist_noise_rate 0.00125)", "(log_date_format \"%Y%m%d%H%M%S-\")",
        "(fixed_teamname_l \"\")", "(stamina_capacity 130600)", "(min_catch_angle -90)",
        "(keepaway_start -1)", "(game_log_dir \"./\")"}) {
    EXPECT_NE(line.find(g), std::string::npos) << g;
  }
  const std::vector<std::string> names = GroupNames(line);
  int rows = 0;
#define STORMER_COUNT(kind, name, ...) ++rows;
  STORMER_SERVER_PARAMS(STORMER_COUNT)
  EXPECT_EQ(static_cast<int>(names.size()), rows);
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());

  const std::string pline = RcgPlayerParamLine(params);
  EXPECT_EQ(pline.rfind("(player_param (allow_mult_default_type 0)(", 0), 0u);
  for (const char* g : {"(player_types 18)", "(new_stamina_inc_max_delta_factor -6000)",
                        "(new_dash_power_rate_delta_max 0.0008)", "(subs_max 3)"}) {
    EXPECT_NE(pline.find(g), std::string::npos) << g;
  }
  const std::vector<std::string> pnames = GroupNames(pline);
  rows = 0;
  STORMER_PLAYER_PARAMS(STORMER_COUNT)
#undef STORMER_COUNT
  EXPECT_EQ(static_cast<int>(pnames.size()), rows);
  EXPECT_TRUE(std::is_sorted(pnames.begin(), pnames.end()));
}

TEST(RcgParamLineTest, ChangedValuesAndUnwritableStrings) {
  Params params;
  params.ball_decay = 0.123456789;
  params.half_time = -1;
  params.use_offside = false;
  params.team_l_start = "./start.sh";
  const std::string line = RcgServerParamLine(params);
  EXPECT_NE(line.find("(ball_decay 0.123457)"), std::string::npos);
  EXPECT_NE(line.find("(half_time -1)"), std::string::npos);
  EXPECT_NE(line.find("(use_offside 0)"), std::string::npos);
  EXPECT_NE(line.find("(team_l_start \"./start.sh\")"), std::string::npos);
  params.team_l_start = "say \"hi\"";
  EXPECT_THROW(RcgServerParamLine(params), std::invalid_argument);
  params.team_l_start = "a\nb";
  EXPECT_THROW(RcgServerParamLine(params), std::invalid_argument);
}

TEST(RcgPlayerTypeLineTest, MatchesTheServersType0Line) {
  // RCG.md §11 (recorded with kick_rand=0).
  PlayerType t;
  t.kick_rand = 0.0;
  EXPECT_EQ(RcgPlayerTypeLine(0, t),
            "(player_type (id 0)(player_speed_max 1.05)(stamina_inc_max 45)(player_decay 0.4)"
            "(inertia_moment 5)(dash_power_rate 0.006)(player_size 0.3)(kickable_margin 0.7)"
            "(kick_rand 0)(extra_stamina 50)(effort_max 1)(effort_min 0.6)"
            "(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1)"
            "(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)"
            "(team_too_far_length 125.096)(player_max_observation_length 125.096)"
            "(ball_vel_far_length 20)(ball_vel_too_far_length 40)"
            "(ball_max_observation_length 125.096)(flag_chg_far_length 20)"
            "(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)"
            "(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)"
            "(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125))");
  t.player_decay = 0.4567891;
  EXPECT_NE(RcgPlayerTypeLine(7, t).find("(id 7)(player_speed_max 1.05)(stamina_inc_max 45)"
                                         "(player_decay 0.456789)"),
            std::string::npos);
}

TEST(RcgShowLineTest, EntriesMatchTheServersFormat) {
  const Params params;
  WorldState s;
  s.time = 1;
  s.ball.pos = {48.09274, 0.0};
  s.ball.vel = {2.34306, -0.000001};  // rounds to -0, printed "-0" as the server does
  const int i = s.AddPlayer(params, Side::kLeft, 1, {45.0, 0.0});
  s.players[i].state_bits = kKick;  // kStand must be added
  s.players[i].counts.kick = 1;
  const int g = s.AddPlayer(params, Side::kRight, 1, {-10.0, 38.0});
  s.players[g].goalie = true;
  s.players[g].state_bits = 0;

  const std::string v6 = RcgShowLine(params, s, 6);
  EXPECT_EQ(v6.rfind("(show 1 ((b) 48.0927 0 2.3431 -0) ((l 1) 0 0x3 45 0 0 0 0 0 (v h 90) "
                     "(fp 0 0) (s 8000 1 1 130600) (c 1 0 0 0 0 0 0 0 0 0 0 0)) ((l 2) 0 0 ",
                     0),
            0u)
      << v6;
  EXPECT_NE(v6.find(" ((l 3) 0 0 -9 -37 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) "
                    "(c 0 0 0 0 0 0 0 0 0 0 0 0)) "),
            std::string::npos);
  EXPECT_NE(v6.find(" ((r 1) 0 0x9 -10 38 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) "
                    "(c 0 0 0 0 0 0 0 0 0 0 0 0)) "),
            std::string::npos);
  EXPECT_TRUE(
      v6.ends_with(" ((r 11) 0 0 33 -37 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) "
                   "(c 0 0 0 0 0 0 0 0 0 0 0 0)))"));

  const std::string v5 = RcgShowLine(params, s, 5);
  EXPECT_NE(v5.find(" ((l 1) 0 0x3 45 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) "
                    "(c 1 0 0 0 0 0 0 0 0 0 0)) "),
            std::string::npos);
  EXPECT_EQ(v5.find("(fp"), std::string::npos);

  // Angles: body global in degrees (normalised), neck relative, both to 1e-3.
  s.players[i].body = Deg2Rad(-123.45678);
  s.players[i].neck = Deg2Rad(45.0);
  s.players[i].pos = {-0.00004, 12.34567};
  s.players[i].stamina = 7998.2871;
  EXPECT_NE(RcgShowLine(params, s, 6)
                .find("((l 1) 0 0x3 -0 12.3457 0 0 -123.457 45 (v h 90) (fp 0 0) "
                      "(s 7998.29 1 1 130600)"),
            std::string::npos);
}

TEST(RcgShowLineTest, RejectsMalformedStates) {
  const Params params;
  WorldState s;
  s.AddPlayer(params, Side::kLeft, 12, {});
  EXPECT_THROW(RcgShowLine(params, s, 6), std::invalid_argument);
  s.players[0].unum = 0;
  EXPECT_THROW(RcgShowLine(params, s, 6), std::invalid_argument);
  s.players[0].unum = 4;
  s.AddPlayer(params, Side::kLeft, 4, {});
  EXPECT_THROW(RcgShowLine(params, s, 6), std::invalid_argument);
  s.players[1].side = Side::kRight;
  EXPECT_NO_THROW(RcgShowLine(params, s, 6));
  EXPECT_THROW(RcgShowLine(params, s, 4), std::invalid_argument);
}

TEST(RcgShowLineTest, RejectsNonFiniteValues) {
  const Params params;
  WorldState s;
  s.AddPlayer(params, Side::kLeft, 1, {});
  EXPECT_NO_THROW(RcgShowLine(params, s, 6));
  s.ball.vel.x = std::nan("");
  EXPECT_THROW(RcgShowLine(params, s, 6), std::invalid_argument);
  s.ball.vel.x = 0.0;
  s.players[0].stamina = std::numeric_limits<double>::infinity();
  EXPECT_THROW(RcgShowLine(params, s, 6), std::invalid_argument);
}

TEST(RcgWriterParamsTest, RefusesImpossibleParams) {
  Params params;
  params.ball_speed_max = 0.0;
  EXPECT_THROW(RcgWriter(::testing::TempDir() + "/never_written.rcg", params),
               std::invalid_argument);
}

// A small hand-made episode: 2 left players (1 a goalie), 2 right players (one of type 3),
// the ball rolling into the right goal; after_goal_l with the clock standing still for three
// cycles, then kick_off_r and play_on.
std::vector<WorldState> Episode(const Params& params) {
  std::vector<WorldState> states;
  WorldState s;
  s.mode = PlayMode::kPlayOn;
  s.time = 1;
  s.cycle = 1;
  const int gk = s.AddPlayer(params, Side::kLeft, 1, {-50.0, 0.0});
  s.players[gk].goalie = true;
  const int striker = s.AddPlayer(params, Side::kLeft, 9, {45.123456, -3.98765}, Deg2Rad(30.0));
  s.players[striker].vel = {0.123456, -0.0654321};
  s.players[striker].neck = Deg2Rad(-60.5);
  s.players[striker].stamina = 7001.234567;
  s.players[striker].effort = 0.987654321;
  s.players[striker].recovery = 0.9;
  s.players[striker].capacity = 123456.789;
  s.players[striker].counts.kick = 3;
  s.players[striker].counts.dash = 10;
  s.players[striker].counts.change_focus = 2;
  const int r1 = s.AddPlayer(params, Side::kRight, 1, {50.0, 1.0}, kPi);
  s.players[r1].goalie = true;
  const int r5 = s.AddPlayer(params, Side::kRight, 5, {20.0, 10.0}, Deg2Rad(-90.0));
  s.players[r5].type_id = 3;
  s.players[r5].type.player_decay = 0.45;
  s.players[r5].type.kickable_margin = 0.75;
  s.ball.pos = {46.0, -3.5};
  s.ball.vel = {2.5, 0.1};
  states.push_back(s);
  for (int k = 0; k < 2; ++k) {  // the ball rolls
    s.ball.pos += s.ball.vel;
    s.ball.vel *= params.ball_decay;
    s.players[striker].state_bits = k == 0 ? kStand | kKick : kStand;
    ++s.time;
    ++s.cycle;
    states.push_back(s);
  }
  // Goal: time 4, then three stopped cycles with the same time while players move.
  s.ball.pos = {52.6383, -3.2};
  s.ball.vel = {0.0, 0.0};
  s.mode = PlayMode::kAfterGoalL;
  s.score_l = 1;
  ++s.time;
  ++s.cycle;
  states.push_back(s);
  for (int k = 0; k < 3; ++k) {
    s.players[striker].pos.x -= 0.5;
    ++s.cycle;
    states.push_back(s);
  }
  s.mode = PlayMode::kKickOffR;
  s.ball.pos = {0.0, 0.0};
  ++s.time;
  ++s.cycle;
  states.push_back(s);
  s.mode = PlayMode::kPlayOn;
  s.ball.vel = {-1.0, 0.0};
  ++s.time;
  ++s.cycle;
  states.push_back(s);
  return states;
}

void ExpectSameSlots(const WorldState& s, const RcgShow& show, const Params& params, int version) {
  ASSERT_EQ(show.players.size(), 22u);
  EXPECT_EQ(show.time, s.time);
  EXPECT_NEAR(show.ball_pos.x, s.ball.pos.x, 1e-4);
  EXPECT_NEAR(show.ball_pos.y, s.ball.pos.y, 1e-4);
  EXPECT_NEAR(show.ball_vel.x, s.ball.vel.x, 1e-4);
  EXPECT_NEAR(show.ball_vel.y, s.ball.vel.y, 1e-4);
  for (int slot = 0; slot < 22; ++slot) {
    const RcgPlayerEntry& e = show.players[slot];
    const Side side = slot < 11 ? Side::kLeft : Side::kRight;
    const int unum = slot % 11 + 1;
    EXPECT_EQ(e.side, side);
    EXPECT_EQ(e.unum, unum);
    EXPECT_EQ(e.has_focus, version == 6);
    EXPECT_EQ(e.counts.size(), version == 6 ? 12u : 11u);
    EXPECT_EQ(e.view_quality, 'h');
    EXPECT_EQ(e.view_width, 90.0);
    const Player* p = nullptr;
    for (int i = 0; i < s.num_players; ++i) {
      if (s.players[i].side == side && s.players[i].unum == unum) p = &s.players[i];
    }
    if (p == nullptr) {
      EXPECT_EQ(e.type, 0);
      EXPECT_EQ(e.state, 0u);
      EXPECT_EQ(e.pos.x, (side == Side::kLeft ? -3.0 : 3.0) * unum);
      EXPECT_EQ(e.pos.y, -37.0);
      EXPECT_EQ(e.vel.x, 0.0);
      EXPECT_EQ(e.body, 0.0);
      EXPECT_EQ(e.stamina, params.stamina_max);
      EXPECT_EQ(e.effort, 1.0);
      EXPECT_EQ(e.recovery, 1.0);
      EXPECT_EQ(e.capacity, params.stamina_capacity);
      for (int c : e.counts) EXPECT_EQ(c, 0);
      continue;
    }
    SCOPED_TRACE("slot " + std::to_string(slot));
    EXPECT_EQ(e.type, p->type_id);
    EXPECT_EQ(e.state, p->state_bits | kStand | (p->goalie ? kGoalie : 0u));
    EXPECT_NEAR(e.pos.x, p->pos.x, 1e-4);
    EXPECT_NEAR(e.pos.y, p->pos.y, 1e-4);
    EXPECT_NEAR(e.vel.x, p->vel.x, 1e-4);
    EXPECT_NEAR(e.vel.y, p->vel.y, 1e-4);
    EXPECT_NEAR(e.body, Rad2Deg(p->body), 1e-3);
    EXPECT_NEAR(e.neck, Rad2Deg(p->neck), 1e-3);
    EXPECT_NEAR(e.stamina, p->stamina, 5e-6 * p->stamina);
    EXPECT_NEAR(e.effort, p->effort, 5e-6);
    EXPECT_NEAR(e.recovery, p->recovery, 5e-6);
    EXPECT_NEAR(e.capacity, p->capacity, 5e-6 * p->capacity);
    const CommandCounts& c = p->counts;
    const std::vector<int> want = {c.kick,   c.dash,      c.turn,        c.catch_,
                                   c.move,   c.turn_neck, c.change_view, c.say,
                                   c.tackle, c.pointto,   c.attentionto, c.change_focus};
    EXPECT_EQ(e.counts, std::vector<int>(want.begin(), want.begin() + e.counts.size()));
  }
}

void CheckEpisodeFile(const std::string& path, int version) {
  const Params params;
  const std::vector<WorldState> states = Episode(params);
  const std::string text = ReadFile(path);

  // Line structure: LF only, no blank line, exactly one LF at the end.
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text[text.size() - 2], '\n');
  EXPECT_EQ(text.find("\n\n"), std::string::npos);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find('\t'), std::string::npos);
  const std::vector<std::string> lines = Lines(text);
  ASSERT_GT(lines.size(), 22u);
  EXPECT_EQ(lines[0], version == 6 ? "ULG6" : "ULG5");
  EXPECT_EQ(lines[1].rfind("(server_param (audio_cut_dist 50)(auto_mode 0)(back_dash_rate 0.7)", 0),
            0u);
  EXPECT_NE(lines[1].find("(game_log_version " + std::to_string(version) + ")"), std::string::npos);
  EXPECT_EQ(lines[2].rfind("(player_param ", 0), 0u);
  for (int id = 0; id < 18; ++id) {
    EXPECT_EQ(lines[3 + id].rfind("(player_type (id " + std::to_string(id) + ")", 0), 0u);
  }
  if (version == 5) {
    EXPECT_EQ(text.find("(fp"), std::string::npos);
  }

  const RcgLog log = ReadRcg(path);
  EXPECT_EQ(log.version, version);
  EXPECT_EQ(log.server_params.size(), GroupNames(RcgServerParamLine(params)).size());
  ASSERT_EQ(log.player_types.size(), 18u);
  // Type 3 is the right #5's, every other id type 0.
  auto type_value = [&](int id, const std::string& name) {
    for (const RcgParam& p : log.player_types[id]) {
      if (p.name == name) return p.value;
    }
    return std::string("?");
  };
  EXPECT_EQ(type_value(3, "player_decay"), "0.45");
  EXPECT_EQ(type_value(3, "kickable_margin"), "0.75");
  EXPECT_EQ(type_value(2, "player_decay"), "0.4");
  EXPECT_EQ(type_value(17, "kickable_margin"), "0.7");

  // One show per state, values round-trip within the quantisation; T never decreases.
  ASSERT_EQ(log.shows.size(), states.size());
  for (size_t k = 0; k < states.size(); ++k) {
    SCOPED_TRACE("show " + std::to_string(k));
    ExpectSameSlots(states[k], log.shows[k], params, version);
    if (k > 0) {
      EXPECT_GE(log.shows[k].time, log.shows[k - 1].time);
    }
  }
  for (size_t k = 1; k < lines.size(); ++k) {
    // Every record's T (second token) is >= the previous record's.
    auto time_of = [](const std::string& l) {
      const size_t a = l.find(' ') + 1;
      return std::stoi(l.substr(a, l.find(' ', a) - a));
    };
    if (k > 21) {
      EXPECT_GE(time_of(lines[k]), time_of(lines[k - 1])) << lines[k];
    }
  }

  // Play modes: only on the first cycle and on change, right before their show.
  ASSERT_EQ(log.playmodes.size(), 4u);
  const std::vector<std::pair<int, PlayMode>> want_modes = {{0, PlayMode::kPlayOn},
                                                            {3, PlayMode::kAfterGoalL},
                                                            {7, PlayMode::kKickOffR},
                                                            {8, PlayMode::kPlayOn}};
  for (size_t k = 0; k < want_modes.size(); ++k) {
    const RcgPlayModeRecord& r = log.playmodes[k];
    EXPECT_EQ(r.show_index, want_modes[k].first);
    EXPECT_EQ(r.mode, want_modes[k].second);
    ASSERT_LT(r.show_index, static_cast<int>(log.shows.size()));
    EXPECT_EQ(r.time, log.shows[r.show_index].time);
    EXPECT_LT(r.line, log.shows[r.show_index].line);
  }
  EXPECT_EQ(lines[log.playmodes[1].line - 1], "(playmode 4 goal_l)");

  // Team lines: the first cycle, the score change (after the playmode line), the close.
  ASSERT_EQ(log.teams.size(), 3u);
  EXPECT_EQ(log.teams[0].show_index, 0);
  EXPECT_EQ(log.teams[1].show_index, 3);
  EXPECT_EQ(log.teams[1].line, log.playmodes[1].line + 1);
  EXPECT_EQ(log.teams[1].line + 1, log.shows[3].line);
  EXPECT_EQ(lines[log.teams[1].line - 1], "(team 4 stormer_l stormer_r 1 0)");
  EXPECT_EQ(log.teams[2].show_index, static_cast<int>(log.shows.size()));
  for (const RcgTeamRecord& t : log.teams) {
    EXPECT_EQ(t.team_l, "stormer_l");
    EXPECT_EQ(t.team_r, "stormer_r");
  }
  // Stopped clock: the scoring cycle plus three stopped cycles all carry T = 4.
  for (int k = 3; k <= 6; ++k) EXPECT_EQ(log.shows[k].time, 4);
  EXPECT_EQ(log.shows[7].time, 5);

  // Messages and the close.
  ASSERT_EQ(log.messages.size(), 4u);
  EXPECT_EQ(log.messages[0].text, "referee: (kick_off \"l\") line two");
  EXPECT_EQ(log.messages[0].show_index, 0);
  EXPECT_EQ(log.messages[0].line, 22);  // after the 18 player types, before the first playmode
  EXPECT_EQ(log.messages[1].text, "goal_l_1");
  EXPECT_EQ(log.messages[1].show_index, 3);
  EXPECT_LT(log.messages[1].line, log.playmodes[1].line);
  EXPECT_EQ(log.messages[1].board, 1);
  EXPECT_EQ(log.messages[2].text, "(reach (r 1) 1.5 -2 3)");  // the log board
  EXPECT_EQ(log.messages[2].board, 2);
  EXPECT_EQ(log.messages[2].show_index, 5);
  EXPECT_EQ(lines[lines.size() - 2],
            "(msg 6 1 \"(result 202612120704 stormer_l_1-vs-stormer_r_0)\")");
  EXPECT_EQ(lines.back(), "(team 6 stormer_l stormer_r 1 0)");
}

void WriteEpisode(const std::string& path, int version) {
  const Params params;
  RcgWriter w(path, params, FixedSettings(version));
  const std::vector<WorldState> states = Episode(params);
  w.Message(1, "referee: (kick_off \"l\")\nline two");
  for (size_t k = 0; k < states.size(); ++k) {
    if (k == 3) w.Message(states[k].time, "goal_l_1");
    if (k == 5) w.Message(states[k].time, "(reach (r 1) 1.5 -2 3)", 2);
    w.Write(states[k]);
  }
  EXPECT_FALSE(Exists(path));  // nothing at the path before Close
  EXPECT_EQ(w.shows_written(), static_cast<int>(states.size()));
  w.Close();
  EXPECT_TRUE(w.closed());
}

TEST_F(RcgWriterTest, V6EpisodeRoundTrips) {
  const std::string path = Path("game.rcg");
  WriteEpisode(path, 6);
  CheckEpisodeFile(path, 6);
  EXPECT_EQ(ListDir(dir_), std::vector<std::string>{"game.rcg"});  // no temporary left
}

TEST_F(RcgWriterTest, V5EpisodeRoundTrips) {
  const std::string path = Path("game5.rcg");
  WriteEpisode(path, 5);
  CheckEpisodeFile(path, 5);
}

TEST_F(RcgWriterTest, SameInputGivesTheSameBytes) {
  WriteEpisode(Path("a.rcg"), 6);
  WriteEpisode(Path("b.rcg"), 6);
  EXPECT_EQ(ReadFile(Path("a.rcg")), ReadFile(Path("b.rcg")));
}

TEST_F(RcgWriterTest, CloseWithoutCyclesGivesAValidFile) {
  const Params params;
  RcgSettings settings = FixedSettings();
  settings.team_r.clear();  // an absent team is written "null"
  RcgWriter w(Path("empty.rcg"), params, settings);
  w.Close();
  const std::vector<std::string> lines = Lines(ReadFile(Path("empty.rcg")));
  ASSERT_EQ(lines.size(), 23u);
  EXPECT_EQ(lines[21], "(msg 0 1 \"(result 202612120704 stormer_l_0-vs-null_0)\")");
  EXPECT_EQ(lines[22], "(team 0 stormer_l null 0 0)");
  const RcgLog log = ReadRcg(Path("empty.rcg"));
  EXPECT_TRUE(log.shows.empty());
  EXPECT_EQ(log.player_types.size(), 18u);
}

TEST_F(RcgWriterTest, DefaultStartDateIsTheCurrentUtcMinute) {
  const Params params;
  RcgWriter w(Path("d.rcg"), params);
  w.Close();
  const std::vector<std::string> lines = Lines(ReadFile(Path("d.rcg")));
  const std::string& msg = lines[lines.size() - 2];
  ASSERT_EQ(msg.rfind("(msg 0 1 \"(result ", 0), 0u);
  const std::string date = msg.substr(18, 12);
  EXPECT_TRUE(std::all_of(date.begin(), date.end(), ::isdigit)) << date;
  EXPECT_EQ(msg[30], ' ');
  EXPECT_GE(date, "202601010000");
}

TEST_F(RcgWriterTest, AbandonedWriterLeavesNothingAndKeepsAnExistingFile) {
  const Params params;
  const std::vector<WorldState> states = Episode(params);
  {
    RcgWriter w(Path("new.rcg"), params, FixedSettings());
    w.Write(states[0]);
    EXPECT_TRUE(Exists(w.temp_path()));
  }
  EXPECT_TRUE(ListDir(dir_).empty());

  WriteFile(Path("old.rcg"), "precious\n");
  {
    RcgWriter w(Path("old.rcg"), params, FixedSettings());
    for (const WorldState& s : states) w.Write(s);
  }
  EXPECT_EQ(ReadFile(Path("old.rcg")), "precious\n");
  EXPECT_EQ(ListDir(dir_), std::vector<std::string>{"old.rcg"});

  // A closed writer replaces it.
  RcgWriter w(Path("old.rcg"), params, FixedSettings());
  w.Write(states[0]);
  w.Close();
  EXPECT_EQ(ReadRcg(Path("old.rcg")).shows.size(), 1u);
  EXPECT_EQ(ListDir(dir_), std::vector<std::string>{"old.rcg"});
}

TEST_F(RcgWriterTest, UnwritableLocationsThrowNamingThePath) {
  const Params params;
  WriteFile(Path("plain_file"), "x");
  for (const std::string& path : {Path("plain_file/game.rcg"), Path("missing/game.rcg")}) {
    try {
      RcgWriter w(path, params, FixedSettings());
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  if (::geteuid() != 0) {  // root may write into a read-only directory
    const std::string ro = Path("ro");
    ASSERT_EQ(::mkdir(ro.c_str(), 0500), 0);
    EXPECT_THROW(RcgWriter(ro + "/game.rcg", params, FixedSettings()), std::runtime_error);
  }
  // A directory, a named pipe or a device (through a link to /dev/null) is refused at once and
  // never replaced.
  ASSERT_EQ(::mkdir(Path("is_dir.rcg").c_str(), 0700), 0);
  ASSERT_EQ(::mkfifo(Path("fifo.rcg").c_str(), 0600), 0);
  ASSERT_EQ(::symlink("/dev/null", Path("null.rcg").c_str()), 0);
  for (const char* name : {"is_dir.rcg", "fifo.rcg", "null.rcg"}) {
    try {
      RcgWriter bad(Path(name), params, FixedSettings());
      ADD_FAILURE() << "no exception for " << name;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(Path(name)), std::string::npos) << e.what();
    }
  }
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  // A path that becomes a directory while the log is written is not replaced either: Close
  // fails and the temporary file is removed.
  RcgWriter w(Path("later_dir.rcg"), params, FixedSettings());
  const std::string tmp = w.temp_path();
  EXPECT_TRUE(Exists(tmp));
  ASSERT_EQ(::mkdir(Path("later_dir.rcg").c_str(), 0700), 0);
  try {
    w.Close();
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(Path("later_dir.rcg")), std::string::npos) << e.what();
  }
  EXPECT_FALSE(Exists(tmp));
  EXPECT_THROW(w.Write(Episode(params)[0]), std::runtime_error);  // failed for good
}

TEST_F(RcgWriterTest, RejectsBadArgumentsWithoutWritingAnything) {
  const Params params;
  RcgSettings bad = FixedSettings();
  bad.version = 4;
  EXPECT_THROW(RcgWriter(Path("x.rcg"), params, bad), std::invalid_argument);
  bad = FixedSettings();
  bad.team_l = "two words";
  EXPECT_THROW(RcgWriter(Path("x.rcg"), params, bad), std::invalid_argument);
  bad.team_l = std::string(32, 'a');
  EXPECT_THROW(RcgWriter(Path("x.rcg"), params, bad), std::invalid_argument);
  bad = FixedSettings();
  bad.start_date = "2026-01-01";
  EXPECT_THROW(RcgWriter(Path("x.rcg"), params, bad), std::invalid_argument);
  EXPECT_TRUE(ListDir(dir_).empty());

  // Time going backwards and malformed states are refused; the writer stays usable.
  const std::vector<WorldState> states = Episode(params);
  RcgWriter w(Path("x.rcg"), params, FixedSettings());
  w.Write(states[2]);
  EXPECT_THROW(w.Write(states[0]), std::invalid_argument);
  EXPECT_THROW(w.Message(1, "late"), std::invalid_argument);
  EXPECT_THROW(w.Message(states[2].time, "board 3", 3), std::invalid_argument);
  EXPECT_THROW(w.Message(states[2].time, "board 0", 0), std::invalid_argument);
  WorldState dup = states[2];
  dup.players[1].unum = 1;  // two left #1
  EXPECT_THROW(w.Write(dup), std::invalid_argument);
  w.Write(states[3]);
  w.Close();
  w.Close();  // a second Close does nothing
  EXPECT_THROW(w.Write(states[4]), std::logic_error);
  const RcgLog log = ReadRcg(Path("x.rcg"));
  ASSERT_EQ(log.shows.size(), 2u);
  EXPECT_EQ(log.shows[0].time, 3);
  EXPECT_EQ(log.shows[1].time, 4);
}

TEST_F(RcgWriterTest, MovedWriterKeepsWriting) {
  const Params params;
  const std::vector<WorldState> states = Episode(params);
  RcgWriter a(Path("m.rcg"), params, FixedSettings());
  a.Write(states[0]);
  RcgWriter b(std::move(a));
  b.Write(states[1]);
  RcgWriter c(Path("other.rcg"), params, FixedSettings());
  c = std::move(b);  // discards other.rcg's temporary
  c.Write(states[2]);
  c.Close();
  EXPECT_EQ(ReadRcg(Path("m.rcg")).shows.size(), 3u);
  EXPECT_EQ(ListDir(dir_), std::vector<std::string>{"m.rcg"});
}

TEST(RcgReaderTest, RejectsWhatTheWriterNeverWrites) {
  const std::string head = "ULG6\n(playmode 1 play_on)\n";
  EXPECT_NO_THROW(ParseRcg(head, "ok.rcg"));
  EXPECT_THROW(ParseRcg("ULG7\n", "a.rcg"), std::runtime_error);
  EXPECT_THROW(ParseRcg(head + "\n", "a.rcg"), std::runtime_error);                   // blank line
  EXPECT_THROW(ParseRcg("ULG6\n(playmode 1 play_on)", "a.rcg"), std::runtime_error);  // no LF
  EXPECT_THROW(ParseRcg("ULG6\r\n", "a.rcg"), std::runtime_error);
  EXPECT_THROW(ParseRcg(head + "(draw 1)\n", "a.rcg"), std::runtime_error);
  EXPECT_THROW(ParseRcg(head + "(playmode 1 no_such_mode)\n", "a.rcg"), std::runtime_error);
  try {
    ParseRcg(head + "(team 1 a b 0)\n", "bad.rcg");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.rcg:3: ", 0), 0u) << e.what();
  }
  EXPECT_THROW(ReadRcg("/nonexistent/x.rcg"), std::runtime_error);
}

}  // namespace
}  // namespace stormer::sim
