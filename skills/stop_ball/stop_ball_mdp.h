// The stop-ball move as an MDP over libsim (METHODS.md §1.6, [PROP]: only the Brainstormers'
// nets survive): a fast ball arrives inside the kickable area; end with a slow ball that is still
// comfortably kickable.
//
// Final definition (defaults of StopBallMdpSettings; v19 preset numbers in brackets):
// - Frame: the player at the origin at rest, any body angle (the features are body-relative).
// - Commands: the kick's 536 grid commands (skills/kick: 100 directions -180 + 3.6 i x powers
//   {20, 40, 60, 80, 100}, then 36 turns -180 + 10 k), plus two exact kicks computed from the
//   state (exact_actions): 536 "stop", the continuous kick whose departure velocity is 0, and
//   537 "settle", the kick whose departure velocity rolls the ball towards 0.1 m inside the S+
//   disc at <= 0.7 x max_residual_speed (0 when it is already there); both capped at maxpower in
//   the same direction of acceleration (a partial stop when the ball is too fast for one kick).
// - S+: after a step, ball distance to the player <= R_k - 0.15 [0.935 m] and ball speed (the
//   observed velocity, after decay and noise) <= 0.1 m/cycle (task "stop-ball", the benchmark's;
//   max_residual_speed = 0.5 is task "stop-ball-0.5"). R_k = player_size + ball_size +
//   kickable_margin [1.085 m].
// - S-: ball distance > R_k (the ball left the kickable area). Costs 0 / 1 / 0.002; t_max 10.
// - Start: ball at relative distance (d - player_size - ball_size)/kickable_margin U[0.7, 1.0]
//   at a uniform angle around the player, speed U[1.0, 2.7] (clipped to ball_speed_max), moving
//   towards the player with its line passing within R_k - 0.15 of the player's centre (heading
//   uniform within +-asin((R_k - 0.15)/d) of the direction to the player), so it crosses the
//   area; player at rest, body angle uniform.
// - Features (6, y-mirrored when the ball's body-frame y < 0): ball position (x, y) and ball
//   velocity (x, y) in the body frame, own velocity (x, y) in the body frame. Input scales:
//   position x1 (m), ball velocity x0.5 (m/cycle, up to 3), own velocity x2 (METHODS style).
// - Noise pricing (price_noise, PHYSICS.md §4.3, §5.6): a model successor in S+ costs
//   P(S-) + miss_cost * P(neither), and a non-terminal one carries FailureRisk = P(S-), both by a
//   64-point quadrature over the kick noise and the ball's motion noise of the step (the noisy
//   step offsets the ball's position by k + m and its velocity by ball_decay (k + m)).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "librl/mdp.h"
#include "librl/rng.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/common/move_mdp.h"
#include "skills/common/move_world.h"

namespace stormer::skills {

/// Settings of the stop-ball MDP (defaults: METHODS.md §1.6).
struct StopBallMdpSettings {
  double max_residual_speed = 0.1;  // S+: observed ball speed <= this, m/cycle (0.5: variant)
  double safety_margin = 0.15;      // S+: ball within R_k - this of the player, m
  double step_cost = 0.002;         // cost of a non-terminal transition
  int max_steps = 10;               // t_max, cycles
  double start_rel_dist_min = 0.7;  // start: relative ball distance range
  double start_rel_dist_max = 1.0;
  double start_speed_min = 1.0;  // start: ball speed range, m/cycle (clipped to ball_speed_max)
  double start_speed_max = 2.7;
  // Measured on the benchmark set (RTDP, 20 hidden, lr 0.3, 10 cycles of 500 trials, seed 1):
  // - exact_actions: 99.4 % with, 99.5 % without (no measurable gain; kept: the shortcut and
  //   the skill use them, and they settle a ball resting outside the S+ disc in one kick);
  // - settle_speed 1.0 (settle at the full S+ speed) left balls parked outside the S+ disc until
  //   the timeout (3 timeouts); 0.7 removed them;
  // - with settle_speed 1.0 still: price_noise off 97.2 % (28 balls lost, all on the first or
  //   second kick) against 99.3 % on; miss_cost 0.3: 98.7 % (10 timeouts) against 99.3 % with 1.
  bool exact_actions = true;  // actions 536 (exact stop) and 537 (exact settle)
  double settle_depth = 0.1;  // settle: the ball ends this far inside the S+ disc, m
  double settle_speed = 0.7;  // settle: departure speed at most this x max_residual_speed
  bool price_noise = true;    // TerminalCost / FailureRisk of model successors under noise
  double miss_cost = 1.0;     // pricing: cost of a noisy miss of S+ that does not fail
};

/// "stop-ball" for max_residual_speed 0.1, else "stop-ball-<speed>" (e.g. "stop-ball-0.5").
std::string StopBallTaskName(const StopBallMdpSettings& settings);

/// A stop-ball state (player at rest near the origin, any body angle).
struct StopBallState {
  sim::Ball ball;
  sim::Player player;
  int t = 0;                                    // cycles since the start
  rl::Terminal terminal = rl::Terminal::kNone;  // S+ / S- decided by the transition into it
  double success_cost = 0.0;  // model successors in S+: expected cost under the step's noise
  double failure_risk = 0.0;  // model successors not terminal: P(the noisy step ends in S-)
};

/// Action indices: 0..535 the kick's grid, 536 exact stop, 537 exact settle.
inline constexpr int kStopBallGridActions = 536;
inline constexpr int kStopBallStopAction = 536;
inline constexpr int kStopBallSettleAction = 537;

/// The stop-ball MDP (satisfies skills::MoveMdp, rl::TerminalCostMdp, rl::FailureRiskMdp,
/// skills::ShortcutMdp).
class StopBallMdp {
 public:
  using State = StopBallState;

