// Parameters driven by the X-macro table of params_table.h: the table of names, kinds and
// member pointers; reading and printing single values; rcssserver's conf-file syntax
// (server.conf / player.conf: `server::name = value`, `player::name = value`, bare names and
// the old `name : value` style, `#` and `//` comments); the shipped presets in
// data/params/<name>.conf; a full conf listing; and a platform-stable FNV-1a hash of every
// value (reals printed with %.17g, so the text reads back exactly). See params.h and
// PHYSICS.md §2.
//
// Errors at this file boundary are ParamsError with a one-line "FILE:LINE: message"; file text
// they quote (a value, a name) is cut by io::Clip. ApplyConf works on a copy and assigns it only
// when the whole text was accepted. Every value is checked against its valid range (the table's
// last column) as it is set; the pairs of STORMER_PARAM_ORDER once the whole text was read.
// ValidatePlayerType holds a PlayerType's fields to the ranges of their rows.
#include "libsim/params.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>
#include <utility>
#include <variant>

#include "libio/files.h"

#ifndef STORMER_DEFAULT_DATA_DIR
#define STORMER_DEFAULT_DATA_DIR "data"
#endif

namespace stormer::sim {
namespace {

// A pointer to the Params field of one parameter.
using Field = std::variant<double Params::*, int Params::*, bool Params::*, std::string Params::*>;

// One row of the table with its field.
struct Entry {
  ParamInfo info;
  Field field;
};

// The table rows with their fields: server parameters first, each group sorted by name.
std::vector<Entry> BuildEntries() {
  std::vector<Entry> entries;
#define STORMER_PARAM_ENTRY(is_player, kind, name, def, unit, doc, range) \
  entries.push_back(                                                      \
      Entry{ParamInfo{#name, ParamKind::k##kind, is_player, unit, doc, range}, &Params::name});
#define STORMER_SERVER_ENTRY(kind, name, def, unit, doc, range) \
  STORMER_PARAM_ENTRY(false, kind, name, def, unit, doc, range)
#define STORMER_PLAYER_ENTRY(kind, name, def, unit, doc, range) \
  STORMER_PARAM_ENTRY(true, kind, name, def, unit, doc, range)
  STORMER_SERVER_PARAMS(STORMER_SERVER_ENTRY)
  STORMER_PLAYER_PARAMS(STORMER_PLAYER_ENTRY)
#undef STORMER_PLAYER_ENTRY
#undef STORMER_SERVER_ENTRY
#undef STORMER_PARAM_ENTRY
  // Server group first, each group alphabetical (the table is written that way; sorting keeps
  // the promise of ParamTable() even if a row is added out of order).
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    if (a.info.is_player_param != b.info.is_player_param) return !a.info.is_player_param;
    return a.info.name < b.info.name;
  });
  return entries;
}

const std::vector<Entry>& Entries() {
  static const std::vector<Entry> entries = BuildEntries();
  return entries;
}

// Indices into Entries() sorted by name, for lookup.
const std::vector<size_t>& ByName() {
  static const std::vector<size_t> by_name = [] {
    const std::vector<Entry>& entries = Entries();
    std::vector<size_t> idx(entries.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(),
              [&](size_t a, size_t b) { return entries[a].info.name < entries[b].info.name; });
    return idx;
  }();
  return by_name;
}

const Entry* FindEntry(std::string_view name) {
  const std::vector<Entry>& entries = Entries();
  const std::vector<size_t>& by_name = ByName();
  auto it =
      std::lower_bound(by_name.begin(), by_name.end(), name,
                       [&](size_t i, std::string_view n) { return entries[i].info.name < n; });
  if (it == by_name.end() || entries[*it].info.name != name) return nullptr;
  return &entries[*it];
}

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

char Lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (Lower(a[i]) != Lower(b[i])) return false;
  }
  return true;
}

// A finite real: the whole token must be a strtod number (exponents and hex allowed).
bool ParseReal(std::string_view text, double* value) {
  if (text.empty() || IsSpace(text.front())) return false;
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return false;
  if (!std::isfinite(v)) return false;
  *value = v;
  return true;
}

// An int: optional sign and decimal digits only, within range.
bool ParseInt(std::string_view text, int* value) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && text.front() == '-') return false;  // "+-3"
  }
  int v = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(first, last, v, 10);
  if (r.ec != std::errc() || r.ptr != last) return false;
  *value = v;
  return true;
}

