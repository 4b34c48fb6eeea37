// Immutable simulation parameters: rcssserver v19's server and player parameters
// (PHYSICS.md §2), their conf-file syntax, presets, printing and hashing.
//
// Params is a plain struct with one field per row of params_table.h; its defaults are the v19
// built-in values. It is built once (defaults, a preset or conf files), then passed by const&
// to everything that simulates: parameters first in every signature, as in MuJoCo.
// PlayerType holds the per-type values of a heterogeneous player type; type 0 is derived from
// Params (PHYSICS.md §2.7).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "libio/files.h"
#include "libsim/params_range.h"
#include "libsim/params_table.h"

namespace stormer::sim {

/// All server and player parameters, fields named exactly as in server.conf / player.conf.
struct Params {
#define STORMER_PARAM_FIELD_Real(name, def) double name = def;
#define STORMER_PARAM_FIELD_Int(name, def) int name = def;
#define STORMER_PARAM_FIELD_Bool(name, def) bool name = def;
#define STORMER_PARAM_FIELD_String(name, def) std::string name = def;
#define STORMER_PARAM_FIELD(kind, name, def, unit, doc, range) STORMER_PARAM_FIELD_##kind(name, def)
  STORMER_SERVER_PARAMS(STORMER_PARAM_FIELD)
  STORMER_PLAYER_PARAMS(STORMER_PARAM_FIELD)
#undef STORMER_PARAM_FIELD
#undef STORMER_PARAM_FIELD_Real
#undef STORMER_PARAM_FIELD_Int
#undef STORMER_PARAM_FIELD_Bool
#undef STORMER_PARAM_FIELD_String

  bool operator==(const Params&) const = default;
};

/// The values of one heterogeneous player type (PHYSICS.md §2.7), units as in Params.
struct PlayerType {
  double player_speed_max = 1.05;        // m/cycle
  double stamina_inc_max = 45.0;         // stamina/cycle
  double player_decay = 0.4;             // 1/cycle
  double inertia_moment = 5.0;           // 1
  double dash_power_rate = 0.006;        // m/cycle^2 per power unit
  double player_size = 0.3;              // m
  double kickable_margin = 0.7;          // m
  double kick_rand = 0.1;                // 1
  double extra_stamina = 50.0;           // stamina
  double effort_max = 1.0;               // 1
  double effort_min = 0.6;               // 1
  double kick_power_rate = 0.027;        // m/cycle^2 per power unit
  double foul_detect_probability = 0.5;  // 1
  double catchable_area_l_stretch = 1.0;

  bool operator==(const PlayerType&) const = default;
};

/// Heterogeneous type 0: the server defaults of Params.
PlayerType DefaultPlayerType(const Params& params);

/// Throws ParamsError (one line, no file) unless every field of `type` is finite and inside the
/// valid range of its Params row (player_size's for player_size, effort_init's for effort_max,
/// catchable_area_l_stretch_max's for catchable_area_l_stretch) and effort_min <= effort_max:
/// "player_size = 1e+200 is outside its valid range [0.001, 10] (m)". For types read from files
/// (trace files); DefaultPlayerType of valid Params always passes.
void ValidatePlayerType(const PlayerType& type);

/// Kind of a parameter, as in the table.
enum class ParamKind { kReal, kInt, kBool, kString };

/// One row of the parameter table (for tools, printing and documentation).
struct ParamInfo {
  std::string_view name;
  ParamKind kind;
  bool is_player_param;  // player.conf (`player::`) rather than server.conf (`server::`)
  std::string_view unit;
  std::string_view doc;
  ParamRange range;  // valid values (kAnyValue for booleans, strings and unrestricted rows)
};

/// Every parameter, server parameters first, each group in alphabetical order.
const std::vector<ParamInfo>& ParamTable();

/// The table's row of a parameter (nullptr for a name libsim does not know).
const ParamInfo* FindParam(std::string_view name);

/// A parameter file or value that cannot be used; what() is one line naming file:line.
class ParamsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Sets one parameter from its conf-file text ("0.94", "true", "\"name\"").
/// Returns false (params unchanged) with *error set for an unknown name, a bad value or a value
/// outside the parameter's valid range ("name = value is outside its valid range [lo, hi]
/// (unit)"). Pair constraints (STORMER_PARAM_ORDER) are checked by ValidateParams.
bool SetParam(Params* params, std::string_view name, std::string_view value, std::string* error);

/// The value of one parameter as conf-file text (reals with 17 significant digits, so they
/// read back exactly). Throws ParamsError for an unknown name.
std::string GetParam(const Params& params, std::string_view name);

/// The parameters whose values differ between `a` and `b`, in ParamTable() order, each as
/// "name a-value / b-value" (GetParam's text); empty when they are equal.
std::vector<std::string> ParamDifferences(const Params& a, const Params& b);

/// Applies rcssserver conf-file text to *params. Accepted lines: blank, comments (`#` or
/// `//` to end of line), and `[server::|player::]name = value` or `name : value`; LF or CRLF
/// line ends, and a UTF-8 byte-order mark at the start is skipped. Throws
/// ParamsError "FILE:LINE: message" on a syntax error, an unknown name, a bad value or a value
/// outside its valid range; after the last line the result must pass ValidateParams (a pair
/// out of order names the line of the later of its two settings). On error *params is left
/// unchanged.
void ApplyConf(std::string_view text, std::string_view filename, Params* params);

/// The range as text: "[0, 1]", "(0, inf)", "[-1, inf)", "any finite value".
std::string FormatRange(const ParamRange& range);

/// Throws ParamsError (one line, no file) unless every parameter is finite and inside its valid
/// range (params_table.h) and every STORMER_PARAM_ORDER pair is in order: "name = value is
/// outside its valid range [lo, hi] (unit)" or "lower = a is greater than upper = b".
void ValidateParams(const Params& params);

/// The largest conf file read: a complete server.conf is about 10 KiB.
inline constexpr size_t kMaxConfBytes = size_t{1} << 20;

/// Reads a server.conf / player.conf file onto *params (see ApplyConf). A missing or
/// unreadable file, one that is not a regular file (a folder, a device such as /dev/zero) or is
/// larger than kMaxConfBytes throws ParamsError naming it.
void ApplyConfFile(const std::string& path, Params* params);

/// The conf file LoadPreset(name_or_path) reads: name_or_path itself when it is a path (it holds
/// a '/' or ends in ".conf"), else DataDir()/params/NAME.conf (which may not exist).
std::string PresetPath(const std::string& name_or_path);

/// The names of the shipped presets: the files DataDir()/params/*.conf, sorted ("paper", "v19").
std::vector<std::string> PresetNames();

/// Loads a preset by name from the data directory, or a conf file when `name_or_path`
/// contains a '/' or ends in ".conf". Unknown names throw ParamsError listing the presets.
Params LoadPreset(const std::string& name_or_path);

/// Every parameter as conf-file text, one `server::name = value` line each.
std::string ParamsToConf(const Params& params);

/// A stable 64-bit hash of every parameter: FNV-1a over "name=value\n" in ParamTable() order,
/// values as GetParam prints them (reals with 17 significant digits). Equal Params have equal
/// hashes on every platform. Stored in net files to tie a net to its physics.
uint64_t ParamsHash(const Params& params);

/// The data directory: $STORMER_DATA_DIR if set and non-empty, else the repository's data/
/// folder (fixed at build time).
std::string DataDir();

}  // namespace stormer::sim
