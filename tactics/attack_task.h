// The attack task of the tactical level (METHODS.md §3.3, §3.4; PAPER.md §4): N attackers (left
// team, player indices 0..N-1) against M defenders (right team, indices N..N+M-1) near the right
// goal, no goalkeeper, the simulator noisy with its referee on. The tasks are a table
// (AttackTasks): 2v1 and 2v2 are the paper's; 3v2, 3v3 and 4v3 are the same task with more
// players (HFO's sizes), their start states extended as SampleAttackStart says.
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
// straight run at full power, the server's maxpower) and goes there, turning first when the
// direction is more than turn_threshold_deg off its body. No player of either side is slowed.
//
// Calibration (README "Calibration"). Only the start sampler is tuned, with the greedy baseline
// alone and before any learned policy is trained, on calibration set 2 (neither the benchmark
// set 1 nor the progress set 0), so that greedy scores within 5 points of the paper's 35 % (2v1)
// and 10 % (2v2) there; the numbers are frozen and pinned by
// tests/tactics/attack_calibration_test.cc. The second freeze moved the ball from 0.6 m (METHODS'
// figure) to 0.7 m in front of A1: 0.6 m is exactly what a full-power dash from rest covers, so
// a first-cycle dribble put A1's centre on the ball's, which the server separates at a random
// angle of its own (and with noise on, nearly so, pushing the ball aside); then the sampler was
// calibrated again.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/world_state.h"

namespace stormer::tactics {

/// The largest teams an attack world holds.
inline constexpr int kMaxAttackers = 4;
inline constexpr int kMaxDefenders = 4;

/// Everything that defines the task. Defaults are the frozen, calibrated values.
struct AttackSettings {
  int num_attackers = 2;     // N, 2..kMaxAttackers; players 0..N-1
  int num_defenders = 1;     // M, 1..kMaxDefenders; players N..N+M-1
  double step_cost = 0.002;  // cost per cycle
  int max_cycles = 300;      // timeout (failure), cycles

  // Start states (METHODS.md §3.4). Attacker 1 has the ball in front of it.
  double a1_goal_dist_min = 27.0;  // A1's distance from the goal centre U[min, max], m
  double a1_goal_dist_max = 37.0;
  double a1_bearing_max_deg = 40.0;  // A1's bearing from the goal axis U[-this, this], deg
  double ball_offset = 0.7;          // ball this far in front of A1's body, m (not 0.6: below)
  double body_spread_deg = 45.0;     // attackers' bodies face the goal +- this, deg
  double a2_dist_min = 5.0;          // A2 at U[min, max] m from A1, in the attacking half
  double a2_dist_max = 15.0;
  double def_fraction_min = 0.25;  // each defender at this fraction of the way ball -> goal centre
  double def_fraction_max = 0.6;
  double def_offset_max = 5.0;     // shifted perpendicular by U[-this, this], m
  double min_separation = 2.0;     // all players at least this far apart, m
  double def_ball_min_dist = 3.0;  // defenders at least this far from the ball, m

