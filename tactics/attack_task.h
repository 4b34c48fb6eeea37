// The attack task of the tactical level (METHODS.md §3.3, §3.4; PAPER.md §4): two attackers
// (left team, player indices 0 and 1) against one or two defenders (right team, indices 2, 3)
// near the right goal, no goalkeeper, the simulator noisy with its referee on.
//
// An episode ends when
//   - the ball crosses the right goal line between the posts: a goal, terminal cost 0;
//   - a defender has the ball within its kickable radius: the ball is lost, cost 1 (the paper's
//     defender "is directly moved to the attackers' goal, where it scores");
//   - the referee stops play for anything else (ball out of the pitch), or max_cycles elapse:
//     failure, cost 1.
// Every cycle until then costs step_cost (0.002: "up to 500 steps until the policy looks as bad as
// losing the ball").
//
// The defenders' fixed policy: every cycle each one computes the earliest point where it can
// reach the rolling ball (EarliestReach: the ball's noise-free roll against the defender's
// straight run at full dash) and goes there, turning first when the direction is more than
// turn_threshold_deg off its body.
//
// Calibration (issue: tactics). The start sampler and the defender policy below were tuned ONCE,
// with the greedy policy alone and before any learned policy was trained, so that greedy scores
// near the paper's 35 % (2v1) and 10 % (2v2) on evaluation set 1; the numbers are then frozen.
// See AttackSettings for every number and the README for the measurement.
#pragma once

#include <cstdint>
#include <string>

#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/world_state.h"

namespace stormer::tactics {

/// Player indices in an attack world.
inline constexpr int kNumAttackers = 2;
inline constexpr int kFirstDefender = 2;

/// Everything that defines the task. Defaults are the frozen, calibrated values.
struct AttackSettings {
  int num_defenders = 1;     // 1 (2v1) or 2 (2v2)
  double step_cost = 0.002;  // cost per cycle
  int max_cycles = 300;      // timeout (failure), cycles

  // Start states (METHODS.md §3.4). Attacker 1 has the ball in front of it.
  double a1_goal_dist_min = 20.0;  // A1's distance from the goal centre U[min, max], m
  double a1_goal_dist_max = 30.0;
  double a1_bearing_max_deg = 40.0;  // A1's bearing from the goal axis U[-this, this], deg
  double ball_offset = 0.6;          // ball this far in front of A1's body, m
  double body_spread_deg = 45.0;     // attackers' bodies face the goal +- this, deg
  double a2_dist_min = 5.0;          // A2 at U[min, max] m from A1, in the attacking half
  double a2_dist_max = 15.0;
  double def_fraction_min = 0.15;  // each defender at this fraction of the way ball -> goal centre
  double def_fraction_max = 0.5;
  double def_offset_max = 5.0;     // shifted perpendicular by U[-this, this], m
  double min_separation = 2.0;     // all players at least this far apart, m
  double def_ball_min_dist = 3.0;  // defenders at least this far from the ball, m

  // Defender policy.
  double defender_dash_power = 30.0;  // dash power of the run to the ball (calibrated)
  double turn_threshold_deg = 10.0;   // turn when the direction error exceeds this, deg
  int reach_horizon = 60;             // cycles the earliest-reach search looks ahead
};

/// "2v1" or "2v2".
std::string AttackTaskName(const AttackSettings& settings);
/// The settings' numbers, one `key=value` list (printed by the apps, stored in net files).
std::string DescribeAttackSettings(const AttackSettings& settings);
/// Throws std::invalid_argument naming the first bad field.
void ValidateAttackSettings(const AttackSettings& settings);

/// The right goal's centre (the attacked goal).
inline constexpr sim::Vec2 kAttackGoal{sim::kPitchHalfLength, 0.0};

/// A start state (METHODS.md §3.4) drawn from `draw_seed`; the world's own RNG (the simulator
/// noise) is seeded with `noise_seed`. Deterministic in both seeds. Throws
/// std::invalid_argument for invalid settings, and skills::StartStateError if
/// skills::kMaxStartDraws draws give no placement that passes the rejection tests.
sim::WorldState SampleAttackStart(const sim::Params& params, const AttackSettings& settings,
                                  uint64_t draw_seed, uint64_t noise_seed);

/// The earliest cycle t (0..horizon) at which player `player` running straight at full dash
/// (`dash_power`) could have the ball, rolling noise-free with ball_decay, within its kickable
/// radius, and the ball's position then (`point`). With no such t within the horizon: horizon+1
/// and the ball's position after `horizon` cycles.
struct Reach {
  int cycles = 0;
  sim::Vec2 point;
};
/// A turn costs one cycle when the ball's direction is more than `turn_threshold_deg` off the
/// body.
Reach EarliestReach(const sim::Params& params, const sim::WorldState& world, int player,
                    double dash_power, double turn_threshold_deg, int horizon);

/// The defender policy's command for player `defender`.
sim::Command DefenderCommand(const sim::Params& params, const AttackSettings& settings,
                             const sim::WorldState& world, int defender);

/// How an episode (or a cycle) ended.
enum class AttackOutcome : uint8_t {
  kRunning = 0,
  kGoal = 1,     // scored
  kLost = 2,     // a defender got the ball
  kOut = 3,      // play stopped otherwise (ball out of the pitch)
  kTimeout = 4,  // max_cycles elapsed
};
const char* AttackOutcomeName(AttackOutcome outcome);

/// The outcome after a step that produced `events` and left `world` at world.cycle cycles since
/// the start (which counted 0).
AttackOutcome ClassifyCycle(const sim::Params& params, const AttackSettings& settings,
                            const sim::WorldState& world, const sim::StepEvents& events);

/// The player who has the ball: the nearest live player within its kickable radius, or -1.
int BallHolder(const sim::Params& params, const sim::WorldState& world);

}  // namespace stormer::tactics
