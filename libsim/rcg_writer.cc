// .rcg writing and reading; see rcg_writer.h and ../shared/RCG.md.
//
// Numbers follow rcssserver's monitor serializer: Quantize(v, q) = rint(v / q) * q, then the
// C++ default stream format, which std::to_chars(general, 6) reproduces without locale
// dependence (%g: 6 significant digits, no trailing zeros, "-0" kept).
#include "libsim/rcg_writer.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <ctime>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace stormer::sim {
namespace {

constexpr double kPosPrec = 0.0001;  // m, m/cycle
constexpr double kDirPrec = 0.001;   // deg
constexpr int kSlots = 22;
constexpr size_t kFlushBytes = 1 << 20;
// The largest log ReadRcg reads: a full 6000-cycle game of 22 players is about 20 MiB.
constexpr size_t kMaxRcgBytes = 512 * io::kMiB;

double Quantize(double v, double q) { return std::rint(v / q) * q; }

void AppendReal(std::string* out, double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 6);
  out->append(buf, r.ptr);
}

void AppendInt(std::string* out, long long v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out->append(buf, r.ptr);
}

void AppendHexState(std::string* out, uint32_t v) {
  if (v == 0) {
    out->push_back('0');
    return;
  }
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, 16);
  out->append("0x");
  out->append(buf, r.ptr);
}

// Parameter values as the server prints them.
std::string FormatValue(double v) {
  std::string s;
  AppendReal(&s, v);
  return s;
}
std::string FormatValue(int v) { return std::to_string(v); }
std::string FormatValue(bool v) { return v ? "1" : "0"; }
std::string FormatValue(const std::string& v) {
  if (v.find_first_of("\"\n\r") != std::string::npos) {
    throw std::invalid_argument("rcg: string parameter value '" + io::Clip(v) +
                                "' contains a quote or a line break");
  }
  return "\"" + v + "\"";
}

struct ParamEntry {
  std::string_view name;
  std::string value;
};

std::string ParamLine(std::string_view record, std::vector<ParamEntry> entries) {
  std::sort(entries.begin(), entries.end(),
            [](const ParamEntry& a, const ParamEntry& b) { return a.name < b.name; });
  std::string line = "(";
  line.append(record);
  line.push_back(' ');
  for (const ParamEntry& e : entries) {
    line.push_back('(');
    line.append(e.name);
    line.push_back(' ');
    line.append(e.value);
    line.push_back(')');
  }
  line.push_back(')');
  return line;
}

void AppendGroup(std::string* out, std::string_view name, double v) {
  out->push_back('(');
  out->append(name);
  out->push_back(' ');
  AppendReal(out, v);
  out->push_back(')');
}

char SideChar(Side side) { return side == Side::kLeft ? 'l' : 'r'; }

std::string UtcDate() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%d%H%M", &tm);
  return buf;
}

void CheckTeamName(const std::string& name, const char* which) {
  bool ok = name.size() <= 31;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= ' ' || u == 0x7f || c == '(' || c == ')' || c == '"') ok = false;
  }
  if (!ok) {
    throw std::invalid_argument(std::string("rcg: ") + which + " '" + name +
                                "' must be one token of at most 31 characters without blanks, "
                                "parentheses or quotes");
  }
}

std::string TeamToken(const std::string& name) { return name.empty() ? "null" : name; }

std::string TeamLine(int time, const RcgSettings& s, int score_l, int score_r) {
  std::string line = "(team ";
  AppendInt(&line, time);
  line += ' ' + TeamToken(s.team_l) + ' ' + TeamToken(s.team_r) + ' ';
  AppendInt(&line, score_l);
  line.push_back(' ');
  AppendInt(&line, score_r);
  line.push_back(')');
  return line;
}

std::string MessageLine(int time, int board, std::string_view text) {
  std::string line = "(msg ";
  AppendInt(&line, time);
  line.push_back(' ');
  AppendInt(&line, board);
  line.append(" \"");
  for (char c : text) line.push_back(c == '\n' || c == '\r' ? ' ' : c);
  line.append("\")");
  return line;
}

}  // namespace