bool ParseBool(std::string_view text, bool* value) {
  for (std::string_view t : {"true", "on", "1"}) {
    if (EqualsIgnoreCase(text, t)) {
      *value = true;
      return true;
    }
  }
  for (std::string_view f : {"false", "off", "0"}) {
    if (EqualsIgnoreCase(text, f)) {
      *value = false;
      return true;
    }
  }
  return false;
}

// A quoted string ("..." with \" and \\ escapes, or '...' as rcssserver writes them) or one
// bare word without whitespace or quotes.
bool ParseString(std::string_view text, std::string* value) {
  if (text.empty()) return false;
  const char q = text.front();
  if (q == '"' || q == '\'') {
    std::string out;
    size_t i = 1;
    for (; i < text.size(); ++i) {
      const char c = text[i];
      if (c == q) break;
      if (q == '"' && c == '\\' && i + 1 < text.size() &&
          (text[i + 1] == '"' || text[i + 1] == '\\')) {
        out.push_back(text[++i]);
        continue;
      }
      out.push_back(c);
    }
    if (i != text.size() - 1) return false;  // unterminated, or text after the closing quote
    *value = std::move(out);
    return true;
  }
  for (char c : text) {
    if (IsSpace(c) || c == '"' || c == '\'') return false;
  }
  *value = std::string(text);
  return true;
}

