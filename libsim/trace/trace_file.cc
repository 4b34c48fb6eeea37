// Parsing and validating traces files (JSON Lines, shared/traces/README.md) and building the
// simulator's parameters and start state from an episode; see trace_file.h. Messages quote the
// file's text (names, keys, values, commands) through io::Clip, so they stay short.
#include "libsim/trace/trace_file.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string_view>

#include "libio/files.h"

namespace stormer::sim::trace {
namespace {

using nlohmann::json;

// Reads typed fields out of one episode's JSON, failing with "FILE:LINE: [episode 'x': ]path:
// what" (the episode name and the keys of the path clipped).
class Reader {
 public:
  Reader(std::string file, int line) : file_(std::move(file)), line_(line) {}

  void set_episode(const std::string& name) { episode_ = io::Clip(name); }

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    std::string msg = file_ + ":" + std::to_string(line_) + ": ";
    if (!episode_.empty()) msg += "episode '" + episode_ + "': ";
    if (!path.empty()) msg += path + ": ";
    msg += what;
    throw TraceError(msg);
  }

  static std::string Join(const std::string& path, std::string_view key) {
    return path.empty() ? io::Clip(key) : path + "." + io::Clip(key);
  }
  static std::string Index(const std::string& path, size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

  void RequireObject(const json& v, const std::string& path) const {
    if (!v.is_object()) Fail(path, std::string("expected an object, got ") + v.type_name());
  }

  const json& Field(const json& obj, std::string_view key, const std::string& path) const {
    RequireObject(obj, path);
    auto it = obj.find(key);
    if (it == obj.end()) Fail(Join(path, key), "missing field");
    return *it;
  }

  const json* OptionalField(const json& obj, std::string_view key, const std::string& path) const {
    RequireObject(obj, path);
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  double Number(const json& v, const std::string& path) const {
    if (!v.is_number()) Fail(path, std::string("expected a number, got ") + v.type_name());
    return v.get<double>();
  }

  int Int(const json& v, const std::string& path) const {
    if (v.is_number_integer()) {
      const auto i = v.get<int64_t>();
      if (i < INT32_MIN || i > INT32_MAX) Fail(path, "integer out of range");
      return static_cast<int>(i);
    }
    if (v.is_number_float()) {
      const double d = v.get<double>();
      if (d == std::floor(d) && std::fabs(d) < 2e9) return static_cast<int>(d);
    }
    Fail(path, std::string("expected an integer, got ") + Describe(v));
  }

  bool Bool(const json& v, const std::string& path) const {
    if (v.is_boolean()) return v.get<bool>();
    if (v.is_number_integer() && (v.get<int64_t>() == 0 || v.get<int64_t>() == 1)) {
      return v.get<int64_t>() == 1;
    }
    Fail(path, std::string("expected true or false, got ") + Describe(v));
  }

  std::string String(const json& v, const std::string& path) const {
    if (!v.is_string()) Fail(path, std::string("expected a string, got ") + v.type_name());
    return v.get<std::string>();
  }

  Vec2 Vector(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      Fail(path, "expected an array of 2 numbers, got " + Describe(v));
    }
    return {v[0].get<double>(), v[1].get<double>()};
  }

  const json& Array(const json& v, const std::string& path) const {
    if (!v.is_array()) Fail(path, std::string("expected an array, got ") + v.type_name());
    return v;
  }

  static std::string Describe(const json& v) { return io::Clip(v.dump()); }

 private:
  std::string file_;
  int line_;
  std::string episode_;
};

// Conf-file text of a JSON parameter value (reals with 17 digits so they read back exactly).
std::string ParamText(const Reader& r, const json& v, const std::string& path) {
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<int64_t>());
  if (v.is_number_float()) {
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.17g", v.get<double>());
    return buf;
  }
  if (v.is_string()) return "\"" + v.get<std::string>() + "\"";
  r.Fail(path, "expected a number, boolean or string, got " + Reader::Describe(v));
}

TraceBall ReadBall(const Reader& r, const json& v, const std::string& path) {
  TraceBall b;
  b.pos = r.Vector(r.Field(v, "pos", path), Reader::Join(path, "pos"));
  b.vel = r.Vector(r.Field(v, "vel", path), Reader::Join(path, "vel"));
  return b;
}

Side ReadSide(const Reader& r, const json& v, const std::string& path) {
  const std::string s = r.String(v, path);
  if (s == "l") return Side::kLeft;
  if (s == "r") return Side::kRight;
  r.Fail(path, "expected \"l\" or \"r\", got \"" + io::Clip(s) + "\"");
}

TracePlayer ReadPlayer(const Reader& r, const json& v, const std::string& path, bool with_state) {
  auto num = [&](std::string_view key) {
    return r.Number(r.Field(v, key, path), Reader::Join(path, key));
  };
  TracePlayer p;
  p.side = ReadSide(r, r.Field(v, "side", path), Reader::Join(path, "side"));
  p.unum = r.Int(r.Field(v, "unum", path), Reader::Join(path, "unum"));
  if (p.unum < 1 || p.unum > 11) r.Fail(Reader::Join(path, "unum"), "must be 1..11");
  if (const json* t = r.OptionalField(v, "type", path)) {
    p.type = r.Int(*t, Reader::Join(path, "type"));
    if (p.type != 0) {
      r.Fail(Reader::Join(path, "type"),
             "only heterogeneous type 0 is supported (the file gives player_type_0 only)");
    }
  }
  p.pos = r.Vector(r.Field(v, "pos", path), Reader::Join(path, "pos"));
  p.vel = r.Vector(r.Field(v, "vel", path), Reader::Join(path, "vel"));
  p.body = num("body");
  p.neck = num("neck");
  p.stamina = num("stamina");
  p.effort = num("effort");
  p.recovery = num("recovery");
  p.capacity = num("capacity");
  if (with_state) {
    if (const json* s = r.OptionalField(v, "state", path)) {
      const int bits = r.Int(*s, Reader::Join(path, "state"));
      if (bits < 0) r.Fail(Reader::Join(path, "state"), "must not be negative");
      p.state = static_cast<uint32_t>(bits);
    }
    if (const json* f = r.OptionalField(v, "fs_flags", path)) {
      p.fs_flags = r.String(*f, Reader::Join(path, "fs_flags"));
    }
  }
  return p;
}

std::string PlayerKey(Side side, int unum) {
  return std::string(side == Side::kLeft ? "l" : "r") + std::to_string(unum);
}

// Index of the initial player with this key, -1 if none.
int FindPlayer(const std::vector<TracePlayer>& players, Side side, int unum) {
  for (size_t i = 0; i < players.size(); ++i) {
    if (players[i].side == side && players[i].unum == unum) return static_cast<int>(i);
  }
  return -1;
}

// Parses a command key "l1" / "r11"; false if malformed.
bool ParsePlayerKey(std::string_view key, Side* side, int* unum) {
  if (key.size() < 2 || key.size() > 3) return false;
  if (key[0] == 'l') {
    *side = Side::kLeft;
  } else if (key[0] == 'r') {
    *side = Side::kRight;
  } else {
    return false;
  }
  int n = 0;
  for (char c : key.substr(1)) {
    if (c < '0' || c > '9') return false;
    n = n * 10 + (c - '0');
  }
  if (n < 1 || n > 11 || key[1] == '0') return false;
  *unum = n;
  return true;
}

void ReadStep(const Reader& r, const json& v, const std::string& path, size_t k, TraceEpisode* ep) {
  TraceStep s;
  s.t = r.Int(r.Field(v, "t", path), Reader::Join(path, "t"));
  if (s.t != static_cast<int>(k) + 1) {
    r.Fail(Reader::Join(path, "t"), "is " + std::to_string(s.t) + ", expected " +
                                        std::to_string(k + 1) +
                                        " (one record per cycle, t = 1..N)");
  }
  s.server_time = r.Int(r.Field(v, "server_time", path), Reader::Join(path, "server_time"));
  s.pmode = r.String(r.Field(v, "pmode", path), Reader::Join(path, "pmode"));
  const auto mode = ParsePlayMode(s.pmode);
  if (!mode) {
    r.Fail(Reader::Join(path, "pmode"), "unknown play mode \"" + io::Clip(s.pmode) + "\"");
  }
  s.mode = *mode;

  const std::string cpath = Reader::Join(path, "commands");
  const json& commands = r.Field(v, "commands", path);
  r.RequireObject(commands, cpath);
  for (auto it = commands.begin(); it != commands.end(); ++it) {
    const std::string kpath = Reader::Join(cpath, it.key());
    TraceCommand c;
    c.player = it.key();
    Side side;
    int unum;
    if (!ParsePlayerKey(c.player, &side, &unum)) {
      r.Fail(kpath, "bad player key (expected l1..l11 or r1..r11)");
    }
    c.player_index = FindPlayer(ep->initial_players, side, unum);
    if (c.player_index < 0) r.Fail(kpath, "no such player in initial.players");
    c.text = r.String(it.value(), kpath);
    std::string error;
    const auto cmd = ParseCommand(c.text, &error);
    if (!cmd) r.Fail(kpath, "cannot parse command \"" + io::Clip(c.text) + "\": " + error);
    c.command = *cmd;
    s.commands.push_back(std::move(c));
  }

  s.ball = ReadBall(r, r.Field(v, "ball", path), Reader::Join(path, "ball"));
  const std::string ppath = Reader::Join(path, "players");
  const json& players = r.Array(r.Field(v, "players", path), ppath);
  std::vector<bool> seen(ep->initial_players.size(), false);
  for (size_t i = 0; i < players.size(); ++i) {
    const std::string ipath = Reader::Index(ppath, i);
    TracePlayer p = ReadPlayer(r, players[i], ipath, /*with_state=*/true);
    const int idx = FindPlayer(ep->initial_players, p.side, p.unum);
    if (idx < 0) r.Fail(ipath, PlayerKey(p.side, p.unum) + " is not in initial.players");
    if (seen[idx]) r.Fail(ipath, PlayerKey(p.side, p.unum) + " listed twice");
    seen[idx] = true;
    s.players.push_back(std::move(p));
  }
  if (s.players.size() != ep->initial_players.size()) {
    r.Fail(ppath, "has " + std::to_string(s.players.size()) + " players, initial.players has " +
                      std::to_string(ep->initial_players.size()));
  }
  if (const json* score = r.OptionalField(v, "score", path)) {
    const std::string spath = Reader::Join(path, "score");
    if (!score->is_array() || score->size() != 2) {
      r.Fail(spath, "expected an array of 2 integers, got " + Reader::Describe(*score));
    }
    s.score_l = r.Int((*score)[0], Reader::Index(spath, 0));
    s.score_r = r.Int((*score)[1], Reader::Index(spath, 1));
  }
  ep->steps.push_back(std::move(s));
}

}  // namespace

