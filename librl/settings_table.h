// Settings tables: one list of entries per trainer that drives everything a run's settings are
// used for — the printed settings, the command-line flags, the keys a checkpoint must share with
// the run resuming it, the metadata written into the net file, and the printed resume command —
// so that these can never drift apart (a flag that does not reach the settings, a resume command
// that forgets a setting). In the spirit of MuJoCo's one parameter table.
//
// An entry names a setting (its metadata key), its flag, a help text, the roles it plays, and how
// to read it as exact text and set it from text (with range checks). Values are text so that a
// checkpoint or a net file stores them exactly (doubles in shortest round-trip form).
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "libio/files.h"
#include "librl/text.h"

namespace stormer::rl {

// Ordered key/value pairs (checkpoint and net-file metadata).
using Metadata = std::vector<std::pair<std::string, std::string>>;

// The value for *key* in *metadata*, or *fallback* if absent (first match wins).
inline std::string MetadataValue(const Metadata& metadata, std::string_view key,
                                 std::string_view fallback = "") {
  for (const auto& [k, v] : metadata) {
    if (k == key) return v;
  }
  return std::string(fallback);
}

// A bad setting value; what() is one line without the flag (callers prefix it).
class SettingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The roles of a setting (bit flags).
enum SettingRole : unsigned {
  kSettingShown = 1,    // printed in the effective settings
  kSettingResume = 2,   // a checkpoint must have been written with the same value
  kSettingNetFile = 4,  // written into the net file's metadata
  kSettingCommand = 8,  // part of the printed resume command
  kSettingAll = 15,
};

// One setting of a settings struct S.
template <typename S>
struct Setting {
  std::string key;   // metadata key and printed name, e.g. "learning_rate"
  std::string flag;  // command-line flag, e.g. "--lr"; "" = no flag
  std::string help;  // one line for --help
  unsigned roles = kSettingAll;
  std::function<std::string(const S&)> get;             // the exact text of the value
  std::function<void(S*, const std::string&)> set;      // sets from text; throws SettingError
  std::function<std::string(const S&)> show = nullptr;  // printed form (default: get)
  bool is_switch = false;  // a flag without a value (true when given), e.g. --resume
  // Whether the setting applies to a run with these settings (default: always). One that does
  // not (a knob of another learner) is not printed, stored, checked on resume or put in the
  // resume command.
  std::function<bool(const S&)> applies = nullptr;
  bool AppliesTo(const S& s) const { return !applies || applies(s); }
};

template <typename S>
using SettingsTable = std::vector<Setting<S>>;

// Text of a value for messages: control bytes escaped, at most 40 characters (io::Clip).
inline std::string Clip(const std::string& text) { return io::Clip(text); }

// Parses a number of type T from the whole of *text* within [lo, hi]; finite for doubles.
template <typename T>
T ParseSettingNumber(const std::string& text, T lo, T hi) {
  T value{};
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, value);
  if (text.empty() || r.ptr != end || r.ec == std::errc::invalid_argument) {
    throw SettingError("'" + Clip(text) + "' is not " +
                       (std::is_integral_v<T> ? "an integer" : "a number"));
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) throw SettingError("'" + Clip(text) + "' is not a finite number");
  }
  if (r.ec == std::errc::result_out_of_range || value < lo || value > hi) {
    throw SettingError("'" + Clip(text) + "' is out of range [" + ExactText(double(lo)) + ", " +
                       ExactText(double(hi)) + "]");
  }
  return value;
}

// A numeric field setting (int, int64_t, uint64_t or double) with an allowed range.
template <typename S, typename T>
Setting<S> NumberSetting(std::string key, std::string flag, std::string help, unsigned roles,
                         T S::*field, T lo, T hi) {
  Setting<S> e;
  e.key = std::move(key);
  e.flag = std::move(flag);
  e.help = std::move(help);
  e.roles = roles;
  e.get = [field](const S& s) {
    if constexpr (std::is_floating_point_v<T>) {
      return ExactText(s.*field);
    } else {
      return std::to_string(s.*field);
    }
  };
  e.set = [field, lo, hi](S* s, const std::string& text) {
    s->*field = ParseSettingNumber<T>(text, lo, hi);
  };
  return e;
}