std::string FormatReal(double v) {
  if (v == 0.0) v = 0.0;  // -0 prints as 0: equal Params must print (and hash) equally
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string QuoteString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

std::string FormatValue(const Params& params, const Entry& entry) {
  struct Visitor {
    const Params& p;
    std::string operator()(double Params::*f) const { return FormatReal(p.*f); }
    std::string operator()(int Params::*f) const { return std::to_string(p.*f); }
    std::string operator()(bool Params::*f) const { return p.*f ? "true" : "false"; }
    std::string operator()(std::string Params::*f) const { return QuoteString(p.*f); }
  };
  return std::visit(Visitor{params}, entry.field);
}

std::string_view Expected(ParamKind kind) {
  switch (kind) {
    case ParamKind::kReal:
      return "a real number";
    case ParamKind::kInt:
      return "an integer";
    case ParamKind::kBool:
      return "a boolean: true/false/on/off/1/0";
    case ParamKind::kString:
      return "a string: \"...\" or one word";
  }
  return "a value";
}

// The number a real or integer parameter holds (0 for booleans and strings, whose range is
// kAnyValue).
double NumericValue(const Params& params, const Entry& entry) {
  if (const auto* f = std::get_if<double Params::*>(&entry.field)) return params.**f;
  if (const auto* f = std::get_if<int Params::*>(&entry.field)) return params.**f;
  return 0.0;
}

// "name = value is outside its valid range [lo, hi] (unit)", the value's text clipped.
std::string RangeMessage(std::string_view name, std::string_view value_text,
                         const ParamRange& range, std::string_view unit) {
  std::string msg = std::string(name) + " = " + io::Clip(value_text) +
                    " is outside its valid range " + FormatRange(range);
  if (!unit.empty()) msg += " (" + std::string(unit) + ")";
  return msg;
}

// RangeMessage for a row of the table.
std::string RangeError(const Entry& entry, std::string_view value_text) {
  return RangeMessage(entry.info.name, value_text, entry.info.range, entry.info.unit);
}

// Parses `value` for the entry and sets it if it is of the right kind and inside the range;
// otherwise false with *error set and *params unchanged.
bool SetEntry(Params* params, const Entry& entry, std::string_view value, std::string* error) {
  enum class Result { kOk, kBadValue, kOutOfRange };
  struct Visitor {
    Params* p;
    std::string_view text;
    const ParamRange& range;
    Result operator()(double Params::*f) const {
      double v = 0.0;
      if (!ParseReal(text, &v)) return Result::kBadValue;
      if (!range.Contains(v)) return Result::kOutOfRange;
      p->*f = v;
      return Result::kOk;
    }
    Result operator()(int Params::*f) const {
      int v = 0;
      if (!ParseInt(text, &v)) return Result::kBadValue;
      if (!range.Contains(v)) return Result::kOutOfRange;
      p->*f = v;
      return Result::kOk;
    }
    Result operator()(bool Params::*f) const {
      return ParseBool(text, &(p->*f)) ? Result::kOk : Result::kBadValue;
    }
    Result operator()(std::string Params::*f) const {
      return ParseString(text, &(p->*f)) ? Result::kOk : Result::kBadValue;
    }
  };
  const Result result = std::visit(Visitor{params, value, entry.info.range}, entry.field);
  if (result == Result::kOk) return true;
  if (error != nullptr) {
    *error = result == Result::kOutOfRange
                 ? RangeError(entry, value)
                 : "bad value '" + io::Clip(value) + "' for " + std::string(entry.info.name) +
                       " (expected " + std::string(Expected(entry.info.kind)) + ")";
  }
  return false;
}

// One STORMER_PARAM_ORDER pair: lower <= upper is required.
struct OrderPair {
  std::string_view lower_name;
  std::string_view upper_name;
  double Params::*lower;
  double Params::*upper;
};

constexpr OrderPair kOrderPairs[] = {
#define STORMER_ORDER_PAIR(lower, upper) {#lower, #upper, &Params::lower, &Params::upper},
    STORMER_PARAM_ORDER(STORMER_ORDER_PAIR)
#undef STORMER_ORDER_PAIR
};

// "lower = a is greater than upper = b" if the pair is out of order, else "".
std::string OrderError(const Params& params, const OrderPair& pair) {
  if (params.*(pair.lower) <= params.*(pair.upper)) return "";
  return std::string(pair.lower_name) + " = " + FormatReal(params.*(pair.lower)) +
         " is greater than " + std::string(pair.upper_name) + " = " +
         FormatReal(params.*(pair.upper)) + " (they bound one range)";
}

// A PlayerType field and the Params row whose valid range and unit it is held to.
struct TypeField {
  std::string_view name;
  double PlayerType::*field;
  std::string_view row;
};

constexpr TypeField kTypeFields[] = {
    {"player_speed_max", &PlayerType::player_speed_max, "player_speed_max"},
    {"stamina_inc_max", &PlayerType::stamina_inc_max, "stamina_inc_max"},
    {"player_decay", &PlayerType::player_decay, "player_decay"},
    {"inertia_moment", &PlayerType::inertia_moment, "inertia_moment"},
    {"dash_power_rate", &PlayerType::dash_power_rate, "dash_power_rate"},
    {"player_size", &PlayerType::player_size, "player_size"},
    {"kickable_margin", &PlayerType::kickable_margin, "kickable_margin"},
    {"kick_rand", &PlayerType::kick_rand, "kick_rand"},
    {"extra_stamina", &PlayerType::extra_stamina, "extra_stamina"},
    {"effort_max", &PlayerType::effort_max, "effort_init"},
    {"effort_min", &PlayerType::effort_min, "effort_min"},
    {"kick_power_rate", &PlayerType::kick_power_rate, "kick_power_rate"},
    {"foul_detect_probability", &PlayerType::foul_detect_probability, "foul_detect_probability"},
    {"catchable_area_l_stretch", &PlayerType::catchable_area_l_stretch,
     "catchable_area_l_stretch_max"},
};

// The first problem of params as ValidateParams reports it, with the index of the entry (or
// of the pair's entries) it is about; "" if none.
std::string FirstProblem(const Params& params, std::vector<size_t>* entries_involved) {
  const std::vector<Entry>& entries = Entries();
  for (size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    if (e.info.kind != ParamKind::kReal && e.info.kind != ParamKind::kInt) continue;
    const double v = NumericValue(params, e);
    if (!std::isfinite(v) || !e.info.range.Contains(v)) {
      entries_involved->assign(1, i);
      return RangeError(e, FormatValue(params, e));
    }
  }
  for (const OrderPair& pair : kOrderPairs) {
    std::string error = OrderError(params, pair);
    if (error.empty()) continue;
    entries_involved->clear();
    for (size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].info.name == pair.lower_name || entries[i].info.name == pair.upper_name) {
        entries_involved->push_back(i);
      }
    }
    return error;
  }
  return "";
}

// The line without its comment: `#` or `//` outside quotes starts a comment.
std::string_view StripComment(std::string_view line) {
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (quote == '"' && c == '\\' && i + 1 < line.size()) {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' || (c == '/' && i + 1 < line.size() && line[i + 1] == '/')) {
      return line.substr(0, i);
    }
  }
  return line;
}

// Position of the separator of `name = value` or `name : value` (a single ':', not the '::' of
// a group prefix), or npos.
size_t FindSeparator(std::string_view s) {
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '=') return i;
    if (s[i] == ':') {
      if (i + 1 < s.size() && s[i + 1] == ':') {
        ++i;
        continue;
      }
      return i;
    }
  }
  return std::string_view::npos;
}