std::string RcgServerParamLine(const Params& params) {
  std::vector<ParamEntry> entries;
#define STORMER_RCG_ENTRY(kind, name, ...) entries.push_back({#name, FormatValue(params.name)});
  STORMER_SERVER_PARAMS(STORMER_RCG_ENTRY)
#undef STORMER_RCG_ENTRY
  return ParamLine("server_param", std::move(entries));
}

std::string RcgPlayerParamLine(const Params& params) {
  std::vector<ParamEntry> entries;
#define STORMER_RCG_ENTRY(kind, name, ...) entries.push_back({#name, FormatValue(params.name)});
  STORMER_PLAYER_PARAMS(STORMER_RCG_ENTRY)
#undef STORMER_RCG_ENTRY
  return ParamLine("player_param", std::move(entries));
}

std::string RcgPlayerTypeLine(int id, const PlayerType& t) {
  // rcssserver 19's sensor constants of every type (not part of PlayerType).
  constexpr double kFar = 20.0, kTooFar = 40.0, kMaxObs = 125.096;
  constexpr double kDistNoise = 0.0125, kLandDistNoise = 0.00125;
  std::string line = "(player_type (id ";
  AppendInt(&line, id);
  line.push_back(')');
  AppendGroup(&line, "player_speed_max", t.player_speed_max);
  AppendGroup(&line, "stamina_inc_max", t.stamina_inc_max);
  AppendGroup(&line, "player_decay", t.player_decay);
  AppendGroup(&line, "inertia_moment", t.inertia_moment);
  AppendGroup(&line, "dash_power_rate", t.dash_power_rate);
  AppendGroup(&line, "player_size", t.player_size);
  AppendGroup(&line, "kickable_margin", t.kickable_margin);
  AppendGroup(&line, "kick_rand", t.kick_rand);
  AppendGroup(&line, "extra_stamina", t.extra_stamina);
  AppendGroup(&line, "effort_max", t.effort_max);
  AppendGroup(&line, "effort_min", t.effort_min);
  AppendGroup(&line, "kick_power_rate", t.kick_power_rate);
  AppendGroup(&line, "foul_detect_probability", t.foul_detect_probability);
  AppendGroup(&line, "catchable_area_l_stretch", t.catchable_area_l_stretch);
  AppendGroup(&line, "unum_far_length", kFar);
  AppendGroup(&line, "unum_too_far_length", kTooFar);
  AppendGroup(&line, "team_far_length", kMaxObs);
  AppendGroup(&line, "team_too_far_length", kMaxObs);
  AppendGroup(&line, "player_max_observation_length", kMaxObs);
  AppendGroup(&line, "ball_vel_far_length", kFar);
  AppendGroup(&line, "ball_vel_too_far_length", kTooFar);
  AppendGroup(&line, "ball_max_observation_length", kMaxObs);
  AppendGroup(&line, "flag_chg_far_length", kFar);
  AppendGroup(&line, "flag_chg_too_far_length", kTooFar);
  AppendGroup(&line, "flag_max_observation_length", kMaxObs);
  AppendGroup(&line, "dist_noise_rate", kDistNoise);
  AppendGroup(&line, "focus_dist_noise_rate", kDistNoise);
  AppendGroup(&line, "land_dist_noise_rate", kLandDistNoise);
  AppendGroup(&line, "land_focus_dist_noise_rate", kLandDistNoise);
  line.push_back(')');
  return line;
}

