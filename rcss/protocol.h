// The messages of rcssserver 19's player and trainer (offline coach) protocols, version 19: what
// the server sends, parsed into libsim's types with the exact conversions, and what a client
// sends, written from them. No sockets here (rcss/udp.h, rcss/client.h): these functions are the
// whole protocol knowledge, and tests check them on messages recorded from the real server
// (tests/rcss/fixtures/).
//
// What the server sends (one message per UDP datagram, NUL-terminated):
//   player:  (init l 1 before_kick_off) | (error
//   no_more_player_or_goalie_or_illegal_client_version)
//            (server_param (name value)...) (player_param ...) (player_type (id K)(name value)...)
//            per cycle: (sense_body T ...) (fullstate T ...) [(see T ...)] [(hear T ...)] (think)
//   trainer: (init ok) (ok eye on) (ok move) (ok change_mode) (ok recover) (error ...)
//            per cycle (eye on): (see_global T ...) (think)
// fullstate v19 (every double in C++ default stream format: 6 significant digits):
//   (fullstate T (pmode M) (vmode Q W) (count ...) (arm ...) (score L R) ((b) X Y VX VY)
//    ((p S U [g] TYPE) X Y VX VY BODY NECK [ARM_DIST ARM_DIR] (focus_point D A)
//     (stamina S E R C) [k|t|f] [y|r])...)
// see_global v19 (the trainer; angles printed as integers):
//   (see_global T ((g r) 52.5 0) ((g l) -52.5 0) ((b) X Y VX VY) ((p "TEAM" U [goalie]) X Y VX VY
//   BODY NECK [k|t|f])...)
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "libsim/command.h"
#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/play_mode.h"
#include "libsim/sexp.h"
#include "libsim/world_state.h"

namespace stormer::rcss {

/// What the server sent, or failed to send, that the protocol does not allow; what() is one
/// line naming the message (clipped).
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One message as the server sent it: the trailing NULs dropped, then exactly one list
/// (ProtocolError "'TEXT': why" otherwise). The tree views `text`, which must outlive it.
sim::Sexp ParseMessage(std::string_view text);

/// A message's text for an error line: at most 80 characters, control characters as \xHH.
std::string ClipMessage(std::string_view text);

/// A player's `(init SIDE UNUM MODE)`.
struct PlayerInit {
  sim::Side side = sim::Side::kLeft;
  int unum = 0;
  sim::PlayMode mode = sim::PlayMode::kBeforeKickOff;
};
/// Parses the reply to a player's init; `(error why)` becomes ProtocolError "the server refused
/// the player: why".
PlayerInit ParsePlayerInit(const sim::Sexp& message);

/// Applies `(server_param (name value)...)` or `(player_param ...)` to *params: each parameter
/// libsim knows is set from its text (booleans 0/1, strings quoted); the names libsim does not
/// know are returned (a newer server's), not an error. A value libsim refuses (outside its
/// valid range, not a number) is a ProtocolError naming it. Run sim::ValidateParams after both.
std::vector<std::string> ApplyParamMessage(const sim::Sexp& message, sim::Params* params);

/// `(player_type (id K)(player_speed_max V)...)`: the type (fields libsim does not model are
/// skipped) and its id. Missing fields keep DefaultPlayerType(params)'s values. The server
/// prints 6 significant digits, so only type 0 (the parameters' own values) is exact.
sim::PlayerType ParsePlayerType(const sim::Sexp& message, const sim::Params& params, int* id);

/// One player of a fullstate or see_global.
struct SeenPlayer {
  sim::Side side = sim::Side::kLeft;  // fullstate: its side; see_global: from the team name
  std::string team;                   // see_global only
  int unum = 0;
  bool goalie = false;
  int type = 0;  // fullstate only
  sim::Vec2 pos, vel;
  double body_deg = 0.0, neck_deg = 0.0;
  bool has_stamina = false;  // fullstate only
  double stamina = 0.0, effort = 0.0, recovery = 0.0, capacity = 0.0;
  char action = 0;  // 'k' kicked, 't' tackling, 'f' foul charged, 0 none
  char card = 0;    // 'y', 'r', 0
};

/// A fullstate (player) or see_global (trainer) message.
struct SeenWorld {
  int time = 0;
  sim::PlayMode mode = sim::PlayMode::kUnknown;  // fullstate only
  bool has_score = false;                        // fullstate only
  int score_l = 0, score_r = 0;
  sim::Vec2 ball_pos, ball_vel;
  std::vector<SeenPlayer> players;
};
/// Parses `(fullstate T ...)`.
SeenWorld ParseFullState(const sim::Sexp& message);
/// Parses `(see_global T ...)`; `team_l` names the left team (the others are right).
SeenWorld ParseSeeGlobal(const sim::Sexp& message, std::string_view team_l);

/// Updates *world from a seen world: the time, play mode and score where given, the ball, and
/// every live player of *world (matched by side and unum; each must be seen, else
/// ProtocolError): position, velocity, body and neck (degrees to radians, normalised), and with
/// a fullstate stamina, effort, recovery and capacity. Pending accelerations are cleared.
/// Players seen that *world does not hold are left out. Types are not changed.
void UpdateWorld(const SeenWorld& seen, sim::WorldState* world);

/// A number as the server's fullstate prints it, read back: C++ stream default format, 6
/// significant digits (12.3456789 -> 12.3457).
double ServerPrinted(double v);

/// The fullstate the server sends of `world` (its exact state), as ParseFullState would give it:
/// the time, play mode, score, the ball, and every live player (side, number, goalie, type id,
/// position, velocity, body and neck in degrees as the server's Rad2Deg has them (x 180/pi),
/// stamina, effort, recovery, capacity), every number ServerPrinted. The action and card flags
/// are not written. UpdateWorld(ServerFullState(w), &seen) is the world a client sees.
SeenWorld ServerFullState(const sim::WorldState& world);

/// The body angle (rad) the server holds after the trainer placed a player with
/// TrainerMovePlayer(..., Rad2Deg(body), ...): the degrees read back exactly, times the server's
/// Deg2Rad factor (pi/180), which may differ from `body` in the last bit. (The server bounds
/// the degrees to [minmoment, maxmoment] = [-180, 180], which a normalised angle is within.)
double TrainerPlacedBody(double body);

/// The trainer's commands. Every number is written with 17 significant digits, which the server
/// reads back exactly (sscanf %lf).
std::string TrainerInit();  // "(init (version 19))"
std::string TrainerMoveBall(sim::Vec2 pos, sim::Vec2 vel);
std::string TrainerMovePlayer(std::string_view team, int unum, sim::Vec2 pos, double body_deg,
                              sim::Vec2 vel);
std::string TrainerChangeMode(sim::PlayMode mode);
std::string TrainerChangePlayerType(std::string_view team, int unum, int type);

/// The player's commands: init (with `(goalie)` for a goalie), a command (sim::FormatCommand:
/// 17 significant digits; "" for none), done.
std::string PlayerInitCommand(std::string_view team, bool goalie);
std::string PlayerCommand(const sim::Command& command);
inline std::string Done() { return "(done)"; }

/// Writes a number with 17 significant digits (exact when read back).
std::string ExactNumber(double v);

}  // namespace stormer::rcss
