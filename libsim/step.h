// One simulation cycle: Step(params, state, commands) in rcssserver v19's order
// (PHYSICS.md §3): command intake (kick, turn, tackle, catch, move act at once; dash is stored),
// dashes at step start, per-object motion with noise and goal posts (§4), object collisions
// (§9), referees (§11), stamina (§8).
//
// Step allocates nothing and throws nothing. Commands beyond num_players are ignored; a player
// without a command (shorter span) does nothing.
#pragma once

#include <cstdint>
#include <span>

#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/world_state.h"

namespace stormer::sim {

/// Switches that are not server parameters (they do not change the Params hash).
struct StepOptions {
  bool noise = true;    // false: every noise source off (kick, turn, dash rotation, motion, wind)
  bool referee = true;  // false: no referee at all, as in rcssserver's coach mode w/o referee
};

/// What happened in a step (diagnostics for MDPs and tools).
struct StepEvents {
  // The ball's velocity right after this cycle's accelerations (kicks and tackles, their noise
  // included, after the accel and speed clamps), before motion noise and decay: the "departure
  // velocity" u a kick produced. Equal to the pre-step velocity when nothing accelerated it.
  Vec2 ball_vel_after_accel;
  bool ball_accelerated = false;  // some kick or tackle pushed the ball
  int kicks = 0;                  // effective kicks this cycle
  bool ball_collided = false;     // the ball touched a player (§9)
  bool post_collision = false;    // the ball hit a goal post
  bool goal_l = false;            // the left team scored this cycle
  bool goal_r = false;            // the right team scored this cycle
  bool ball_out = false;  // the ball left the pitch over a touch line or a goal line outside the
                          // goal (the referee's restart follows; a drop ball when nobody
                          // touched it, which leaves the mode play_on)
  bool mode_changed = false;
  // The referee dropped the ball (it stayed within ball_stuck_area for drop_ball_time cycles, a
  // restart was not taken in time, or it went out with no last toucher): placed, every player
  // cleared from it, play_on again in the same cycle (so mode_changed stays false).
  bool drop_ball = false;
  // Pairs whose centres coincided after motion and were separated at a random angle (§9): the
  // server draws that angle from its own generator, noise or not, so no other run can follow.
  int random_separations = 0;
};

/// Advances *state by one cycle. commands[i] is player i's command.
StepEvents Step(const Params& params, WorldState* state, std::span<const Command> commands,
                const StepOptions& options = {});

/// How well a player can kick the ball where it lies (PHYSICS.md §5.2-5.6), the numbers Step's
/// kick uses; exposed for skills that plan kicks.
struct KickModel {
  bool kickable = false;    // ball within player_size + ball_size + kickable_margin
  double dir_diff = 0.0;    // |direction of the ball relative to the body|, rad, in [0, pi]
  double dist_ball = 0.0;   // distance minus player_size and ball_size, m
  double rate = 0.0;        // 1 - 0.25 dir_diff/pi - 0.25 dist_ball/kickable_margin
  double pos_rate = 0.0;    // kick noise: 0.5 + 0.25 (dir_diff/pi + dist_ball/kickable_margin)
  double speed_rate = 0.0;  // kick noise: 0.5 + 0.5 |v_ball| / (ball_speed_max ball_decay)

  /// The acceleration (m/cycle^2) a kick of the (already clamped) power gives.
  double Accel(const PlayerType& type, double power) const {
    return power * type.kick_power_rate * rate;
  }
  /// The kick-noise radius max_rand for the (clamped) power and a kick_rand (may be negative
  /// for negative power, like the server's).
  double NoiseMax(double kick_rand, double power, double maxpower) const {
    return kick_rand * (power / maxpower) * (pos_rate + speed_rate);
  }
};

/// The kick model of `player` for `ball`.
KickModel KickModelOf(const Params& params, const Player& player, const Ball& ball);

/// True iff the ball is within player i's kickable area (PHYSICS.md §5.2).
bool Kickable(const Params& params, const WorldState& state, int player);

/// The acceleration a kick would give the ball before noise (PHYSICS.md §5.3-5.5), zero if not
/// kickable. Power and direction are clamped as by Step.
Vec2 KickAccel(const Params& params, const WorldState& state, int player, double power,
               double dir_deg);

}  // namespace stormer::sim