std::string RcgShowLine(const Params& params, const WorldState& state, int version) {
  if (version != 5 && version != 6) {
    throw std::invalid_argument("rcg: version must be 5 or 6, not " + std::to_string(version));
  }
  // Slot s = side * 11 + unum - 1 holds the index of its live player, or -1.
  std::array<int, kSlots> slot_player;
  slot_player.fill(-1);
  for (int i = 0; i < state.num_players; ++i) {
    const Player& p = state.players[i];
    if (p.unum < 1 || p.unum > 11) {
      throw std::invalid_argument("rcg: player " + std::to_string(i) + " has unum " +
                                  std::to_string(p.unum) + " (must be 1..11)");
    }
    const int slot = (p.side == Side::kLeft ? 0 : 11) + p.unum - 1;
    if (slot_player[slot] >= 0) {
      throw std::invalid_argument("rcg: players " + std::to_string(slot_player[slot]) + " and " +
                                  std::to_string(i) + " share the slot (" + SideChar(p.side) + " " +
                                  std::to_string(p.unum) + ")");
    }
    slot_player[slot] = i;
  }
  // No NaN or infinity ever reaches a log (viewers and ParseRcg would choke on it).
  auto require_finite = [&](std::initializer_list<double> values, const std::string& what) {
    for (double v : values) {
      if (!std::isfinite(v)) {
        throw std::invalid_argument("rcg: non-finite " + what + " at time " +
                                    std::to_string(state.time));
      }
    }
  };
  require_finite({state.ball.pos.x, state.ball.pos.y, state.ball.vel.x, state.ball.vel.y}, "ball");
  for (int i = 0; i < state.num_players; ++i) {
    const Player& p = state.players[i];
    require_finite({p.pos.x, p.pos.y, p.vel.x, p.vel.y, p.body, p.neck, p.stamina, p.effort,
                    p.recovery, p.capacity},
                   "state of player " + std::to_string(i));
  }

  const double view_width = Quantize(params.visible_angle, kDirPrec);
  std::string line;
  line.reserve(2400);
  line.append("(show ");
  AppendInt(&line, state.time);
  line.append(" ((b) ");
  AppendReal(&line, Quantize(state.ball.pos.x, kPosPrec));
  line.push_back(' ');
  AppendReal(&line, Quantize(state.ball.pos.y, kPosPrec));
  line.push_back(' ');
  AppendReal(&line, Quantize(state.ball.vel.x, kPosPrec));
  line.push_back(' ');
  AppendReal(&line, Quantize(state.ball.vel.y, kPosPrec));
  line.push_back(')');

  for (int slot = 0; slot < kSlots; ++slot) {
    const Side side = slot < 11 ? Side::kLeft : Side::kRight;
    const int unum = slot % 11 + 1;
    const Player* p = slot_player[slot] >= 0 ? &state.players[slot_player[slot]] : nullptr;
    line.append(" ((");
    line.push_back(SideChar(side));
    line.push_back(' ');
    AppendInt(&line, unum);
    line.append(") ");
    // Motion and stamina of the slot: the player's, or the server's unconnected defaults.
    Vec2 pos{(side == Side::kLeft ? -3.0 : 3.0) * unum, -37.0};
    Vec2 vel;
    double body_deg = 0.0, neck_deg = 0.0;
    double stamina = params.stamina_max, effort = 1.0, recovery = 1.0;
    double capacity = params.stamina_capacity;
    CommandCounts counts;
    if (p != nullptr) {
      const uint32_t bits = p->state_bits | kStand | (p->goalie ? kGoalie : 0u);
      AppendInt(&line, p->type_id);
      line.push_back(' ');
      AppendHexState(&line, bits);
      pos = {Quantize(p->pos.x, kPosPrec), Quantize(p->pos.y, kPosPrec)};
      vel = {Quantize(p->vel.x, kPosPrec), Quantize(p->vel.y, kPosPrec)};
      body_deg = Quantize(Rad2Deg(NormalizeAngle(p->body)), kDirPrec);
      neck_deg = Quantize(Rad2Deg(p->neck), kDirPrec);
      stamina = p->stamina;
      effort = p->effort;
      recovery = p->recovery;
      capacity = p->capacity;
      counts = p->counts;
    } else {
      line.append("0 0");
    }
    for (double v : {pos.x, pos.y, vel.x, vel.y, body_deg, neck_deg}) {
      line.push_back(' ');
      AppendReal(&line, v);
    }
    line.append(" (v h ");
    AppendReal(&line, view_width);
    line.push_back(')');
    if (version >= 6) line.append(" (fp 0 0)");
    line.append(" (s ");
    AppendReal(&line, stamina);
    line.push_back(' ');
    AppendReal(&line, effort);
    line.push_back(' ');
    AppendReal(&line, recovery);
    line.push_back(' ');
    AppendReal(&line, capacity);
    line.append(") (c");
    const int c[12] = {counts.kick,   counts.dash,      counts.turn,        counts.catch_,
                       counts.move,   counts.turn_neck, counts.change_view, counts.say,
                       counts.tackle, counts.pointto,   counts.attentionto, counts.change_focus};
    const int num_counts = version >= 6 ? 12 : 11;
    for (int k = 0; k < num_counts; ++k) {
      line.push_back(' ');
      AppendInt(&line, c[k]);
    }
    line.append("))");
  }
  line.push_back(')');
  return line;
}

