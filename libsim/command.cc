// Player commands: the factories, and reading and writing the soccer server's text syntax
// (PHYSICS.md §3 Phase A, §5-§7, §10; see command.h).
//
// ParseCommand reads one or two S-expressions: a body command `(kick P D)`, `(dash P)`,
// `(dash P D)`, `(dash (l P D) (r P D))` (either leg optional, in either order), `(turn M)`,
// `(catch D)`, `(tackle D)`, `(tackle D on|off|true|false)`, `(move X Y)`, and/or one
// `(turn_neck M)`, with any whitespace between tokens. Numbers are strtod numbers that must use
// the whole token and be finite. FormatCommand prints doubles with %.17g so that the text
// parses back to the identical command (bit for bit, -0 included). Two commands have no text
// form: None without a turn_neck formats as "" (a client that does nothing sends nothing, and ""
// does not parse), and a dash with no active leg formats as "(dash)", which does not parse
// either. Not a hot path: ParseCommand allocates. Error messages are one line: input text
// they quote shows control characters as \xHH and is cut to 40 characters (io::Clip).
#include "libsim/command.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <vector>

#include "libsim/params.h"
#include "libsim/sexp.h"

namespace stormer::sim {
namespace {

// Input text as it may appear inside a one-line error message: control characters (a line
// break among them) as \xHH, cut to at most 40 characters (io::Clip, libio/files.h).
std::string Printable(std::string_view text) { return io::Clip(text); }

// Commands nest at most two levels (a dash's legs); the reader refuses more than 8.
constexpr int kMaxDepth = 8;

// A finite number using the whole atom.
bool ParseNumber(const Sexp& s, double* value, std::string* error) {
  if (!s.is_atom() || s.text.empty()) {
    *error = "expected a number";
    return false;
  }
  const std::string token(s.text);
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size() || !std::isfinite(v)) {
    *error = "bad number '" + Printable(token) + "'";
    return false;
  }
  *value = v;
  return true;
}

// Reads the n numeric arguments of a (name a1 .. an) list.
bool ParseArgs(const Sexp& list, size_t n, double* values, std::string* error) {
  const std::string_view name = list.items[0].text;
  if (list.items.size() != n + 1) {
    *error =
        std::string(name) + ": expected " + std::to_string(n) + (n == 1 ? " number" : " numbers");
    return false;
  }
  for (size_t i = 0; i < n; ++i) {
    if (!ParseNumber(list.items[i + 1], &values[i], error)) {
      *error = std::string(name) + ": " + *error;
      return false;
    }
  }
  return true;
}

// `(l P D)` or `(r P D)` inside a dash.
bool ParseLeg(const Sexp& s, Command* c, std::string* error) {
  if (!s.is_list() || s.items.empty() || !s.items[0].is_atom() ||
      (s.items[0].text != "l" && s.items[0].text != "r")) {
    *error = "dash: expected numbers or legs (l P D) / (r P D)";
    return false;
  }
  DashLeg* leg = s.items[0].text == "l" ? &c->left : &c->right;
  if (leg->active) {
    *error = "dash: leg '" + std::string(s.items[0].text) + "' given twice";
    return false;
  }
  double v[2];
  if (!ParseArgs(s, 2, v, error)) {
    *error = "dash " + *error;
    return false;
  }
  *leg = DashLeg{true, v[0], v[1]};
  return true;
}

bool ParseDash(const Sexp& list, Command* c, std::string* error) {
  c->type = CommandType::kDash;
  const size_t n = list.items.size() - 1;
  if (n >= 1 && list.items[1].is_list()) {
    if (n > 2) {
      *error = "dash: at most two legs";
      return false;
    }
    for (size_t i = 1; i <= n; ++i) {
      if (!ParseLeg(list.items[i], c, error)) return false;
    }
    return true;
  }
  double v[2] = {0.0, 0.0};
  if (n != 1 && n != 2) {
    *error = "dash: expected (dash P), (dash P D) or (dash (l P D) (r P D))";
    return false;
  }
  if (!ParseArgs(list, n, v, error)) return false;
  c->left = c->right = DashLeg{true, v[0], v[1]};
  return true;
}

bool ParseTackle(const Sexp& list, Command* c, std::string* error) {
  c->type = CommandType::kTackle;
  const size_t n = list.items.size() - 1;
  if (n != 1 && n != 2) {
    *error = "tackle: expected (tackle D) or (tackle D on|off)";
    return false;
  }
  if (!ParseNumber(list.items[1], &c->dir, error)) {
    *error = "tackle: " + *error;
    return false;
  }
  if (n == 2) {
    const Sexp& f = list.items[2];
    if (f.is_atom() && (f.text == "on" || f.text == "true")) {
      c->foul = true;
    } else if (f.is_atom() && (f.text == "off" || f.text == "false")) {
      c->foul = false;
    } else {
      *error = "tackle: foul flag must be on, off, true or false";
      return false;
    }
  }
  return true;
}

// One top-level list: a body command into *body or a turn_neck into *neck.
bool ParseOne(const Sexp& list, Command* body, bool* has_body, bool* has_neck, double* neck,
              std::string* error) {
  if (list.items.empty() || !list.items[0].is_atom()) {
    *error = "expected a command name after '('";
    return false;
  }
  const std::string_view name = list.items[0].text;
  if (name == "turn_neck") {
    if (*has_neck) {
      *error = "more than one turn_neck";
      return false;
    }
    *has_neck = true;
    return ParseArgs(list, 1, neck, error);
  }
  if (*has_body) {
    *error = "more than one body command";
    return false;
  }
  *has_body = true;
  Command& c = *body;
  double v[2];
  if (name == "kick") {
    if (!ParseArgs(list, 2, v, error)) return false;
    c = Command::Kick(v[0], v[1]);
  } else if (name == "dash") {
    return ParseDash(list, &c, error);
  } else if (name == "turn") {
    if (!ParseArgs(list, 1, v, error)) return false;
    c = Command::Turn(v[0]);
  } else if (name == "catch") {
    if (!ParseArgs(list, 1, v, error)) return false;
    c = Command::Catch(v[0]);
  } else if (name == "tackle") {
    return ParseTackle(list, &c, error);
  } else if (name == "move") {
    if (!ParseArgs(list, 2, v, error)) return false;
    c = Command::Move(v[0], v[1]);
  } else {
    *error = "unknown command '" + Printable(name) + "'";
    return false;
  }
  return true;
}

// Appends "(name a1 .. an)" with the numbers printed %.17g (exact round trip through strtod).
void AppendList(std::string* out, std::string_view name, std::initializer_list<double> args) {
  out->push_back('(');
  out->append(name);
  for (double v : args) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), " %.17g", v);
    out->append(buf);
  }
  out->push_back(')');
}

}  // namespace