bool IsIdentifier(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

// Applies one non-blank, comment-free line to *params; false with *error on failure. On
// success *index is the index of the parameter set in Entries().
bool ApplyLine(std::string_view line, Params* params, std::string* error, size_t* index) {
  const size_t sep = FindSeparator(line);
  if (sep == std::string_view::npos) {
    *error = "syntax error: expected 'name = value'";
    return false;
  }
  const std::string_view lhs = Trim(line.substr(0, sep));
  const std::string_view value = Trim(line.substr(sep + 1));
  std::string_view group;
  std::string_view name = lhs;
  if (const size_t colons = lhs.find("::"); colons != std::string_view::npos) {
    group = Trim(lhs.substr(0, colons));
    name = Trim(lhs.substr(colons + 2));
  }
  if (!IsIdentifier(name) || (!group.empty() && !IsIdentifier(group)) ||
      (group.empty() && lhs.find("::") != std::string_view::npos) || value.empty()) {
    *error = "syntax error: expected 'name = value'";
    return false;
  }
  if (!group.empty() && group != "server" && group != "player") {
    *error = "unknown parameter '" + io::Clip(lhs) + "' (groups are server:: and player::)";
    return false;
  }
  const Entry* entry = FindEntry(name);
  if (entry == nullptr) {
    *error = "unknown parameter '" + io::Clip(name) + "'";
    return false;
  }
  const std::string_view group_of_entry = entry->info.is_player_param ? "player" : "server";
  if (!group.empty() && group != group_of_entry) {
    *error = "'" + std::string(name) + "' is a " + std::string(group_of_entry) +
             " parameter (write " + std::string(group_of_entry) + "::" + std::string(name) +
             ", not " + std::string(group) + "::" + std::string(name) + ")";
    return false;
  }
  *index = static_cast<size_t>(entry - Entries().data());
  return SetEntry(params, *entry, value, error);
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out.empty() ? "none" : out;
}

}  // namespace

PlayerType DefaultPlayerType(const Params& params) {
  PlayerType t;
  t.player_speed_max = params.player_speed_max;
  t.stamina_inc_max = params.stamina_inc_max;
  t.player_decay = params.player_decay;
  t.inertia_moment = params.inertia_moment;
  t.dash_power_rate = params.dash_power_rate;
  t.player_size = params.player_size;
  t.kickable_margin = params.kickable_margin;
  t.kick_rand = params.kick_rand;
  t.extra_stamina = params.extra_stamina;
  t.effort_max = params.effort_init;
  t.effort_min = params.effort_min;
  t.kick_power_rate = params.kick_power_rate;
  t.foul_detect_probability = params.foul_detect_probability;
  t.catchable_area_l_stretch = 1.0;
  return t;
}

void ValidatePlayerType(const PlayerType& type) {
  for (const TypeField& f : kTypeFields) {
    const ParamInfo& row = FindEntry(f.row)->info;
    const double v = type.*(f.field);
    if (!std::isfinite(v) || !row.range.Contains(v)) {
      throw ParamsError(RangeMessage(f.name, FormatReal(v), row.range, row.unit));
    }
  }
  if (type.effort_min > type.effort_max) {
    throw ParamsError("effort_min = " + FormatReal(type.effort_min) +
                      " is greater than effort_max = " + FormatReal(type.effort_max) +
                      " (they bound one range)");
  }
}

const std::vector<ParamInfo>& ParamTable() {
  static const std::vector<ParamInfo> table = [] {
    std::vector<ParamInfo> infos;
    for (const Entry& e : Entries()) infos.push_back(e.info);
    return infos;
  }();
  return table;
}