// ---------------------------------------------------------------------------------------------
// RcgWriter

RcgWriter::RcgWriter(const std::string& path, const Params& params, const RcgSettings& settings)
    : path_(path), params_(params), settings_(settings) {
  if (settings_.version != 5 && settings_.version != 6) {
    throw std::invalid_argument("rcg: version must be 5 or 6, not " +
                                std::to_string(settings_.version));
  }
  try {
    ValidateParams(params_);  // every value finite and physically possible
  } catch (const ParamsError& e) {
    throw std::invalid_argument(std::string("rcg: ") + e.what());
  }
  CheckTeamName(settings_.team_l, "team_l");
  CheckTeamName(settings_.team_r, "team_r");
  if (settings_.start_date.empty()) {
    settings_.start_date = UtcDate();
  } else if (settings_.start_date.size() != 12 ||
             !std::all_of(settings_.start_date.begin(), settings_.start_date.end(),
                          [](char c) { return c >= '0' && c <= '9'; })) {
    throw std::invalid_argument("rcg: start_date '" + settings_.start_date +
                                "' is not YYYYMMDDhhmm");
  }
  if (path_.empty()) throw std::invalid_argument("rcg: empty output path");
  params_.game_log_version = settings_.version;
  server_param_line_ = RcgServerParamLine(params_);  // may throw invalid_argument
  player_param_line_ = RcgPlayerParamLine(params_);

  try {
    file_ = io::AtomicFile(path_);
  } catch (const io::FileError& e) {
    state_ = State::kFailed;
    throw std::runtime_error(std::string("rcg: ") + e.what());
  }
}

RcgWriter::~RcgWriter() = default;  // an uncommitted file_ removes its temporary file

RcgWriter::RcgWriter(RcgWriter&& o) noexcept
    : path_(std::move(o.path_)),
      file_(std::move(o.file_)),
      state_(std::exchange(o.state_, State::kMovedFrom)),
      params_(std::move(o.params_)),
      settings_(std::move(o.settings_)),
      server_param_line_(std::move(o.server_param_line_)),
      player_param_line_(std::move(o.player_param_line_)),
      header_written_(o.header_written_),
      pending_messages_(std::move(o.pending_messages_)),
      buffer_(std::move(o.buffer_)),
      have_time_(o.have_time_),
      last_time_(o.last_time_),
      have_mode_(o.have_mode_),
      last_mode_(o.last_mode_),
      have_score_(o.have_score_),
      score_l_(o.score_l_),
      score_r_(o.score_r_),
      shows_written_(o.shows_written_) {}

RcgWriter& RcgWriter::operator=(RcgWriter&& o) noexcept {
  if (this == &o) return *this;
  path_ = std::move(o.path_);
  file_ = std::move(o.file_);  // discards this writer's own temporary file
  state_ = std::exchange(o.state_, State::kMovedFrom);
  params_ = std::move(o.params_);
  settings_ = std::move(o.settings_);
  server_param_line_ = std::move(o.server_param_line_);
  player_param_line_ = std::move(o.player_param_line_);
  header_written_ = o.header_written_;
  pending_messages_ = std::move(o.pending_messages_);
  buffer_ = std::move(o.buffer_);
  have_time_ = o.have_time_;
  last_time_ = o.last_time_;
  have_mode_ = o.have_mode_;
  last_mode_ = o.last_mode_;
  have_score_ = o.have_score_;
  score_l_ = o.score_l_;
  score_r_ = o.score_r_;
  shows_written_ = o.shows_written_;
  return *this;
}