// A text field setting; with `allowed` non-empty only those values are accepted; with
// `non_empty` the empty text is refused.
template <typename S>
Setting<S> TextSetting(std::string key, std::string flag, std::string help, unsigned roles,
                       std::string S::*field, std::vector<std::string> allowed = {},
                       bool non_empty = false) {
  Setting<S> e;
  e.key = std::move(key);
  e.flag = std::move(flag);
  e.help = std::move(help);
  e.roles = roles;
  e.get = [field](const S& s) { return s.*field; };
  e.set = [field, allowed, non_empty](S* s, const std::string& text) {
    if (non_empty && text.empty()) throw SettingError("must not be empty");
    if (!allowed.empty()) {
      bool ok = false;
      std::string list;
      for (const std::string& a : allowed) {
        ok = ok || a == text;
        list += (list.empty() ? "" : ", ") + a;
      }
      if (!ok) throw SettingError("'" + Clip(text) + "' is not one of " + list);
    }
    s->*field = text;
  };
  return e;
}

// A boolean switch (given = true).
template <typename S>
Setting<S> SwitchSetting(std::string key, std::string flag, std::string help, unsigned roles,
                         bool S::*field) {
  Setting<S> e;
  e.key = std::move(key);
  e.flag = std::move(flag);
  e.help = std::move(help);
  e.roles = roles;
  e.is_switch = true;
  e.get = [field](const S& s) { return std::string(s.*field ? "1" : "0"); };
  e.set = [field](S* s, const std::string& text) {
    if (text != "0" && text != "1") throw SettingError("'" + Clip(text) + "' is not 0 or 1");
    s->*field = text == "1";
  };
  return e;
}

// The entry with *key*; throws std::invalid_argument if there is none.
template <typename S>
const Setting<S>& FindSetting(const SettingsTable<S>& table, std::string_view key) {
  for (const Setting<S>& e : table) {
    if (e.key == key) return e;
  }
  throw std::invalid_argument("no setting '" + std::string(key) + "'");
}

// The effective settings, one "key  value" line each (entries with kSettingShown).
template <typename S>
std::string DescribeSettings(const SettingsTable<S>& table, const S& s) {
  size_t width = 0;
  for (const Setting<S>& e : table) width = std::max(width, e.key.size());
  std::string out;
  for (const Setting<S>& e : table) {
    if (!(e.roles & kSettingShown) || !e.AppliesTo(s)) continue;
    out +=
        e.key + std::string(width + 2 - e.key.size(), ' ') + (e.show ? e.show(s) : e.get(s)) + "\n";
  }
  return out;
}

// (key, exact value) of every entry with *role*.
template <typename S>
Metadata SettingsMetadata(const SettingsTable<S>& table, const S& s, unsigned role) {
  Metadata m;
  for (const Setting<S>& e : table) {
    if ((e.roles & role) && e.AppliesTo(s)) m.emplace_back(e.key, e.get(s));
  }
  return m;
}

// Throws SettingError("FILE: written with KEY = A, this run has KEY = B; ...") unless
// *metadata* (a checkpoint's) holds the same value for every kSettingResume entry.
template <typename S>
void CheckSettingsMatch(const SettingsTable<S>& table, const S& s, const Metadata& metadata,
                        const std::string& file) {
  for (const Setting<S>& e : table) {
    if (!(e.roles & kSettingResume) || !e.AppliesTo(s)) continue;
    const std::string stored = MetadataValue(metadata, e.key, "<none>");
    const std::string value = e.get(s);
    if (stored != value) {
      throw SettingError(file + ": written with " + e.key + " = " + Clip(stored) +
                         ", this run has " + e.key + " = " + Clip(value) +
                         "; refusing to resume with other settings");
    }
  }
}

// Quotes a word for a POSIX shell if it needs it.
inline std::string ShellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-./=:,+") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// "PROGRAM --flag value ..." for every entry with kSettingCommand and a flag (its first name;
// switches only when set, empty values left out), then *tail* (e.g. "--resume"). Keys in *skip*
// are left out: the settings a program fixes itself and does not take as flags (train-2v1's
// task), so that the printed command runs.
template <typename S>
std::string SettingsCommandLine(const std::string& program, const SettingsTable<S>& table,
                                const S& s, const std::string& tail = "",
                                const std::vector<std::string>& skip = {}) {
  std::string out = program;
  for (const Setting<S>& e : table) {
    if (!(e.roles & kSettingCommand) || e.flag.empty() || !e.AppliesTo(s)) continue;
    if (std::find(skip.begin(), skip.end(), e.key) != skip.end()) continue;
    const std::string flag = e.flag.substr(0, e.flag.find(','));  // the first of its names
    const std::string value = e.get(s);
    if (e.is_switch) {
      if (value == "1") out += " " + flag;
      continue;
    }
    if (value.empty()) continue;  // an unset optional value (a path derived from another)
    out += " " + flag + " " + ShellQuote(value);
  }
  if (!tail.empty()) out += " " + tail;
  return out;
}

}  // namespace stormer::rl