  // Defender policy (at full power, params.maxpower: no player is slowed).
  double turn_threshold_deg = 10.0;  // turn when the direction error exceeds this, deg
  int reach_horizon = 60;            // cycles the earliest-reach search looks ahead
};

/// An entry of the task table.
struct AttackTask {
  std::string name;  // "2v1", "3v2", ...
  int num_attackers = 2;
  int num_defenders = 1;
  double paper_learned_rate = -1.0;  // the paper's figures (2v1, 2v2 only; -1: none)
  double paper_greedy_rate = -1.0;
  /// The task's settings: the frozen defaults with this entry's team sizes.
  AttackSettings Settings() const;
};
/// The tasks: 2v1, 2v2 (the paper's), 3v2, 3v3, 4v3.
const std::vector<AttackTask>& AttackTasks();
/// The entry named `name`; throws std::invalid_argument "task 'x': one of 2v1, 2v2, ...".
const AttackTask& FindAttackTask(const std::string& name);
/// "2v1, 2v2, 3v2, 3v3, 4v3".
std::string AttackTaskNames();

/// "<N>v<M>".
std::string AttackTaskName(const AttackSettings& settings);
/// The settings' numbers, one `key=value` list (printed by the apps, stored in net files);
/// num_attackers is listed only when it is not 2, so that the 2v1 / 2v2 text is unchanged.
std::string DescribeAttackSettings(const AttackSettings& settings);
/// Throws std::invalid_argument naming the first bad field.
void ValidateAttackSettings(const AttackSettings& settings);

/// The right goal's centre (the attacked goal).
inline constexpr sim::Vec2 kAttackGoal{sim::kPitchHalfLength, 0.0};

/// A start state (METHODS.md §3.4) drawn from `draw_seed`; the world's own RNG (the simulator
/// noise) is seeded with `noise_seed`. In draw order: A1 and the ball; A2 at U[a2_dist] m from
/// A1 in a uniform direction, body towards the goal +- body_spread_deg; every further attacker
/// (3v2, ...) drawn exactly like A2 (and held to A2's rule: in the attacking half); then each
/// defender, the further ones exactly like D2; a placement that breaks a rule is drawn again
/// whole. With two attackers nothing is drawn between A2 and the defenders, so 2v1 / 2v2 draw
/// exactly what they drew before the extension. Deterministic in both seeds. Throws
/// std::invalid_argument for invalid settings, and skills::StartStateError if
/// skills::kMaxStartDraws draws give no placement that passes the rejection tests.
sim::WorldState SampleAttackStart(const sim::Params& params, const AttackSettings& settings,
                                  uint64_t draw_seed, uint64_t noise_seed);

/// A player of the earliest-reach model: it runs straight from `pos` (moving at `vel`) at a
/// constant dash acceleration; a turn first costs one cycle unless `facing` says its body needs
/// none.
struct Runner {
  sim::Vec2 pos, vel;
  double body = 0.0;      // rad
  bool facing = false;    // true: never turns (the body is taken to face the ball)
  double radius = 1.085;  // kickable radius, m
  double accel = 0.6;     // dash power * dash_power_rate * effort, m/cycle^2
  double speed_max = 1.05, decay = 0.4;
};
/// Player `player` of `world` running at `dash_power`.
Runner MakeRunner(const sim::Params& params, const sim::WorldState& world, int player,
                  double dash_power);
/// A player of the default type at full effort and full power (params.maxpower) at `pos`
/// moving at `vel`, taken to face the ball (estimates from an observation, which has no
/// defender body).
Runner DefaultRunner(const sim::Params& params, sim::Vec2 pos, sim::Vec2 vel);

/// The race of a runner to a ball rolling noise-free with ball_decay from `ball_pos` at
/// `ball_vel`, the runner starting `delay` cycles before the ball (a kick still being made).
struct Chase {
  int cycles = 0;      // the first t (0..horizon) at which the ball is within the runner's
                       // kickable radius, horizon + 1 if none
  sim::Vec2 point;     // the ball then (after `horizon` cycles if none)
  double slack = 0.0;  // the least over t = 0..min(cycles, horizon) of the ball's distance
                       // beyond the runner's reach, m (<= 0 iff reached)
};
Chase ChaseBall(const sim::Params& params, sim::Vec2 ball_pos, sim::Vec2 ball_vel,
                const Runner& runner, double turn_threshold_deg, int delay, int horizon);

/// The earliest cycle t (0..horizon) at which player `player` running straight at full dash
/// (`dash_power`) could have the ball, rolling noise-free with ball_decay, within its kickable
/// radius, and the ball's position then (`point`). With no such t within the horizon: horizon+1
/// and the ball's position after `horizon` cycles.
struct Reach {
  int cycles = 0;
  sim::Vec2 point;
};
/// A turn costs one cycle when the ball's direction is more than `turn_threshold_deg` off the
/// body (ChaseBall of MakeRunner, no delay).
Reach EarliestReach(const sim::Params& params, const sim::WorldState& world, int player,
                    double dash_power, double turn_threshold_deg, int horizon);

/// The defenders' policy. kChase is the task's (every defender runs to its earliest reach
/// point); the others are the robustness rows' defenders that no learner trained against: with
/// two or more defenders the one nearest the ball chases as in kChase and every other plays the
/// role below; a lone defender plays the role itself:
///   kGuard  stands on the segment goal centre - ball, 5 m from the goal centre (halfway when
///           the ball is nearer than 10 m): it guards the goal mouth;
///   kMark   stands 2 m from the attacker without the ball nearest the goal, on its side towards
///           the ball: it marks the receiver of a pass.
/// A defender in a role chases the ball instead whenever it can reach it before every attacker
/// (EarliestReach). It moves like the chaser: a turn when the target is more than
/// turn_threshold_deg off its body, else a dash at full power; within 0.5 m of its point it
/// turns to face the ball.
enum class DefenderStyle : uint8_t { kChase = 0, kGuard = 1, kMark = 2 };
/// "chase", "guard", "mark".
const char* DefenderStyleName(DefenderStyle style);
/// The style named `name`; throws std::invalid_argument "defenders 'x': one of chase, guard, mark".
DefenderStyle ParseDefenderStyle(const std::string& name);

/// The defender policy's command for player `defender`.
sim::Command DefenderCommand(const sim::Params& params, const AttackSettings& settings,
                             const sim::WorldState& world, int defender,
                             DefenderStyle style = DefenderStyle::kChase);

/// How an episode (or a cycle) ended.
enum class AttackOutcome : uint8_t {
  kRunning = 0,
  kGoal = 1,     // scored
  kLost = 2,     // a defender got the ball
  kOut = 3,      // play stopped otherwise: the ball out of the pitch, or the referee dropped it
                 // (stuck within ball_stuck_area for drop_ball_time cycles: it clears every
                 // player 9.15 m from the ball, a restart no policy sees coming)
  kTimeout = 4,  // max_cycles elapsed
};
const char* AttackOutcomeName(AttackOutcome outcome);

/// The outcome after a step that produced `events` and left `world` at world.cycle cycles since
/// the start (which counted 0).
AttackOutcome ClassifyCycle(const sim::Params& params, const AttackSettings& settings,
                            const sim::WorldState& world, const sim::StepEvents& events);

/// The player who has the ball: the nearest live player within its kickable radius, or -1.
int BallHolder(const sim::Params& params, const sim::WorldState& world);

/// True for the defenders (the right team).
inline bool IsDefender(const sim::WorldState& world, int player) {
  return world.players[player].side == sim::Side::kRight;
}
/// The defender nearest to `point` (-1 if there is none; ties: the lower index).
int NearestDefender(const sim::WorldState& world, sim::Vec2 point);

/// Attacker `self`'s teammates (the other attackers, players 0..num_attackers-1) nearest first
/// from it (ties: the lower index): the order of the teammates in its observation and of its
/// passes. Writes num_attackers - 1 indices to `out`.
void SortedTeammates(const sim::WorldState& world, int num_attackers, int self, int* out);

}  // namespace stormer::tactics