void RcgWriter::CheckOpen() const {
  switch (state_) {
    case State::kOpen:
      return;
    case State::kClosed:
      throw std::logic_error("rcg: '" + path_ + "' is already closed");
    case State::kFailed:
      throw std::runtime_error("rcg: writing '" + path_ + "' failed earlier");
    case State::kMovedFrom:
      throw std::logic_error("rcg: use of a moved-from RcgWriter");
  }
}

void RcgWriter::EnsureHeader(const WorldState* first) {
  if (header_written_) return;
  std::string h = settings_.version == 6 ? "ULG6\n" : "ULG5\n";
  h += server_param_line_ + '\n';
  h += player_param_line_ + '\n';
  // Types: the first live player of each id, else type 0 of the params.
  int num_types = std::max(params_.player_types, 1);
  if (first != nullptr) {
    for (int i = 0; i < first->num_players; ++i) {
      num_types = std::max(num_types, first->players[i].type_id + 1);
    }
  }
  const PlayerType type0 = DefaultPlayerType(params_);
  for (int id = 0; id < num_types; ++id) {
    const PlayerType* type = &type0;
    if (first != nullptr) {
      for (int i = 0; i < first->num_players; ++i) {
        if (first->players[i].type_id == id) {
          type = &first->players[i].type;
          break;
        }
      }
    }
    h += RcgPlayerTypeLine(id, *type) + '\n';
  }
  h += pending_messages_;
  pending_messages_.clear();
  header_written_ = true;
  Append(h);
}

void RcgWriter::Write(const WorldState& state) {
  CheckOpen();
  if (have_time_ && state.time < last_time_) {
    throw std::invalid_argument("rcg: time " + std::to_string(state.time) +
                                " is before the last written time " + std::to_string(last_time_) +
                                " ('" + path_ + "')");
  }
  // Everything that can throw invalid_argument comes before the first byte of this cycle.
  const std::string show = RcgShowLine(params_, state, settings_.version);
  EnsureHeader(&state);
  std::string text;
  if (!have_mode_ || state.mode != last_mode_) {
    text += "(playmode " + std::to_string(state.time) + ' ' +
            std::string(PlayModeName(state.mode)) + ")\n";
  }
  if (!have_score_ || state.score_l != score_l_ || state.score_r != score_r_) {
    text += TeamLine(state.time, settings_, state.score_l, state.score_r) + '\n';
  }
  text += show;
  text.push_back('\n');
  Append(text);
  have_time_ = true;
  last_time_ = state.time;
  have_mode_ = true;
  last_mode_ = state.mode;
  have_score_ = true;
  score_l_ = state.score_l;
  score_r_ = state.score_r;
  ++shows_written_;
}

void RcgWriter::Message(int time, std::string_view text, int board) {
  CheckOpen();
  if (board != 1 && board != 2) {
    throw std::invalid_argument("rcg: message board " + std::to_string(board) +
                                " is neither 1 nor 2 ('" + path_ + "')");
  }
  if (have_time_ && time < last_time_) {
    throw std::invalid_argument("rcg: message time " + std::to_string(time) +
                                " is before the last written time " + std::to_string(last_time_) +
                                " ('" + path_ + "')");
  }
  const std::string line = MessageLine(time, board, text) + '\n';
  if (header_written_) {
    Append(line);
  } else {
    pending_messages_ += line;
  }
  have_time_ = true;
  last_time_ = time;
}

void RcgWriter::Close() {
  if (state_ == State::kClosed) return;
  CheckOpen();
  EnsureHeader(nullptr);
  const int t = have_time_ ? last_time_ : 0;
  const std::string result = "(result " + settings_.start_date + ' ' + TeamToken(settings_.team_l) +
                             '_' + std::to_string(score_l_) + "-vs-" + TeamToken(settings_.team_r) +
                             '_' + std::to_string(score_r_) + ')';
  Append(MessageLine(t, 1, result) + '\n' + TeamLine(t, settings_, score_l_, score_r_) + '\n');
  Flush();
  try {
    file_.Commit();
  } catch (const io::FileError& e) {
    Fail(e);
  }
  state_ = State::kClosed;
}

void RcgWriter::Append(std::string_view text) {
  buffer_.append(text);
  if (buffer_.size() >= kFlushBytes) Flush();
}

