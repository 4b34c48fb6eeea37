#include "libview/replay.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <utility>

#include "libio/atomic_file.h"
#include "libio/files.h"
#include "libsim/play_mode.h"
#include "libview/templates.h"

namespace stormer::view {
namespace {

using nlohmann::json;

// The pitch of rcssserver (fixed, not parameters): 105 x 68 m, the areas and the circle.
constexpr double kPitchLength = 105.0, kPitchWidth = 68.0;
constexpr double kPenaltyAreaLength = 16.5, kPenaltyAreaWidth = 40.32;
constexpr double kGoalAreaLength = 5.5, kGoalAreaWidth = 18.32;
constexpr double kCentreCircleRadius = 9.15, kPenaltySpotDistance = 11.0, kGoalDepth = 2.44;

[[noreturn]] void Bad(std::string_view filename, const std::string& what) {
  throw std::runtime_error(std::string(filename) + ": " + what);
}

// The value of parameter `name` in `params` as a number, `fallback` if absent.
double ParamValue(const std::vector<sim::RcgParam>& params, std::string_view name, double fallback,
                  std::string_view filename) {
  for (const sim::RcgParam& p : params) {
    if (p.name != name) continue;
    double v = 0.0;
    const char* end = p.value.data() + p.value.size();
    const auto r = std::from_chars(p.value.data(), end, v);
    if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) {
      Bad(filename,
          "parameter " + io::Clip(p.name) + " is not a number: '" + io::Clip(p.value) + "'");
    }
    return v;
  }
  return fallback;
}

// The index of the player type with (id K) in `types`, -1 if none.
int TypeIndex(const std::vector<std::vector<sim::RcgParam>>& types, int id) {
  for (size_t i = 0; i < types.size(); ++i) {
    if (!types[i].empty() && types[i][0].name == "id" && types[i][0].value == std::to_string(id)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// The frame a message belongs to: the show at `show_index` if it carries the message's T, else
// the show just before it if that one does (a decision is logged with the T of the world it was
// made in, before that cycle's step is written), else the show at show_index (clamped).
int FrameOf(const sim::RcgLog& log, int show_index, int time) {
  const int n = static_cast<int>(log.shows.size());
  if (show_index < n && log.shows[show_index].time == time) return show_index;
  if (show_index > 0 && show_index <= n && log.shows[show_index - 1].time == time) {
    return show_index - 1;
  }
  return std::min(show_index, n - 1);
}

// "A2: pass" -> side 'l', unum 2, "pass"; false for any other text.
bool ParseDecision(std::string_view text, char* side, int* unum, std::string* move) {
  if (text.size() < 4 || (text[0] != 'A' && text[0] != 'D')) return false;
  int u = 0;
  const auto r = std::from_chars(text.data() + 1, text.data() + text.size(), u);
  if (r.ec != std::errc() || u < 1 || u > 11) return false;
  const std::string_view rest(r.ptr, text.data() + text.size() - r.ptr);
  if (rest.size() < 3 || rest.substr(0, 2) != ": ") return false;
  *side = text[0] == 'A' ? 'l' : 'r';
  *unum = u;
  *move = std::string(rest.substr(2));
  return true;
}

// Parses "(reach (S U) X Y C)(reach ...)" (blanks between groups allowed) into
// [[slot, x, y, cycles], ...]; throws naming the file on anything else.
json ParseReach(std::string_view text, const std::map<std::pair<char, int>, int>& slots,
                std::string_view filename, int line) {
  json out = json::array();
  size_t i = 0;
  auto fail = [&](const std::string& what) {
    Bad(filename, "line " + std::to_string(line) + ": reach annotation: " + what);
  };
  auto skip_blanks = [&] {
    while (i < text.size() && text[i] == ' ') ++i;
  };
  auto number = [&](double* v) {
    skip_blanks();
    const auto r = std::from_chars(text.data() + i, text.data() + text.size(), *v);
    if (r.ec != std::errc() || !std::isfinite(*v)) fail("expected a number");
    i = static_cast<size_t>(r.ptr - text.data());
  };
  auto literal = [&](std::string_view s) {
    skip_blanks();
    if (text.substr(i, s.size()) != s) fail("expected '" + std::string(s) + "'");
    i += s.size();
  };
  skip_blanks();
  while (i < text.size()) {
    literal("(reach (");
    skip_blanks();
    if (i >= text.size() || (text[i] != 'l' && text[i] != 'r')) fail("expected side l or r");
    const char side = text[i++];
    double unum = 0, x = 0, y = 0, cycles = 0;
    number(&unum);
    literal(")");
    number(&x);
    number(&y);
    number(&cycles);
    literal(")");
    // checked before any conversion to int (a huge or fractional number would be undefined)
    if (!(unum >= 1 && unum <= 11) || unum != std::floor(unum)) fail("unum outside 1..11");
    if (!(cycles >= 0 && cycles <= 1e6) || cycles != std::floor(cycles)) {
      fail("cycles not a count");
    }
    const auto it = slots.find({side, static_cast<int>(unum)});
    if (it == slots.end())
      fail("no live player " + std::string(1, side) + std::to_string(static_cast<int>(unum)));
    out.push_back({it->second, x, y, static_cast<int>(cycles)});
    skip_blanks();
  }
  return out;
}

// The template with each marker (found exactly once in the template itself, so that no value
// can be taken for a later marker) replaced by its value.
std::string Fill(std::string_view tmpl,
                 const std::vector<std::pair<std::string_view, std::string>>& values) {
  std::vector<std::pair<size_t, size_t>> at;  // (position in tmpl, index in values)
  for (size_t k = 0; k < values.size(); ++k) {
    const std::string_view marker = values[k].first;
    const size_t pos = tmpl.find(marker);
    if (pos == std::string_view::npos || tmpl.find(marker, pos + 1) != std::string_view::npos) {
      throw std::logic_error("page template: marker " + std::string(marker) +
                             " is missing or repeated");
    }
    at.emplace_back(pos, k);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  size_t from = 0;
  for (const auto& [pos, k] : at) {
    out.append(tmpl.substr(from, pos - from));
    out.append(values[k].second);
    from = pos + values[k].first.size();
  }
  out.append(tmpl.substr(from));
  return out;
}

}  // namespace

std::string EscapeHtml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

json ReplayData(const sim::RcgLog& log, std::string_view title, std::string_view filename) {
  if (log.shows.empty()) Bad(filename, "no show line: nothing to replay");
  const double ball_size = ParamValue(log.server_params, "ball_size", 0.085, filename);
  const double goal_width = ParamValue(log.server_params, "goal_width", 14.02, filename);

  // The players: every slot live in some frame, in (side, unum) order.
  std::map<std::pair<char, int>, int> type_of;  // (side, unum) -> type in its first live show
  for (const sim::RcgShow& s : log.shows) {
    for (const sim::RcgPlayerEntry& p : s.players) {
      if (p.state == 0) continue;
      const char side = p.side == sim::Side::kLeft ? 'l' : 'r';
      type_of.emplace(std::make_pair(side, p.unum), p.type);
    }
  }
  std::map<std::pair<char, int>, int> slots;  // (side, unum) -> index in "players"
  json players = json::array();
  std::vector<double> kickable;
  for (const auto& [key, type] : type_of) {
    const int ti = TypeIndex(log.player_types, type);
    const std::vector<sim::RcgParam> none;
    const std::vector<sim::RcgParam>& tp = ti >= 0 ? log.player_types[ti] : none;
    const double size = ParamValue(tp, "player_size", 0.3, filename);
    const double margin = ParamValue(tp, "kickable_margin", 0.7, filename);
    slots[key] = static_cast<int>(players.size());
    kickable.push_back(size + margin + ball_size);
    players.push_back({{"side", std::string(1, key.first)},
                       {"unum", key.second},
                       {"type", type},
                       {"size", size},
                       {"kickable", size + margin + ball_size}});
  }

  // Frames, with the latest play mode and score before each show.
  json frames = json::array();
  size_t mode_i = 0, team_i = 0;
  std::string mode = "unknown";
  int score_l = 0, score_r = 0;
  for (size_t f = 0; f < log.shows.size(); ++f) {
    while (mode_i < log.playmodes.size() &&
           log.playmodes[mode_i].show_index <= static_cast<int>(f)) {
      mode = std::string(sim::PlayModeName(log.playmodes[mode_i].mode));
      ++mode_i;
    }
    while (team_i < log.teams.size() && log.teams[team_i].show_index <= static_cast<int>(f)) {
      score_l = log.teams[team_i].score_l;
      score_r = log.teams[team_i].score_r;
      ++team_i;
    }
    const sim::RcgShow& s = log.shows[f];
    json p(players.size(), nullptr);
    json holders = json::array();
    for (const sim::RcgPlayerEntry& e : s.players) {
      if (e.state == 0) continue;
      const int k = slots.at({e.side == sim::Side::kLeft ? 'l' : 'r', e.unum});
      p[k] = {e.pos.x, e.pos.y, e.body, e.neck, e.state};
      if (std::hypot(e.pos.x - s.ball_pos.x, e.pos.y - s.ball_pos.y) <= kickable[k]) {
        holders.push_back(k);
      }
    }
    frames.push_back({{"t", s.time},
                      {"mode", mode},
                      {"score", {score_l, score_r}},
                      {"ball", {s.ball_pos.x, s.ball_pos.y, s.ball_vel.x, s.ball_vel.y}},
                      {"p", std::move(p)},
                      {"holders", std::move(holders)},
                      {"reach", json::array()}});
  }

  // Messages: decisions, reach annotations, the result, the rest.
  json decisions = json::array();
  json messages = json::array();
  std::string result;
  for (const sim::RcgMessageRecord& m : log.messages) {
    const int f = FrameOf(log, m.show_index, m.time);
    char side = 'l';
    int unum = 0;
    std::string move;
    if (m.board == 2 && m.text.rfind("(reach ", 0) == 0) {
      for (const json& r : ParseReach(m.text, slots, filename, m.line)) {
        frames[f]["reach"].push_back(r);
      }
    } else if (m.board == 1 && m.text.rfind("(result ", 0) == 0) {
      result = m.text;
    } else if (m.board == 1 && ParseDecision(m.text, &side, &unum, &move) &&
               slots.count({side, unum}) > 0) {
      decisions.push_back(
          {{"frame", f}, {"t", m.time}, {"player", slots.at({side, unum})}, {"text", move}});
    } else {
      messages.push_back({{"frame", f}, {"t", m.time}, {"board", m.board}, {"text", m.text}});
    }
  }

  const std::string team_l = log.teams.empty() ? "" : log.teams.front().team_l;
  const std::string team_r = log.teams.empty() ? "" : log.teams.front().team_r;
  return {{"title", std::string(title)},
          {"version", log.version},
          {"field",
           {{"length", kPitchLength},
            {"width", kPitchWidth},
            {"goal_width", goal_width},
            {"goal_depth", kGoalDepth},
            {"penalty_area_length", kPenaltyAreaLength},
            {"penalty_area_width", kPenaltyAreaWidth},
            {"goal_area_length", kGoalAreaLength},
            {"goal_area_width", kGoalAreaWidth},
            {"centre_circle_radius", kCentreCircleRadius},
            {"penalty_spot_distance", kPenaltySpotDistance}}},
          {"ball_size", ball_size},
          {"teams", {team_l, team_r}},
          {"players", std::move(players)},
          {"frames", std::move(frames)},
          {"decisions", std::move(decisions)},
          {"messages", std::move(messages)},
          {"result", result}};
}

std::string ReplayHtml(const json& data) {
  // '<' occurs in JSON only inside strings, where \u003c means the same: no "</script>" can
  // appear in the block. Invalid UTF-8 in a message becomes U+FFFD.
  std::string encoded;
  for (char c : data.dump(-1, ' ', false, json::error_handler_t::replace)) {
    if (c == '<') {
      encoded += "\\u003c";
    } else {
      encoded.push_back(c);
    }
  }
  return Fill(kReplayTemplate,
              {{"@@STORMER_TITLE@@", EscapeHtml(data.value("title", std::string()))},
               {"@@STORMER_DATA@@", encoded}});
}

std::string ReplayPathFor(const std::string& rcg_path) {
  constexpr std::string_view kExt = ".rcg";
  if (rcg_path.size() > kExt.size() &&
      rcg_path.compare(rcg_path.size() - kExt.size(), kExt.size(), kExt) == 0) {
    return rcg_path.substr(0, rcg_path.size() - kExt.size()) + ".html";
  }
  return rcg_path + ".html";
}

ReplaySummary WriteReplay(const std::string& rcg_path, const std::string& html_path,
                          std::string_view title) {
  const sim::RcgLog log = sim::ReadRcg(rcg_path);
  const std::string name =
      title.empty() ? std::filesystem::path(rcg_path).filename().string() : std::string(title);
  const json data = ReplayData(log, name, rcg_path);
  io::WriteFileAtomic(html_path, ReplayHtml(data));
  ReplaySummary s;
  s.frames = static_cast<int>(data["frames"].size());
  s.decisions = static_cast<int>(data["decisions"].size());
  const json& last = data["frames"].back();
  s.last_cycle = last["t"].get<int>();
  s.final_mode = last["mode"].get<std::string>();
  s.score_l = last["score"][0].get<int>();
  s.score_r = last["score"][1].get<int>();
  return s;
}

std::string ReplayIndexHtml(std::string_view title, std::string_view subtitle,
                            const std::vector<ReplayIndexEntry>& entries) {
  std::string rows;
  for (const ReplayIndexEntry& e : entries) {
    rows += "<tr><td>" + EscapeHtml(e.task) + "</td><td>" + EscapeHtml(e.policy) + "</td><td>" +
            std::to_string(e.episode) + "</td><td class=\"" + EscapeHtml(e.outcome) + "\">" +
            EscapeHtml(e.outcome) + "</td><td>" + std::to_string(e.cycles) + "</td><td><a href=\"" +
            EscapeHtml(e.href) + "\">" + EscapeHtml(e.href) + "</a></td></tr>\n";
  }
  return Fill(kIndexTemplate, {{"@@STORMER_TITLE@@", EscapeHtml(title)},
                               {"@@STORMER_HEADING@@", EscapeHtml(title)},
                               {"@@STORMER_SUBTITLE@@", EscapeHtml(subtitle)},
                               {"@@STORMER_ROWS@@", rows}});
}

}  // namespace stormer::view