Command Command::Kick(double power, double dir_deg) {
  Command c;
  c.type = CommandType::kKick;
  c.power = power;
  c.dir = dir_deg;
  return c;
}

Command Command::Dash(double power, double dir_deg) {
  Command c;
  c.type = CommandType::kDash;
  c.left = c.right = DashLeg{true, power, dir_deg};
  return c;
}

Command Command::DashLegs(DashLeg left, DashLeg right) {
  Command c;
  c.type = CommandType::kDash;
  c.left = left;
  c.right = right;
  return c;
}

Command Command::Turn(double moment_deg) {
  Command c;
  c.type = CommandType::kTurn;
  c.dir = moment_deg;
  return c;
}

Command Command::Catch(double dir_deg) {
  Command c;
  c.type = CommandType::kCatch;
  c.dir = dir_deg;
  return c;
}

Command Command::Tackle(double dir_deg, bool foul) {
  Command c;
  c.type = CommandType::kTackle;
  c.dir = dir_deg;
  c.foul = foul;
  return c;
}

Command Command::Move(double x, double y) {
  Command c;
  c.type = CommandType::kMove;
  c.x = x;
  c.y = y;
  return c;
}

Command& Command::WithTurnNeck(double moment_deg) {
  turn_neck = true;
  neck_moment = moment_deg;
  return *this;
}

std::optional<Command> ParseCommand(std::string_view text, std::string* error) {
  std::string local_error;
  std::string* err = error != nullptr ? error : &local_error;
  std::vector<Sexp> lists;
  if (!ReadSexps(text, kMaxDepth, &lists, err)) return std::nullopt;
  if (lists.empty()) {
    *err = "empty command";
    return std::nullopt;
  }
  Command body;
  bool has_body = false;
  bool has_neck = false;
  double neck = 0.0;
  for (const Sexp& list : lists) {
    if (!ParseOne(list, &body, &has_body, &has_neck, &neck, err)) return std::nullopt;
  }
  if (has_neck) body.WithTurnNeck(neck);
  return body;
}

std::string FormatCommand(const Command& command) {
  std::string out;
  switch (command.type) {
    case CommandType::kNone:
      break;
    case CommandType::kKick:
      AppendList(&out, "kick", {command.power, command.dir});
      break;
    case CommandType::kDash: {
      const DashLeg& l = command.left;
      const DashLeg& r = command.right;
      const bool same_legs = l.active && r.active && l.power == r.power && l.dir == r.dir &&
                             std::signbit(l.power) == std::signbit(r.power) &&
                             std::signbit(l.dir) == std::signbit(r.dir);
      if (same_legs) {
        AppendList(&out, "dash", {l.power, l.dir});
      } else {
        out.append("(dash");
        if (l.active) {
          out.push_back(' ');
          AppendList(&out, "l", {l.power, l.dir});
        }
        if (r.active) {
          out.push_back(' ');
          AppendList(&out, "r", {r.power, r.dir});
        }
        out.push_back(')');
      }
      break;
    }
    case CommandType::kTurn:
      AppendList(&out, "turn", {command.dir});
      break;
    case CommandType::kCatch:
      AppendList(&out, "catch", {command.dir});
      break;
    case CommandType::kTackle:
      AppendList(&out, "tackle", {command.dir});
      if (command.foul) out.insert(out.size() - 1, " on");
      break;
    case CommandType::kMove:
      AppendList(&out, "move", {command.x, command.y});
      break;
  }
  if (command.turn_neck) AppendList(&out, "turn_neck", {command.neck_moment});
  return out;
}

}  // namespace stormer::sim