void RcgWriter::Flush() {
  try {
    file_.Write(buffer_);
  } catch (const io::FileError& e) {
    Fail(e);
  }
  buffer_.clear();
}

void RcgWriter::Fail(const io::FileError& error) {
  file_.Discard();
  buffer_.clear();
  state_ = State::kFailed;
  throw std::runtime_error(std::string("rcg: ") + error.what());
}

// ---------------------------------------------------------------------------------------------
// Reader

namespace {

struct ParseError {
  std::string what;
};

[[noreturn]] void Bad(std::string what) { throw ParseError{std::move(what)}; }

// An s-expression: an atom (possibly a quoted string) or a list.
struct Node {
  bool list = false;
  bool quoted = false;
  std::string_view atom;
  std::vector<Node> items;
};

class SexpParser {
 public:
  explicit SexpParser(std::string_view s) : s_(s) {}

  // The single list that makes up the whole line.
  Node ParseLine() {
    if (s_.empty() || s_[0] != '(') Bad("line does not start with '('");
    Node n = ParseList();
    if (i_ != s_.size()) Bad("text after the closing ')'");
    return n;
  }

 private:
  Node ParseList() {
    ++i_;  // '('
    Node n;
    n.list = true;
    while (true) {
      while (i_ < s_.size() && s_[i_] == ' ') ++i_;
      if (i_ >= s_.size()) Bad("unbalanced '('");
      const char c = s_[i_];
      if (c == ')') {
        ++i_;
        return n;
      }
      if (c == '(') {
        n.items.push_back(ParseList());
      } else if (c == '"') {
        const size_t end = s_.find('"', i_ + 1);
        if (end == std::string_view::npos) Bad("unterminated string");
        Node a;
        a.quoted = true;
        a.atom = s_.substr(i_ + 1, end - i_ - 1);
        n.items.push_back(a);
        i_ = end + 1;
      } else {
        const size_t start = i_;
        while (i_ < s_.size() && s_[i_] != ' ' && s_[i_] != '(' && s_[i_] != ')' && s_[i_] != '"') {
          ++i_;
        }
        Node a;
        a.atom = s_.substr(start, i_ - start);
        n.items.push_back(a);
      }
    }
  }

  std::string_view s_;
  size_t i_ = 0;
};

const Node& AtomAt(const Node& n, size_t k, std::string_view what) {
  if (k >= n.items.size() || n.items[k].list || n.items[k].quoted)
    Bad("expected " + std::string(what));
  return n.items[k];
}

const Node& ListAt(const Node& n, size_t k, std::string_view what) {
  if (k >= n.items.size() || !n.items[k].list) Bad("expected " + std::string(what));
  return n.items[k];
}

int ToInt(std::string_view s, std::string_view what) {
  int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    Bad("bad " + std::string(what) + " '" + io::Clip(s) + "'");
  }
  return v;
}

double ToReal(std::string_view s, std::string_view what) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    Bad("bad " + std::string(what) + " '" + io::Clip(s) + "'");
  }
  return v;
}

uint32_t ToHexState(std::string_view s) {
  std::string_view digits = s;
  if (s != "0") {
    if (s.size() < 3 || s.substr(0, 2) != "0x") Bad("bad state '" + io::Clip(s) + "'");
    digits = s.substr(2);
  }
  uint32_t v = 0;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v, 16);
  if (r.ec != std::errc() || r.ptr != digits.data() + digits.size()) {
    Bad("bad state '" + io::Clip(s) + "'");
  }
  return v;
}

double RealAt(const Node& n, size_t k, std::string_view what) {
  return ToReal(AtomAt(n, k, what).atom, what);
}

int IntAt(const Node& n, size_t k, std::string_view what) {
  return ToInt(AtomAt(n, k, what).atom, what);
}

void ExpectSize(const Node& n, size_t size, std::string_view what) {
  if (n.items.size() != size) Bad(std::string(what) + ": wrong number of items");
}

