// The complete, copyable world state: ball, players (with their type), clock, play mode,
// score, referee memory and the RNG (PHYSICS.md §3-§11, ARCHITECTURE.md "libsim").
//
// Copying a WorldState is the clone: two copies stepped with the same commands stay
// bit-identical, noise included, because the generator's state is part of the world.
// Angles are stored in radians (server convention); positions in metres, velocities in
// metres/cycle, in the global frame of geometry.h.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/play_mode.h"
#include "libsim/rng.h"

namespace stormer::sim {

/// Player state bits as the server writes them in .rcg logs (RCG.md §5).
enum PlayerStateBits : uint32_t {
  kStand = 0x1,
  kKick = 0x2,
  kKickFault = 0x4,
  kGoalie = 0x8,
  kCatch = 0x10,
  kCatchFault = 0x20,
  kBallToPlayer = 0x40,
  kPlayerToBall = 0x80,
  kBallCollide = 0x400,
  kPlayerCollide = 0x800,
  kTackle = 0x1000,
  kTackleFault = 0x2000,
  kPostCollide = 0x10000,
};

/// The ball.
struct Ball {
  Vec2 pos;    // m
  Vec2 vel;    // m/cycle, as observed after the last step's decay
  Vec2 accel;  // m/cycle^2, pending (kicks and tackles of the current cycle add up here)
};

/// Cumulative executed-command counts (the .rcg `(c ...)` group).
struct CommandCounts {
  int kick = 0, dash = 0, turn = 0, catch_ = 0, move = 0, turn_neck = 0, change_view = 0, say = 0,
      tackle = 0, pointto = 0, attentionto = 0, change_focus = 0;
};

/// One player.
struct Player {
  Side side = Side::kLeft;
  int unum = 1;  // uniform number 1..11
  bool goalie = false;
  int type_id = 0;  // heterogeneous type id (for logs)
  PlayerType type;  // the values the physics uses

  Vec2 pos;                   // m
  Vec2 vel;                   // m/cycle
  Vec2 accel;                 // m/cycle^2, pending
  double body = 0.0;          // committed body angle, rad
  double body_pending = 0.0;  // body angle after this cycle's turn, rad (committed in motion)
  double neck = 0.0;          // committed neck angle relative to body, rad
  double neck_pending = 0.0;

  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 130600.0;  // remaining recoverable stamina (negative = unlimited)

  int tackle_cycles_left = 0;    // body commands blocked while > 0
  int catch_ban_left = 0;        // cycles until the goalie may catch again
  int goalie_moves = 0;          // moves made while holding the ball
  uint32_t state_bits = kStand;  // .rcg state of the cycle just simulated
  CommandCounts counts;

  /// The unit vector of the committed body angle, (cos body, sin body), cached across cycles
  /// (the body rarely changes while running). Derived state: not compared or hashed.
  Vec2 BodyUnit() {
    if (!(body == body_unit_angle_)) {
      body_unit_ = {std::cos(body), std::sin(body)};
      body_unit_angle_ = body;
    }
    return body_unit_;
  }

 private:
  Vec2 body_unit_;
  double body_unit_angle_ = std::numeric_limits<double>::quiet_NaN();
};

/// Memory the referees keep between cycles (PHYSICS.md §11).
struct RefereeState {
  Vec2 prev_ball_pos;         // ball centre the touch referee analysed last cycle
  int after_goal_cycles = 0;  // after-goal pause counter
  int restart_cycles = 0;     // cycles spent in the current restart mode
  int last_toucher = -1;      // player index, -1 = none
  int holder = -1;            // goalie index holding the ball, -1 = none
  Vec2 stuck_ref;             // ball-stuck reference point
  int stuck_cycles = 0;
};

/// The world. Holds up to kMaxPlayers players; only the first num_players are live.
struct WorldState {
  static constexpr int kMaxPlayers = 22;

  Ball ball;
  std::array<Player, kMaxPlayers> players;
  int num_players = 0;

  int time = 0;   // server game time (cycle); stands still in stopped modes
  int cycle = 0;  // simulated steps so far (never stands still)
  PlayMode mode = PlayMode::kPlayOn;
  int score_l = 0;
  int score_r = 0;
  RefereeState referee;
  Vec2 wind;               // wind vector (PHYSICS.md §12), drawn by MakeWorld
  double wind_rand = 0.0;  // wind noise; below 1e-10 the wind is ignored entirely
  Rng rng;

  WorldState() = default;
  /// Copies only the live players (cheap clones for lookahead).
  WorldState(const WorldState& o) { *this = o; }
  WorldState& operator=(const WorldState& o);

  /// Appends a player of type 0 (defaults from params) and returns its index. Throws
  /// std::length_error beyond kMaxPlayers.
  int AddPlayer(const Params& params, Side side, int unum, Vec2 pos, double body_rad = 0.0);

  /// Bit-exact equality of everything that influences the future.
  bool operator==(const WorldState& o) const;
};

/// A fresh world in play_on with no players, ball at rest at the centre, RNG seeded and the
/// wind set up from the params (PHYSICS.md §12).
WorldState MakeWorld(const Params& params, uint64_t seed);

/// Sets a player's stamina model to the start-of-half values (stamina_max, recovery_init,
/// effort_max, stamina_capacity).
void ResetStamina(const Params& params, Player* player);

/// A stable 64-bit hash of the whole state (all live objects, clock, mode, score, referee
/// memory and RNG), for golden tests.
uint64_t StateHash(const WorldState& state);

}  // namespace stormer::sim
