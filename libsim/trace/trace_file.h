// Reading rcssserver ground-truth trace files (shared/traces/README.md, copied to
// data/traces/rcssserver-19/README.md) and turning an episode into a simulator start state.
//
// A traces file is JSON Lines: one episode per line, recorded from the real rcssserver 19.0.0
// (a trainer-set start state, the players' commands, and the fullstate the server printed after
// every cycle, with 6 significant digits). ReadTraceFile parses and validates the whole file up
// front, so a bad file fails with one message naming the file and line before anything is
// simulated. The builders below turn an episode into Params, a PlayerType and the exact start
// WorldState, following PHYSICS.md §16 (record timing, referee on/off, cumulative scores).
//
// Units as in the file: metres, metres/cycle, degrees (global frame, +y down, angles in
// (-180, 180]); stamina units.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "libsim/command.h"
#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/play_mode.h"
#include "libsim/world_state.h"

namespace stormer::sim::trace {

/// A traces file that cannot be used. what() is one line, "FILE:LINE: message" (or
/// "FILE: message" when no line applies, e.g. the file cannot be opened).
class TraceError : public std::runtime_error {
 public:
  /// Control characters in `what` (a line break in a string of the file) become \xHH, so that
  /// the message stays one line.
  explicit TraceError(const std::string& what);
};

/// The ball as recorded.
struct TraceBall {
  Vec2 pos;  // m
  Vec2 vel;  // m/cycle, after this cycle's decay
};

/// One player as recorded (initial state or a step's fullstate).
struct TracePlayer {
  Side side = Side::kLeft;
  int unum = 1;
  int type = 0;                   // heterogeneous type id (always 0 in these recordings)
  Vec2 pos;                       // m
  Vec2 vel;                       // m/cycle
  double body = 0.0;              // deg, global
  double neck = 0.0;              // deg, relative to the body
  double stamina = 8000.0;        // stamina units
  double effort = 1.0;            // 1
  double recovery = 1.0;          // 1
  double capacity = 130600.0;     // stamina units
  std::optional<uint32_t> state;  // .rcg state bits (steps only)
  std::string fs_flags;           // fullstate flags ("k" = kick this cycle), may be empty
};

/// One player's command text in a step.
struct TraceCommand {
  std::string player;    // the key as in the file, "l1", "r1"
  int player_index = 0;  // index into TraceEpisode::initial_players (= simulator index)
  std::string text;      // "(kick 100 0)"
  Command command;       // parsed with ParseCommand
};

/// One server cycle: the commands that act in it and the state it produced.
struct TraceStep {
  int t = 0;                          // record index, 1..N
  int server_time = 0;                // the server's game time in this record
  std::string pmode;                  // printed play-mode name ("play_on", "goal_l", ...)
  PlayMode mode = PlayMode::kPlayOn;  // pmode parsed
  // Commands sent after record t-1 was observed; they act in the step that produces this
  // record (README "Timing", PHYSICS.md §16 "Record timing").
  std::vector<TraceCommand> commands;
  TraceBall ball;
  std::vector<TracePlayer> players;  // in the file's order
  int score_l = 0;                   // cumulative over the recording run
  int score_r = 0;
};

/// A referee message the trainer heard, indexed by the record it belongs to.
struct RefereeMessage {
  int t = 0;
  int server_time = 0;
  std::string msg;  // "play_on", "goal_l_1", "kick_off_r", ...
};

/// One episode (one line of a traces file).
struct TraceEpisode {
  std::string file;  // where it was read from (for messages)
  int line = 0;      // 1-based line number in that file

  std::string name;         // "kick_pub_03"; the noisy file repeats a name per scenario
  std::string category;     // "single_kick", "noisy_kick", ...
  std::string split;        // "public", "noisy", ... (may be empty)
  std::string description;  // free text (may be empty)
  std::string run;          // recording run "A".."D" (may be empty)
  bool noise = false;       // recorded with the server's noise on
  int repeat = -1;          // noisy file: repeat index 0..199; -1 if absent

  // Server parameters as (name, conf-file text) in name order; applied by ParamsFor.
  std::vector<std::pair<std::string, std::string>> params;
  // Heterogeneous type 0 as (field name, value) in name order; applied by PlayerTypeFor.
  std::vector<std::pair<std::string, double>> player_type_0;

  int initial_server_time = 0;
  TraceBall initial_ball;
  std::vector<TracePlayer> initial_players;  // simulator players in this order

  std::vector<TraceStep> steps;  // steps[k] is record t = k + 1
  std::vector<RefereeMessage> referee;

  /// "FILE:LINE" of this episode, the prefix of every message about it.
  std::string Where() const { return file + ":" + std::to_string(line); }
};

/// Parses one episode from its JSON text (one line of a traces file). `file` and `line` go
/// into the episode and into error messages. Validates the structure, every field's type,
/// every command (ParseCommand), the command and record players against the initial players,
/// the parameters (ParamsFor) and player type (PlayerTypeFor). Throws TraceError
/// "FILE:LINE: message".
TraceEpisode ParseEpisode(const std::string& json_text, const std::string& file, int line);

/// The largest traces file read (the recorded ones are under 4 MiB).
inline constexpr size_t kMaxTraceFileBytes = size_t{1} << 30;

/// Reads a whole traces file: one episode per non-blank line (LF or CRLF; a UTF-8 byte-order
/// mark at the start is skipped). Throws TraceError naming the file (and line) if it cannot be
/// opened, is not a regular file or is larger than kMaxTraceFileBytes, a line is not a valid
/// episode, or it holds no episode at all.
std::vector<TraceEpisode> ReadTraceFile(const std::string& path);

/// The episode's parameters: v19 defaults, then every "params" entry applied with SetParam
/// (booleans may be given as 0/1). An unknown name, a bad value or Params that fail
/// ValidateParams (a value outside its valid range, a min above its max) throw TraceError
/// "FILE:LINE: ...".
Params ParamsFor(const TraceEpisode& episode);

/// Heterogeneous type 0 of the episode: DefaultPlayerType(params) overwritten by every
/// "player_type_0" entry. An unknown field or a type that fails ValidatePlayerType (a value
/// outside its row's valid range, player_type_0.player_size = 1e200) throws TraceError
/// "FILE:LINE: ...".
PlayerType PlayerTypeFor(const TraceEpisode& episode, const Params& params);

/// Whether rcssserver ran its referee: not in coach mode unless coach_w_referee.
bool RefereeOn(const Params& params);

/// The start score: the first record's (scores are cumulative over a run), minus the goal
/// when the first record is itself the goal cycle (pmode goal_l / goal_r).
std::pair<int, int> InitialScore(const TraceEpisode& episode);

/// The exact start state (record 0): the initial players in the listed order (type from
/// PlayerTypeFor, angles converted to radians), the ball, time = initial server_time, the
/// mode of the t=0 referee message (play_on if none), the start score, the touch referee's
/// previous ball position = the ball, RNG seeded with `seed`.
WorldState InitialState(const TraceEpisode& episode, const Params& params, uint64_t seed);

/// The simulator's command for every player in a step, indexed like the initial players
/// (players without a command get Command::None()).
std::vector<Command> CommandsFor(const TraceEpisode& episode, const TraceStep& step);

}  // namespace stormer::sim::trace