std::vector<RcgParam> ParseParams(const Node& n, size_t first) {
  std::vector<RcgParam> out;
  for (size_t k = first; k < n.items.size(); ++k) {
    const Node& g = n.items[k];
    if (!g.list || g.items.size() != 2 || g.items[0].list || g.items[0].quoted || g.items[1].list) {
      Bad("bad parameter group");
    }
    RcgParam p;
    p.name = std::string(g.items[0].atom);
    if (g.items[1].quoted) p.value.push_back('"');
    p.value.append(g.items[1].atom);
    if (g.items[1].quoted) p.value.push_back('"');
    out.push_back(std::move(p));
  }
  return out;
}

RcgPlayerEntry ParsePlayer(const Node& n) {
  RcgPlayerEntry e;
  const Node& id = ListAt(n, 0, "(side unum)");
  ExpectSize(id, 2, "(side unum)");
  const std::string_view side = AtomAt(id, 0, "side").atom;
  if (side == "l") {
    e.side = Side::kLeft;
  } else if (side == "r") {
    e.side = Side::kRight;
  } else {
    Bad("bad side '" + io::Clip(side) + "'");
  }
  e.unum = IntAt(id, 1, "unum");
  e.type = IntAt(n, 1, "type");
  e.state = ToHexState(AtomAt(n, 2, "state").atom);
  e.pos = {RealAt(n, 3, "x"), RealAt(n, 4, "y")};
  e.vel = {RealAt(n, 5, "vx"), RealAt(n, 6, "vy")};
  e.body = RealAt(n, 7, "body");
  e.neck = RealAt(n, 8, "neck");
  size_t k = 9;
  const Node& v = ListAt(n, k++, "(v ...)");
  ExpectSize(v, 3, "(v ...)");
  if (AtomAt(v, 0, "v").atom != "v") Bad("expected (v ...)");
  const std::string_view q = AtomAt(v, 1, "view quality").atom;
  if (q != "h" && q != "l") Bad("bad view quality");
  e.view_quality = q[0];
  e.view_width = RealAt(v, 2, "view width");
  const Node* g = &ListAt(n, k++, "(fp ...) or (s ...)");
  if (AtomAt(*g, 0, "group name").atom == "fp") {
    ExpectSize(*g, 3, "(fp ...)");
    e.has_focus = true;
    e.focus_dist = RealAt(*g, 1, "focus distance");
    e.focus_dir = RealAt(*g, 2, "focus direction");
    g = &ListAt(n, k++, "(s ...)");
  }
  if (AtomAt(*g, 0, "group name").atom != "s") Bad("expected (s ...)");
  ExpectSize(*g, 5, "(s ...)");
  e.stamina = RealAt(*g, 1, "stamina");
  e.effort = RealAt(*g, 2, "effort");
  e.recovery = RealAt(*g, 3, "recovery");
  e.capacity = RealAt(*g, 4, "capacity");
  const Node& c = ListAt(n, k++, "(c ...)");
  if (AtomAt(c, 0, "c").atom != "c") Bad("expected (c ...)");
  for (size_t j = 1; j < c.items.size(); ++j) e.counts.push_back(IntAt(c, j, "count"));
  if (k != n.items.size()) Bad("unexpected items after (c ...)");
  return e;
}

RcgShow ParseShow(const Node& n) {
  RcgShow s;
  s.time = IntAt(n, 1, "time");
  const Node& b = ListAt(n, 2, "ball");
  ExpectSize(b, 5, "ball");
  const Node& b_name = ListAt(b, 0, "(b)");
  if (b_name.items.size() != 1 || AtomAt(b_name, 0, "b").atom != "b") Bad("expected (b)");
  s.ball_pos = {RealAt(b, 1, "ball x"), RealAt(b, 2, "ball y")};
  s.ball_vel = {RealAt(b, 3, "ball vx"), RealAt(b, 4, "ball vy")};
  for (size_t k = 3; k < n.items.size(); ++k) {
    s.players.push_back(ParsePlayer(ListAt(n, k, "player entry")));
  }
  return s;
}