const ParamInfo* FindParam(std::string_view name) {
  for (const ParamInfo& info : ParamTable()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

bool SetParam(Params* params, std::string_view name, std::string_view value, std::string* error) {
  const Entry* entry = FindEntry(name);
  if (entry == nullptr) {
    if (error != nullptr) *error = "unknown parameter '" + io::Clip(name) + "'";
    return false;
  }
  return SetEntry(params, *entry, value, error);  // the parsers write only on success
}

std::string GetParam(const Params& params, std::string_view name) {
  const Entry* entry = FindEntry(name);
  if (entry == nullptr) throw ParamsError("unknown parameter '" + io::Clip(name) + "'");
  return FormatValue(params, *entry);
}

std::string FormatRange(const ParamRange& range) {
  if (range.IsUnrestricted()) return "any finite value";
  auto bound = [](double v) {
    if (std::isinf(v)) return std::string(v > 0 ? "inf" : "-inf");
    return FormatReal(v);
  };
  return std::string(range.lo_open ? "(" : "[") + bound(range.lo) + ", " + bound(range.hi) +
         (range.hi_open ? ")" : "]");
}

void ValidateParams(const Params& params) {
  std::vector<size_t> involved;
  const std::string problem = FirstProblem(params, &involved);
  if (!problem.empty()) throw ParamsError(problem);
}

void ApplyConf(std::string_view text, std::string_view filename, Params* params) {
  text = io::SkipUtf8Bom(text);  // some editors start a UTF-8 file with one
  Params result = *params;
  std::vector<size_t> line_of(Entries().size(), 0);  // where each parameter was set (0: not)
  size_t line_number = 0;
  while (!text.empty() || line_number == 0) {
    ++line_number;
    const size_t nl = text.find('\n');
    const std::string_view raw = text.substr(0, nl);
    text = (nl == std::string_view::npos) ? std::string_view() : text.substr(nl + 1);
    const std::string_view line = Trim(StripComment(raw));
    if (line.empty()) continue;
    std::string error;
    size_t index = 0;
    if (!ApplyLine(line, &result, &error, &index)) {
      throw ParamsError(std::string(filename) + ":" + std::to_string(line_number) + ": " + error);
    }
    line_of[index] = line_number;
  }
  // Pairs out of order (or a bad value the given Params already had): name the line of the
  // later setting involved, or only the file if the text set none of them.
  std::vector<size_t> involved;
  const std::string problem = FirstProblem(result, &involved);
  if (!problem.empty()) {
    size_t line = 0;
    for (size_t i : involved) line = std::max(line, line_of[i]);
    throw ParamsError(std::string(filename) + (line > 0 ? ":" + std::to_string(line) : "") + ": " +
                      problem);
  }
  *params = std::move(result);
}

void ApplyConfFile(const std::string& path, Params* params) {
  std::string text;
  try {
    text = io::ReadFile(path, kMaxConfBytes);
  } catch (const io::FileError& e) {
    throw ParamsError(e.what());
  }
  ApplyConf(text, path, params);
}

std::vector<std::string> PresetNames() {
  std::vector<std::string> names;
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::path(DataDir()) / "params";
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::filesystem::path& p = it->path();
    if (p.extension() == ".conf" && it->is_regular_file(ec)) names.push_back(p.stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

bool IsPresetPath(const std::string& name_or_path) {
  return name_or_path.find('/') != std::string::npos ||
         (name_or_path.size() >= 5 &&
          name_or_path.compare(name_or_path.size() - 5, 5, ".conf") == 0);
}

}  // namespace

std::string PresetPath(const std::string& name_or_path) {
  return IsPresetPath(name_or_path) ? name_or_path
                                    : DataDir() + "/params/" + name_or_path + ".conf";
}

Params LoadPreset(const std::string& name_or_path) {
  Params params;
  if (IsPresetPath(name_or_path)) {
    ApplyConfFile(name_or_path, &params);
    return params;
  }
  const std::vector<std::string> names = PresetNames();
  if (std::find(names.begin(), names.end(), name_or_path) == names.end()) {
    throw ParamsError("unknown preset '" + io::Clip(name_or_path) + "' (known presets: " +
                      JoinNames(names) + "; looked in " + DataDir() + "/params)");
  }
  ApplyConfFile(PresetPath(name_or_path), &params);
  return params;
}

std::string ParamsToConf(const Params& params) {
  std::string out =
      "# stormer parameters: every rcssserver v19 server and player parameter, as conf-file\n"
      "# text (reals with 17 significant digits, so they read back exactly).\n";
  bool player_group_started = false;
  out += "\n# server parameters (server.conf)\n";
  for (const Entry& e : Entries()) {
    if (e.info.is_player_param && !player_group_started) {
      out += "\n# player parameters (player.conf)\n";
      player_group_started = true;
    }
    out += e.info.is_player_param ? "player::" : "server::";
    out += e.info.name;
    out += " = ";
    out += FormatValue(params, e);
    out += '\n';
  }
  return out;
}

std::vector<std::string> ParamDifferences(const Params& a, const Params& b) {
  std::vector<std::string> out;
  for (const Entry& e : Entries()) {
    const std::string va = FormatValue(a, e), vb = FormatValue(b, e);
    if (va != vb) out.push_back(std::string(e.info.name) + " " + va + " / " + vb);
  }
  return out;
}

uint64_t ParamsHash(const Params& params) {
  uint64_t h = 0xCBF29CE484222325ULL;
  auto add = [&h](std::string_view s) {
    for (char c : s) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001B3ULL;
  };
  for (const Entry& e : Entries()) {
    add(e.info.name);
    add("=");
    add(FormatValue(params, e));
    add("\n");
  }
  return h;
}

std::string DataDir() {
  const char* env = std::getenv("STORMER_DATA_DIR");
  if (env != nullptr && env[0] != '\0') return env;
  return STORMER_DEFAULT_DATA_DIR;
}

}  // namespace stormer::sim