namespace {

std::string OneLine(const std::string& text) {
  std::string out;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

TraceError::TraceError(const std::string& what) : std::runtime_error(OneLine(what)) {}

TraceEpisode ParseEpisode(const std::string& json_text, const std::string& file, int line) {
  Reader r(file, line);
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 7: ..." (or
    // out_of_range.406 for a number that overflows a double).
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    r.Fail("", "invalid JSON (" + what + ")");
  }
  r.RequireObject(doc, "episode");

  TraceEpisode ep;
  ep.file = file;
  ep.line = line;
  ep.name = r.String(r.Field(doc, "name", ""), "name");
  r.set_episode(ep.name);
  ep.category = r.String(r.Field(doc, "category", ""), "category");
  if (const json* v = r.OptionalField(doc, "split", "")) ep.split = r.String(*v, "split");
  if (const json* v = r.OptionalField(doc, "description", "")) {
    ep.description = r.String(*v, "description");
  }
  if (const json* v = r.OptionalField(doc, "run", "")) ep.run = r.String(*v, "run");
  ep.noise = r.Bool(r.Field(doc, "noise", ""), "noise");
  if (const json* v = r.OptionalField(doc, "repeat", "")) ep.repeat = r.Int(*v, "repeat");

  const json& params = r.Field(doc, "params", "");
  r.RequireObject(params, "params");
  for (auto it = params.begin(); it != params.end(); ++it) {
    const std::string path = Reader::Join("params", it.key());
    ep.params.emplace_back(it.key(), ParamText(r, it.value(), path));
  }
  const json& type0 = r.Field(doc, "player_type_0", "");
  r.RequireObject(type0, "player_type_0");
  for (auto it = type0.begin(); it != type0.end(); ++it) {
    const std::string path = Reader::Join("player_type_0", it.key());
    ep.player_type_0.emplace_back(it.key(), r.Number(it.value(), path));
  }

  const json& initial = r.Field(doc, "initial", "");
  ep.initial_server_time = r.Int(r.Field(initial, "server_time", "initial"), "initial.server_time");
  ep.initial_ball = ReadBall(r, r.Field(initial, "ball", "initial"), "initial.ball");
  const json& players = r.Array(r.Field(initial, "players", "initial"), "initial.players");
  if (players.size() > static_cast<size_t>(WorldState::kMaxPlayers)) {
    r.Fail("initial.players", "more than " + std::to_string(WorldState::kMaxPlayers));
  }
  for (size_t i = 0; i < players.size(); ++i) {
    const std::string path = Reader::Index("initial.players", i);
    TracePlayer p = ReadPlayer(r, players[i], path, /*with_state=*/false);
    if (FindPlayer(ep.initial_players, p.side, p.unum) >= 0) {
      r.Fail(path, PlayerKey(p.side, p.unum) + " listed twice");
    }
    ep.initial_players.push_back(std::move(p));
  }

  const json& steps = r.Array(r.Field(doc, "steps", ""), "steps");
  if (steps.empty()) r.Fail("steps", "no records");
  for (size_t k = 0; k < steps.size(); ++k) {
    ReadStep(r, steps[k], Reader::Index("steps", k), k, &ep);
  }

  if (const json* ref = r.OptionalField(doc, "referee", "")) {
    r.Array(*ref, "referee");
    for (size_t i = 0; i < ref->size(); ++i) {
      const std::string path = Reader::Index("referee", i);
      const json& m = (*ref)[i];
      RefereeMessage msg;
      msg.t = r.Int(r.Field(m, "t", path), Reader::Join(path, "t"));
      if (const json* st = r.OptionalField(m, "server_time", path)) {
        msg.server_time = r.Int(*st, Reader::Join(path, "server_time"));
      }
      msg.msg = r.String(r.Field(m, "msg", path), Reader::Join(path, "msg"));
      ep.referee.push_back(std::move(msg));
    }
  }

  // Validate what the builders will need, so a bad file fails here with its line.
  const Params p = ParamsFor(ep);
  PlayerTypeFor(ep, p);
  return ep;
}

std::vector<TraceEpisode> ReadTraceFile(const std::string& path) {
  std::string bytes;
  try {
    bytes = io::ReadFile(path, kMaxTraceFileBytes);
  } catch (const io::FileError& e) {
    throw TraceError(e.what());
  }
  std::string_view text = io::SkipUtf8Bom(bytes);  // some editors start a UTF-8 file with one
  std::vector<TraceEpisode> episodes;
  int line = 0;
  while (!text.empty()) {
    ++line;
    const size_t nl = text.find('\n');
    std::string_view row = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    if (row.find_first_not_of(" \t") == std::string_view::npos) continue;
    episodes.push_back(ParseEpisode(std::string(row), path, line));
  }
  if (episodes.empty()) throw TraceError(path + ": no episodes (empty traces file)");
  return episodes;
}

Params ParamsFor(const TraceEpisode& episode) {
  Params params;
  for (const auto& [name, text] : episode.params) {
    const std::string prefix = episode.Where() + ": episode '" + io::Clip(episode.name) +
                               "': params." + io::Clip(name) + ": ";
    const ParamInfo* info = FindParam(name);
    if (info == nullptr) throw TraceError(prefix + "unknown server parameter");
    std::string value = text;
    if (info->kind == ParamKind::kBool) {
      if (value == "0") value = "false";
      if (value == "1") value = "true";
    }
    std::string error;
    if (!SetParam(&params, name, value, &error)) {
      throw TraceError(prefix + "bad value " + io::Clip(text) + " (" + error + ")");
    }
  }
  try {
    ValidateParams(params);  // the pairs that bound one range (min <= max)
  } catch (const ParamsError& e) {
    throw TraceError(episode.Where() + ": episode '" + io::Clip(episode.name) +
                     "': params: " + e.what());
  }
  return params;
}

PlayerType PlayerTypeFor(const TraceEpisode& episode, const Params& params) {
  PlayerType type = DefaultPlayerType(params);
  for (const auto& [name, value] : episode.player_type_0) {
    if (name == "player_speed_max") {
      type.player_speed_max = value;
    } else if (name == "stamina_inc_max") {
      type.stamina_inc_max = value;
    } else if (name == "player_decay") {
      type.player_decay = value;
    } else if (name == "inertia_moment") {
      type.inertia_moment = value;
    } else if (name == "dash_power_rate") {
      type.dash_power_rate = value;
    } else if (name == "player_size") {
      type.player_size = value;
    } else if (name == "kickable_margin") {
      type.kickable_margin = value;
    } else if (name == "kick_rand") {
      type.kick_rand = value;
    } else if (name == "extra_stamina") {
      type.extra_stamina = value;
    } else if (name == "effort_max") {
      type.effort_max = value;
    } else if (name == "effort_min") {
      type.effort_min = value;
    } else if (name == "kick_power_rate") {
      type.kick_power_rate = value;
    } else if (name == "foul_detect_probability") {
      type.foul_detect_probability = value;
    } else if (name == "catchable_area_l_stretch") {
      type.catchable_area_l_stretch = value;
    } else if (name != "id") {
      throw TraceError(episode.Where() + ": episode '" + io::Clip(episode.name) +
                       "': player_type_0." + io::Clip(name) + ": unknown player type field");
    }
  }
  try {
    ValidatePlayerType(type);  // every field inside its row's valid range
  } catch (const ParamsError& e) {
    throw TraceError(episode.Where() + ": episode '" + io::Clip(episode.name) +
                     "': player_type_0: " + e.what());
  }
  return type;
}

bool RefereeOn(const Params& params) { return !(params.coach && !params.coach_w_referee); }

std::pair<int, int> InitialScore(const TraceEpisode& episode) {
  if (episode.steps.empty()) return {0, 0};
  const TraceStep& first = episode.steps.front();
  int l = first.score_l;
  int r = first.score_r;
  if (first.mode == PlayMode::kAfterGoalL && l > 0) --l;
  if (first.mode == PlayMode::kAfterGoalR && r > 0) --r;
  return {l, r};
}

WorldState InitialState(const TraceEpisode& episode, const Params& params, uint64_t seed) {
  WorldState s = MakeWorld(params, seed);
  const PlayerType type = PlayerTypeFor(episode, params);
  for (const TracePlayer& tp : episode.initial_players) {
    const int i = s.AddPlayer(params, tp.side, tp.unum, tp.pos, Deg2Rad(tp.body));
    Player& p = s.players[i];
    p.type_id = tp.type;
    p.type = type;
    p.pos = tp.pos;
    p.vel = tp.vel;
    p.accel = Vec2{};
    p.body = Deg2Rad(tp.body);
    p.body_pending = p.body;
    p.neck = Deg2Rad(tp.neck);
    p.neck_pending = p.neck;
    p.stamina = tp.stamina;
    p.effort = tp.effort;
    p.recovery = tp.recovery;
    p.capacity = tp.capacity;
    p.state_bits = kStand;
  }
  s.ball.pos = episode.initial_ball.pos;
  s.ball.vel = episode.initial_ball.vel;
  s.ball.accel = Vec2{};
  s.time = episode.initial_server_time;
  s.cycle = 0;
  s.mode = PlayMode::kPlayOn;
  for (const RefereeMessage& m : episode.referee) {
    if (m.t != 0) continue;
    if (const auto mode = ParsePlayMode(m.msg)) s.mode = *mode;
  }
  const auto [score_l, score_r] = InitialScore(episode);
  s.score_l = score_l;
  s.score_r = score_r;
  s.referee = RefereeState{};
  s.referee.prev_ball_pos = s.ball.pos;
  s.referee.stuck_ref = s.ball.pos;
  return s;
}

std::vector<Command> CommandsFor(const TraceEpisode& episode, const TraceStep& step) {
  std::vector<Command> commands(episode.initial_players.size(), Command::None());
  for (const TraceCommand& c : step.commands) commands[c.player_index] = c.command;
  return commands;
}

}  // namespace stormer::sim::trace