RcgMessageRecord ParseMessage(std::string_view line) {
  // (msg T B "TEXT"): the text runs to the final `")` and may hold quotes and parentheses.
  RcgMessageRecord m;
  constexpr std::string_view kPrefix = "(msg ";
  if (line.substr(0, kPrefix.size()) != kPrefix) Bad("expected (msg ");
  size_t i = kPrefix.size();
  const size_t sp1 = line.find(' ', i);
  if (sp1 == std::string_view::npos) Bad("bad msg line");
  m.time = ToInt(line.substr(i, sp1 - i), "msg time");
  const size_t sp2 = line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos) Bad("bad msg line");
  m.board = ToInt(line.substr(sp1 + 1, sp2 - sp1 - 1), "msg board");
  i = sp2 + 1;
  if (i >= line.size() || line[i] != '"' || line.size() < i + 3 ||
      line.substr(line.size() - 2) != "\")") {
    Bad("bad msg text");
  }
  m.text = std::string(line.substr(i + 1, line.size() - 2 - (i + 1)));
  return m;
}

}  // namespace

RcgLog ParseRcg(std::string_view text, std::string_view filename) {
  RcgLog log;
  int line_no = 0;
  try {
    if (text.empty()) Bad("empty file");
    if (text.back() != '\n') {
      line_no = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
      Bad("no LF at the end of the file");
    }
    size_t pos = 0;
    while (pos < text.size()) {
      const size_t end = text.find('\n', pos);
      const std::string_view line = text.substr(pos, end - pos);
      pos = end + 1;
      ++line_no;
      if (line.empty()) Bad("blank line");
      if (line.find('\r') != std::string_view::npos) Bad("CR in line");
      if (line_no == 1) {
        if (line == "ULG5") {
          log.version = 5;
        } else if (line == "ULG6") {
          log.version = 6;
        } else {
          Bad("header is not ULG5 or ULG6");
        }
        continue;
      }
      const int show_index = static_cast<int>(log.shows.size());
      if (line.substr(0, 5) == "(msg ") {
        RcgMessageRecord m = ParseMessage(line);
        m.line = line_no;
        m.show_index = show_index;
        log.messages.push_back(std::move(m));
        continue;
      }
      const Node n = SexpParser(line).ParseLine();
      const std::string_view name = AtomAt(n, 0, "record name").atom;
      if (name == "server_param") {
        log.server_params = ParseParams(n, 1);
      } else if (name == "player_param") {
        log.player_params = ParseParams(n, 1);
      } else if (name == "player_type") {
        std::vector<RcgParam> t = ParseParams(n, 1);
        if (t.empty() || t[0].name != "id") Bad("player_type without (id K) first");
        log.player_types.push_back(std::move(t));
      } else if (name == "playmode") {
        ExpectSize(n, 3, "playmode");
        RcgPlayModeRecord r;
        r.line = line_no;
        r.time = IntAt(n, 1, "time");
        const std::string_view mode = AtomAt(n, 2, "play mode").atom;
        const std::optional<PlayMode> m = ParsePlayMode(mode);
        if (!m) Bad("unknown play mode '" + io::Clip(mode) + "'");
        r.mode = *m;
        r.show_index = show_index;
        log.playmodes.push_back(r);
      } else if (name == "team") {
        ExpectSize(n, 6, "team");
        RcgTeamRecord r;
        r.line = line_no;
        r.time = IntAt(n, 1, "time");
        r.team_l = std::string(AtomAt(n, 2, "left team").atom);
        r.team_r = std::string(AtomAt(n, 3, "right team").atom);
        r.score_l = IntAt(n, 4, "left score");
        r.score_r = IntAt(n, 5, "right score");
        r.show_index = show_index;
        log.teams.push_back(std::move(r));
      } else if (name == "show") {
        RcgShow s = ParseShow(n);
        s.line = line_no;
        log.shows.push_back(std::move(s));
      } else {
        Bad("unknown record '" + io::Clip(name) + "'");
      }
    }
  } catch (const ParseError& e) {
    throw std::runtime_error(std::string(filename) + ":" + std::to_string(line_no) + ": " + e.what);
  }
  return log;
}

RcgLog ReadRcg(const std::string& path) {
  std::string text;
  try {
    text = io::ReadFile(path, kMaxRcgBytes);
  } catch (const io::FileError& e) {
    throw std::runtime_error(std::string("rcg: ") + e.what());
  }
  return ParseRcg(text, path);
}

}  // namespace stormer::sim
