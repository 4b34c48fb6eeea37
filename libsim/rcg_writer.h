// .rcg game logs: writes a simulated episode in the text format rcssserver 19 writes
// (ULG6 by default, ULG5 optional) so that rcssmonitor and soccerwindow2 replay it, and reads
// such a file back (../shared/RCG.md; rcssserver 19's serializermonitor: rint-quantised values
// printed in the C++ default stream format).
//
// File layout (RCG.md §1): the header line, `(server_param ...)`, `(player_param ...)`, N
// `(player_type ...)` lines, then per written cycle: pending `(msg ...)` lines, `(playmode ...)`
// on the first cycle and on change, `(team ...)` on the first cycle and on a score change, and
// exactly one `(show ...)` with the ball and all 22 player slots; at Close the result message
// and a final `(team ...)` line. LF line ends only, no blank line anywhere.
//
// The file is written atomically (libio/atomic_file.h): everything goes to a unique temporary file
// next to the target (`<path>.tmp.<pid>.<n>`, removed at a fatal signal), which Close() flushes,
// fsyncs and renames onto the path. A writer destroyed without Close() removes its temporary
// file and leaves the path untouched; a path that is not a regular file (a folder, a device) is
// refused and never replaced.
//
// Typical use:
//   RcgWriter log("game.rcg", params);
//   log.Write(state);                 // optional: the initial state
//   for (...) { Step(params, &state, commands); log.Write(state); }
//   log.Close();
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "libio/atomic_file.h"
#include "libio/files.h"
#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/play_mode.h"
#include "libsim/world_state.h"

namespace stormer::sim {

/// What the writer cannot take from Params or the world.
struct RcgSettings {
  int version = 6;  // 5 (ULG5) or 6 (ULG6, adds `(fp ..)` and change_focus)
  // Team names: one token of at most 31 chars without blanks, parentheses or quotes;
  // empty = an absent team, written `null` as the server does.
  std::string team_l = "stormer_l";
  std::string team_r = "stormer_r";
  // Start time in the result message, YYYYMMDDhhmm (12 digits); empty = the UTC time at
  // construction. Set it to make files byte-reproducible.
  std::string start_date;
};

/// `(server_param (name value)...)`: every server parameter of params_table.h, sorted by name
/// (byte order, as the server's map). Reals in C++ default stream format (%g, 6 significant
/// digits), ints in decimal, bools as 0/1, strings in double quotes, unescaped. Throws
/// std::invalid_argument if a string value contains a double quote or a line break (the line
/// could not be read back).
std::string RcgServerParamLine(const Params& params);

/// `(player_param (name value)...)`: every player parameter, sorted and printed as above.
std::string RcgPlayerParamLine(const Params& params);

/// `(player_type (id K)(player_speed_max V)...)` in the server's fixed field order (RCG.md §3).
/// The sensor fields PlayerType does not hold (unum_far_length 20, unum_too_far_length 40,
/// team_far_length, team_too_far_length, player_max_observation_length,
/// ball_max_observation_length and flag_max_observation_length 125.096, ball_vel_far_length 20,
/// ball_vel_too_far_length 40, flag_chg_far_length 20, flag_chg_too_far_length 40,
/// dist_noise_rate and focus_dist_noise_rate 0.0125, land_dist_noise_rate and
/// land_focus_dist_noise_rate 0.00125) are written with rcssserver 19's type-0 values.
std::string RcgPlayerTypeLine(int id, const PlayerType& type);

/// The `(show T ...)` line of a state (RCG.md §4, §6), without the line end: the ball, then the
/// 22 slots left 1..11, right 1..11. A live player (index < num_players) fills its (side, unum)
/// slot with TYPE = type_id, STATE = state_bits | kStand (| kGoalie for a goalie) in hex,
/// position and velocity rint-quantised to 1e-4, body (global, normalised) and neck (relative)
/// in degrees quantised to 1e-3, `(v h visible_angle)`, `(fp 0 0)` in v6, `(s stamina effort
/// recovery capacity)` unrounded and the command counts (12 in v6, 11 in v5). Empty slots are
/// written as the server writes unconnected players: type 0, state 0, at (-3U, -37) left or
/// (+3U, -37) right, zero motion and angles, `(s stamina_max 1 1 stamina_capacity)`, zero
/// counts. Throws std::invalid_argument for a unum outside 1..11, two live players in one slot,
/// a non-finite position, velocity, angle or stamina value, or a version other than 5 or 6.
std::string RcgShowLine(const Params& params, const WorldState& state, int version);

/// Writes one .rcg file atomically (see the file comment). Move-only.
///
/// Errors: invalid settings or arguments throw std::invalid_argument; any I/O failure throws
/// std::runtime_error naming the path (the writer is then failed: later calls throw again and the
/// temporary file is removed at destruction); calls after Close() throw std::logic_error.
class RcgWriter {
 public:
  /// Creates the temporary file next to `path` (nothing is written at `path` until Close).
  /// Refuses (std::runtime_error) a path in a missing folder or one that exists but is not a
  /// regular file.
  /// Copies params; the server_param line carries game_log_version = settings.version.
  /// Throws std::invalid_argument for a bad version, team name or start_date or Params that
  /// fail ValidateParams, and
  /// std::runtime_error (naming the path) if the temporary file cannot be created.
  RcgWriter(const std::string& path, const Params& params, const RcgSettings& settings = {});
  /// Without a successful Close(): closes and removes the temporary file; never throws.
  ~RcgWriter();

  RcgWriter(RcgWriter&& other) noexcept;
  RcgWriter& operator=(RcgWriter&& other) noexcept;
  RcgWriter(const RcgWriter&) = delete;
  RcgWriter& operator=(const RcgWriter&) = delete;