  StopBallMdp(const sim::Params& params, const StopBallMdpSettings& settings);

  /// A start state (see the file comment); a pure function of the seed.
  State Reset(uint64_t seed) const;

  int NumActions() const {
    return settings_.exact_actions ? kStopBallGridActions + 2 : kStopBallGridActions;
  }
  sim::Command ActionCommand(const State& s, int action) const;

  /// The kick whose noise-free departure velocity is `u` (relative to the world frame), capped
  /// at maxpower in the same direction; nullopt if the ball is not kickable.
  std::optional<sim::Command> KickForDeparture(const State& s, sim::Vec2 u) const;
  /// The departure velocity the settle action aims at.
  sim::Vec2 SettleVelocity(const State& s) const;

  void Successor(const State& s, int action, State* out) const;
  /// Successor of actions first .. first + count - 1 at once (libsim's batched model).
  void Successors(const State& s, int first, int count, State* out) const;
  void Step(const State& s, int action, rl::Rng* rng, State* out) const;
  void Apply(const State& s, const sim::Command& command, bool noise, uint64_t noise_seed,
             State* out) const;
  /// The cycle Apply steps, and the next state from the stepped world (skills::CycleMdp;
  /// Apply is ApplyMoveCycle of these two).
  MoveCycle Cycle(const State& s, const sim::Command& command) const;
  void Observe(const State& s, const sim::Command& command, const sim::WorldState& after,
               const sim::StepEvents& events, bool noise, State* out) const;

  rl::Terminal Classify(const State& s) const { return s.terminal; }
  double TerminalCost(const State& s) const {
    return s.terminal == rl::Terminal::kFailure ? 1.0 : s.success_cost;
  }
  double FailureRisk(const State& s) const { return s.failure_risk; }
  double StepCost() const { return settings_.step_cost; }
  int MaxSteps() const { return settings_.max_steps; }
  int NumFeatures() const { return 6; }
  void Features(const State& s, double* out) const;
  std::vector<std::string> FeatureNames() const;
  std::vector<double> InputScales() const;

  /// The exact stop or settle kick whose model successor is S+ at the lower expected cost
  /// (skills::ShortcutMdp); nullopt if neither reaches S+ in the model.
  std::optional<sim::Command> Shortcut(const State& s, double* cost) const;
  /// The same from the model successors of every action of s (skills::SuccessorShortcutMdp):
  /// the stop and settle kicks are actions 536 and 537.
  std::optional<sim::Command> Shortcut(const State& s, const State* successors, double* cost) const;

  double KickableRadius(const State& s) const;
  double SuccessRadius(const State& s) const { return KickableRadius(s) - settings_.safety_margin; }

  /// The world of a state (one player, the ball, play_on), e.g. for logs.
  sim::WorldState ToWorld(const State& s) const;

  const sim::Params& params() const { return params_; }
  const StopBallMdpSettings& settings() const { return settings_; }

 private:
  void Transition(const State& s, const sim::Command& c, bool noise, uint64_t seed,
                  State* out) const;
  // The rest of a transition once out->ball and out->player hold the step's result.
  void Finish(const State& s, const sim::Command& c, bool noise, State* out) const;
  // Noise pricing of the model successor `next` reached by `c` from `s`.
  void PriceNoise(const State& s, const sim::Command& c, State* next) const;

  sim::Params params_;
  StopBallMdpSettings settings_;
};

static_assert(MoveMdp<StopBallMdp>);
static_assert(rl::BatchSuccessorMdp<StopBallMdp>);
static_assert(rl::TerminalCostMdp<StopBallMdp>);
static_assert(rl::FailureRiskMdp<StopBallMdp>);
static_assert(ShortcutMdp<StopBallMdp>);
static_assert(SuccessorShortcutMdp<StopBallMdp>);

}  // namespace stormer::skills
