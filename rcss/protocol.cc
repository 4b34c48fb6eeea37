#include "rcss/protocol.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "libio/files.h"

namespace stormer::rcss {
namespace {

constexpr int kMaxDepth = 8;  // the server nests at most 4 levels

[[noreturn]] void Bad(const sim::Sexp& where, const std::string& why) {
  throw ProtocolError(why + " in '" + ClipMessage(where.text) + "'");
}

const sim::Sexp& Item(const sim::Sexp& list, size_t i) {
  if (!list.is_list() || i >= list.items.size()) {
    Bad(list, "expected at least " + std::to_string(i + 1) + " items");
  }
  return list.items[i];
}

double Number(const sim::Sexp& list, size_t i, std::string_view what) {
  const sim::Sexp& s = Item(list, i);
  double v = 0.0;
  const char* end = s.text.data() + s.text.size();
  const auto r = std::from_chars(s.text.data(), end, v);
  if (!s.is_atom() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) {
    Bad(list, std::string(what) + " '" + io::Clip(s.text) + "' is not a number");
  }
  return v;
}

int Int(const sim::Sexp& list, size_t i, std::string_view what) {
  const sim::Sexp& s = Item(list, i);
  int v = 0;
  const char* end = s.text.data() + s.text.size();
  const auto r = std::from_chars(s.text.data(), end, v);
  if (!s.is_atom() || r.ec != std::errc() || r.ptr != end) {
    Bad(list, std::string(what) + " '" + io::Clip(s.text) + "' is not an integer");
  }
  return v;
}

std::string_view Word(const sim::Sexp& list, size_t i, std::string_view what) {
  const sim::Sexp& s = Item(list, i);
  if (!s.is_atom()) Bad(list, "expected " + std::string(what));
  return s.text;
}

void ExpectHead(const sim::Sexp& m, std::string_view head) {
  if (m.head() != head) Bad(m, "expected a (" + std::string(head) + " ...) message");
}

sim::PlayMode Mode(const sim::Sexp& list, size_t i) {
  const std::string_view name = Word(list, i, "a play mode");
  // the fullstate's own names for a goalie holding the ball (a free kick of its side)
  if (name == "goalie_catch_ball_l") return sim::PlayMode::kFreeKickL;
  if (name == "goalie_catch_ball_r") return sim::PlayMode::kFreeKickR;
  const std::optional<sim::PlayMode> mode = sim::ParsePlayMode(name);
  if (!mode) Bad(list, "unknown play mode '" + io::Clip(name) + "'");
  return *mode;
}

sim::Side SideOf(const sim::Sexp& list, size_t i) {
  const std::string_view s = Word(list, i, "a side");
  if (s == "l") return sim::Side::kLeft;
  if (s == "r") return sim::Side::kRight;
  Bad(list, "side '" + io::Clip(s) + "' is neither l nor r");
}

// The ball group ((b) X Y VX VY) of a seen world.
void ReadBall(const sim::Sexp& b, SeenWorld* w) {
  w->ball_pos = {Number(b, 1, "ball x"), Number(b, 2, "ball y")};
  w->ball_vel = {Number(b, 3, "ball vx"), Number(b, 4, "ball vy")};
}

// The optional trailing flags of a player entry: k / t / f, y / r. They follow the neck (item
// 6), an arm's two numbers if it points, and the (focus_point ..) and (stamina ..) groups.
void ReadFlags(const sim::Sexp& e, SeenPlayer* p) {
  size_t from = 7;
  while (from < e.items.size() && e.items[from].is_atom() && !e.items[from].text.empty() &&
         (std::isdigit(static_cast<unsigned char>(e.items[from].text[0])) ||
          e.items[from].text[0] == '-')) {
    ++from;
  }
  for (size_t i = from; i < e.items.size(); ++i) {
    const sim::Sexp& f = e.items[i];
    if (!f.is_atom()) continue;  // (focus_point ..), (stamina ..)
    if (f.text == "k" || f.text == "t" || f.text == "f") {
      p->action = f.text[0];
    } else if (f.text == "y" || f.text == "r") {
      p->card = f.text[0];
    } else {
      Bad(e, "unknown player flag '" + io::Clip(f.text) + "'");
    }
  }
}

}  // namespace

std::string ClipMessage(std::string_view text) { return io::Clip(text, 80); }

sim::Sexp ParseMessage(std::string_view text) {
  while (!text.empty() && text.back() == '\0') text.remove_suffix(1);
  std::vector<sim::Sexp> lists;
  std::string error;
  if (!sim::ReadSexps(text, kMaxDepth, &lists, &error)) {
    throw ProtocolError(error + " in '" + ClipMessage(text) + "'");
  }
  if (lists.size() != 1) {
    throw ProtocolError("expected one message, got " + std::to_string(lists.size()) + " in '" +
                        ClipMessage(text) + "'");
  }
  return std::move(lists[0]);
}

PlayerInit ParsePlayerInit(const sim::Sexp& m) {
  if (m.head() == "error") {
    const std::string why = m.items.size() > 1 ? std::string(m.items[1].text) : "(no reason)";
    throw ProtocolError("the server refused the player: " + io::Clip(why, 80));
  }
  ExpectHead(m, "init");
  PlayerInit init;
  init.side = SideOf(m, 1);
  init.unum = Int(m, 2, "unum");
  if (init.unum < 1 || init.unum > 11) Bad(m, "unum outside 1..11");
  init.mode = Mode(m, 3);
  return init;
}

std::vector<std::string> ApplyParamMessage(const sim::Sexp& m, sim::Params* params) {
  if (m.head() != "server_param" && m.head() != "player_param") {
    Bad(m, "expected a (server_param ...) or (player_param ...) message");
  }
  std::vector<std::string> unknown;
  for (size_t i = 1; i < m.items.size(); ++i) {
    const sim::Sexp& g = m.items[i];
    if (!g.is_list() || g.items.size() != 2 || !g.items[0].is_atom()) {
      Bad(m, "expected (name value) groups");
    }
    const std::string_view name = g.items[0].text;
    const sim::ParamInfo* info = sim::FindParam(name);
    if (info == nullptr) {
      unknown.emplace_back(name);
      continue;
    }
    std::string value(g.items[1].text);
    if (g.items[1].kind == sim::Sexp::Kind::kString) {
      value = "\"" + value + "\"";
    } else if (info->kind == sim::ParamKind::kBool) {
      if (value == "0") value = "false";
      if (value == "1") value = "true";
    }
    std::string error;
    if (!sim::SetParam(params, name, value, &error)) {
      throw ProtocolError(std::string(m.head()) + " " + std::string(name) + " " + io::Clip(value) +
                          ": " + error);
    }
  }
  return unknown;
}

sim::PlayerType ParsePlayerType(const sim::Sexp& m, const sim::Params& params, int* id) {
  ExpectHead(m, "player_type");
  sim::PlayerType t = sim::DefaultPlayerType(params);
  bool have_id = false;
  struct Field {
    std::string_view name;
    double sim::PlayerType::*member;
  };
  static constexpr Field kFields[] = {
      {"player_speed_max", &sim::PlayerType::player_speed_max},
      {"stamina_inc_max", &sim::PlayerType::stamina_inc_max},
      {"player_decay", &sim::PlayerType::player_decay},
      {"inertia_moment", &sim::PlayerType::inertia_moment},
      {"dash_power_rate", &sim::PlayerType::dash_power_rate},
      {"player_size", &sim::PlayerType::player_size},
      {"kickable_margin", &sim::PlayerType::kickable_margin},
      {"kick_rand", &sim::PlayerType::kick_rand},
      {"extra_stamina", &sim::PlayerType::extra_stamina},
      {"effort_max", &sim::PlayerType::effort_max},
      {"effort_min", &sim::PlayerType::effort_min},
      {"kick_power_rate", &sim::PlayerType::kick_power_rate},
      {"foul_detect_probability", &sim::PlayerType::foul_detect_probability},
      {"catchable_area_l_stretch", &sim::PlayerType::catchable_area_l_stretch},
  };
  for (size_t i = 1; i < m.items.size(); ++i) {
    const sim::Sexp& g = m.items[i];
    if (!g.is_list() || g.items.size() != 2 || !g.items[0].is_atom()) {
      Bad(m, "expected (name value) groups");
    }
    const std::string_view name = g.items[0].text;
    if (name == "id") {
      *id = Int(g, 1, "player type id");
      have_id = true;
      continue;
    }
    for (const Field& f : kFields) {
      if (f.name == name) t.*(f.member) = Number(g, 1, name);
    }
  }
  if (!have_id || *id < 0) Bad(m, "no (id K) with K >= 0");
  try {
    sim::ValidatePlayerType(t);
  } catch (const sim::ParamsError& e) {
    Bad(m, std::string("player type ") + std::to_string(*id) + ": " + e.what());
  }
  return t;
}

SeenWorld ParseFullState(const sim::Sexp& m) {
  ExpectHead(m, "fullstate");
  SeenWorld w;
  w.time = Int(m, 1, "time");
  for (size_t i = 2; i < m.items.size(); ++i) {
    const sim::Sexp& g = m.items[i];
    if (!g.is_list() || g.items.empty()) Bad(m, "expected a group");
    if (g.head() == "pmode") {
      w.mode = Mode(g, 1);
    } else if (g.head() == "score") {
      w.has_score = true;
      w.score_l = Int(g, 1, "score");
      w.score_r = Int(g, 2, "score");
    } else if (g.head().empty() && g.items[0].head() == "b") {
      ReadBall(g, &w);
    } else if (g.head().empty() && g.items[0].head() == "p") {
      const sim::Sexp& id = g.items[0];
      SeenPlayer p;
      p.side = SideOf(id, 1);
      p.unum = Int(id, 2, "unum");
      size_t k = 3;
      if (k < id.items.size() && id.items[k].text == "g") {
        p.goalie = true;
        ++k;
      }
      p.type = Int(id, k, "player type");
      p.pos = {Number(g, 1, "x"), Number(g, 2, "y")};
      p.vel = {Number(g, 3, "vx"), Number(g, 4, "vy")};
      p.body_deg = Number(g, 5, "body");
      p.neck_deg = Number(g, 6, "neck");
      if (const sim::Sexp* s = g.Find("stamina")) {
        p.has_stamina = true;
        p.stamina = Number(*s, 1, "stamina");
        p.effort = Number(*s, 2, "effort");
        p.recovery = Number(*s, 3, "recovery");
        p.capacity = Number(*s, 4, "capacity");
      }
      ReadFlags(g, &p);
      w.players.push_back(p);
    }
    // (vmode ..), (count ..), (arm ..) and anything a newer server adds: not needed
  }
  if (w.mode == sim::PlayMode::kUnknown) Bad(m, "no (pmode ...)");
  return w;
}

SeenWorld ParseSeeGlobal(const sim::Sexp& m, std::string_view team_l) {
  ExpectHead(m, "see_global");
  SeenWorld w;
  w.time = Int(m, 1, "time");
  bool ball = false;
  for (size_t i = 2; i < m.items.size(); ++i) {
    const sim::Sexp& g = m.items[i];
    if (!g.is_list() || g.items.empty() || !g.items[0].is_list()) Bad(m, "expected an object");
    const sim::Sexp& id = g.items[0];
    if (id.head() == "b") {
      ReadBall(g, &w);
      ball = true;
    } else if (id.head() == "p") {
      SeenPlayer p;
      const sim::Sexp& team = Item(id, 1);
      if (team.kind != sim::Sexp::Kind::kString) Bad(id, "expected a quoted team name");
      p.team = std::string(team.text);
      p.side = p.team == team_l ? sim::Side::kLeft : sim::Side::kRight;
      p.unum = Int(id, 2, "unum");
      p.goalie = id.items.size() > 3 && id.items[3].text == "goalie";
      p.pos = {Number(g, 1, "x"), Number(g, 2, "y")};
      p.vel = {Number(g, 3, "vx"), Number(g, 4, "vy")};
      p.body_deg = Number(g, 5, "body");
      p.neck_deg = Number(g, 6, "neck");
      ReadFlags(g, &p);
      w.players.push_back(p);
    }
    // goals ((g l) X Y) and flags: fixed, not needed
  }
  if (!ball) Bad(m, "no ball");
  return w;
}

void UpdateWorld(const SeenWorld& seen, sim::WorldState* world) {
  world->time = seen.time;
  if (seen.mode != sim::PlayMode::kUnknown) world->mode = seen.mode;
  if (seen.has_score) {
    world->score_l = seen.score_l;
    world->score_r = seen.score_r;
  }
  world->ball.pos = seen.ball_pos;
  world->ball.vel = seen.ball_vel;
  world->ball.accel = {};
  for (int i = 0; i < world->num_players; ++i) {
    sim::Player& p = world->players[i];
    const SeenPlayer* s = nullptr;
    for (const SeenPlayer& c : seen.players) {
      if (c.side == p.side && c.unum == p.unum) s = &c;
    }
    if (s == nullptr) {
      throw ProtocolError("cycle " + std::to_string(seen.time) + ": player " +
                          (p.side == sim::Side::kLeft ? "l" : "r") + std::to_string(p.unum) +
                          " is not in the server's world");
    }
    p.pos = s->pos;
    p.vel = s->vel;
    p.accel = {};
    p.body = p.body_pending = sim::NormalizeAngle(sim::Deg2Rad(s->body_deg));
    p.neck = p.neck_pending = sim::NormalizeAngle(sim::Deg2Rad(s->neck_deg));
    if (s->has_stamina) {
      p.stamina = s->stamina;
      p.effort = s->effort;
      p.recovery = s->recovery;
      p.capacity = s->capacity;
    }
  }
}

double ServerPrinted(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%g", v);  // what std::ostream << v writes by default
  return std::strtod(buf, nullptr);
}

SeenWorld ServerFullState(const sim::WorldState& world) {
  constexpr double kRad2Deg = 180.0 / sim::kPi;  // the server's Rad2Deg (utility.h)
  SeenWorld seen;
  seen.time = world.time;
  seen.mode = world.mode;
  seen.has_score = true;
  seen.score_l = world.score_l;
  seen.score_r = world.score_r;
  const auto printed = [](sim::Vec2 v) {
    return sim::Vec2{ServerPrinted(v.x), ServerPrinted(v.y)};
  };
  seen.ball_pos = printed(world.ball.pos);
  seen.ball_vel = printed(world.ball.vel);
  for (int i = 0; i < world.num_players; ++i) {
    const sim::Player& p = world.players[i];
    SeenPlayer s;
    s.side = p.side;
    s.unum = p.unum;
    s.goalie = p.goalie;
    s.type = p.type_id;
    s.pos = printed(p.pos);
    s.vel = printed(p.vel);
    s.body_deg = ServerPrinted(p.body * kRad2Deg);
    s.neck_deg = ServerPrinted(p.neck * kRad2Deg);
    s.has_stamina = true;
    s.stamina = ServerPrinted(p.stamina);
    s.effort = ServerPrinted(p.effort);
    s.recovery = ServerPrinted(p.recovery);
    s.capacity = ServerPrinted(p.capacity);
    seen.players.push_back(s);
  }
  return seen;
}

double TrainerPlacedBody(double body) {
  const double degrees = std::strtod(ExactNumber(sim::Rad2Deg(body)).c_str(), nullptr);
  return degrees * (sim::kPi / 180.0);  // the server's Deg2Rad (utility.h)
}

std::string ExactNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string TrainerInit() { return "(init (version 19))"; }

std::string TrainerMoveBall(sim::Vec2 pos, sim::Vec2 vel) {
  // (move (ball) X Y DIR VX VY): the server reads a direction it does not use for the ball
  return "(move (ball) " + ExactNumber(pos.x) + " " + ExactNumber(pos.y) + " 0 " +
         ExactNumber(vel.x) + " " + ExactNumber(vel.y) + ")";
}

std::string TrainerMovePlayer(std::string_view team, int unum, sim::Vec2 pos, double body_deg,
                              sim::Vec2 vel) {
  return "(move (player " + std::string(team) + " " + std::to_string(unum) + ") " +
         ExactNumber(pos.x) + " " + ExactNumber(pos.y) + " " + ExactNumber(body_deg) + " " +
         ExactNumber(vel.x) + " " + ExactNumber(vel.y) + ")";
}

std::string TrainerChangeMode(sim::PlayMode mode) {
  return "(change_mode " + std::string(sim::PlayModeName(mode)) + ")";
}

std::string TrainerChangePlayerType(std::string_view team, int unum, int type) {
  return "(change_player_type " + std::string(team) + " " + std::to_string(unum) + " " +
         std::to_string(type) + ")";
}

std::string PlayerInitCommand(std::string_view team, bool goalie) {
  return "(init " + std::string(team) + " (version 19)" + (goalie ? " (goalie))" : ")");
}

std::string PlayerCommand(const sim::Command& command) { return sim::FormatCommand(command); }

}  // namespace stormer::rcss