  /// Logs one simulated cycle: call once after each Step (and for the initial state if
  /// wanted). The first call also writes the header and parameter lines. Player types: ids
  /// 0..N-1 with N = max(player_types, 1 + the largest type_id in this first state); id K gets
  /// the type of the first live player with type_id K, or DefaultPlayerType(params) if none
  /// (so later substitutions to other types are not reflected). Every state is written, also
  /// before_kick_off ones (the server skips those: the caller decides). Throws
  /// std::invalid_argument (and writes nothing for this cycle) if state.time is smaller than
  /// the last time written or the state is malformed (see RcgShowLine).
  void Write(const WorldState& state);

  /// Logs `(msg T BOARD "TEXT")` (line breaks in the text become spaces). A message precedes
  /// the next cycle's lines, so call it before Write() of the cycle it belongs to; T must not be
  /// smaller than the last time written (std::invalid_argument). Board 1 is the message board
  /// (the decisions, the result), 2 the log board (annotations such as the defenders'
  /// earliest-reach points, which viewers that do not know them skip); any other board throws
  /// std::invalid_argument.
  void Message(int time, std::string_view text, int board = 1);

  /// Writes `(msg T 1 "(result YYYYMMDDhhmm L_sl-vs-R_sr)")` and the final `(team T ...)` line
  /// with the last written time and score (0 and 0-0 if no cycle was written; the file is then
  /// valid but viewers call it empty), flushes, fsyncs and renames the temporary file onto the
  /// path. On failure the temporary file is removed and std::runtime_error names the path.
  /// A second Close() does nothing.
  void Close();

  /// The final path and the temporary file written until Close().
  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return file_.temp_path(); }
  /// Number of show lines written so far.
  int shows_written() const { return shows_written_; }
  /// True after a successful Close().
  bool closed() const { return state_ == State::kClosed; }

 private:
  enum class State { kOpen, kClosed, kFailed, kMovedFrom };

  void CheckOpen() const;
  void EnsureHeader(const WorldState* first);
  void Append(std::string_view text);
  void Flush();
  [[noreturn]] void Fail(const io::FileError& error);

  std::string path_;
  io::AtomicFile file_;
  State state_ = State::kOpen;
  Params params_;
  RcgSettings settings_;
  std::string server_param_line_;
  std::string player_param_line_;

  bool header_written_ = false;
  std::string pending_messages_;  // msg lines received before the header was written
  std::string buffer_;            // unflushed output
  bool have_time_ = false;
  int last_time_ = 0;
  bool have_mode_ = false;
  PlayMode last_mode_ = PlayMode::kUnknown;
  bool have_score_ = false;
  int score_l_ = 0;
  int score_r_ = 0;
  int shows_written_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Reader. It parses exactly the subset RcgWriter produces (no arm points, `(f ..)` groups,
// penalty counts in team lines, draw records); anything else, a blank line, a CR or a missing
// final LF throws std::runtime_error "FILE:LINE: message". It is meant for tests and tools that
// check our own logs, not for arbitrary rcssserver logs.

/// One `(name value)` group of a parameter line; the value exactly as written (strings keep
/// their quotes).
struct RcgParam {
  std::string name;
  std::string value;
};

/// One player entry of a show.
struct RcgPlayerEntry {
  Side side = Side::kLeft;
  int unum = 0;
  int type = 0;
  uint32_t state = 0;
  Vec2 pos;                 // m
  Vec2 vel;                 // m/cycle
  double body = 0.0;        // deg, global
  double neck = 0.0;        // deg, relative to the body
  char view_quality = 'h';  // 'h' or 'l'
  double view_width = 0.0;  // deg
  bool has_focus = false;   // `(fp ..)` present (v6)
  double focus_dist = 0.0;  // m
  double focus_dir = 0.0;   // deg
  double stamina = 0.0;
  double effort = 0.0;
  double recovery = 0.0;
  double capacity = 0.0;
  std::vector<int> counts;  // 11 (v5) or 12 (v6)
};

/// One `(show ...)` line.
struct RcgShow {
  int line = 0;  // 1-based line number in the file
  int time = 0;
  Vec2 ball_pos;                        // m
  Vec2 ball_vel;                        // m/cycle
  std::vector<RcgPlayerEntry> players;  // in file order
};

/// One `(playmode T NAME)` line; show_index = index of the next show (shows.size() if none).
struct RcgPlayModeRecord {
  int line = 0;
  int time = 0;
  PlayMode mode = PlayMode::kUnknown;
  int show_index = 0;
};

/// One `(team T L R SL SR)` line.
struct RcgTeamRecord {
  int line = 0;
  int time = 0;
  std::string team_l;
  std::string team_r;
  int score_l = 0;
  int score_r = 0;
  int show_index = 0;
};

/// One `(msg T B "TEXT")` line.
struct RcgMessageRecord {
  int line = 0;
  int time = 0;
  int board = 0;
  std::string text;
  int show_index = 0;
};

/// A parsed log.
struct RcgLog {
  int version = 0;  // 5 or 6
  std::vector<RcgParam> server_params;
  std::vector<RcgParam> player_params;
  std::vector<std::vector<RcgParam>> player_types;  // each starts with (id K)
  std::vector<RcgShow> shows;
  std::vector<RcgPlayModeRecord> playmodes;
  std::vector<RcgTeamRecord> teams;
  std::vector<RcgMessageRecord> messages;
};

/// Parses the text of a log written by RcgWriter; `filename` names it in errors.
RcgLog ParseRcg(std::string_view text, std::string_view filename);

/// Reads and parses a log written by RcgWriter (see ParseRcg). A missing file throws
/// std::runtime_error naming it.
RcgLog ReadRcg(const std::string& path);

}  // namespace stormer::sim
