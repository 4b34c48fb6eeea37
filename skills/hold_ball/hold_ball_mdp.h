// The hold-ball move as an MDP over libsim (METHODS.md §1.7, [PROP]: only the Brainstormers'
// nets survive): keep the ball for 30 cycles against one opponent that runs to the ball.
//
// Final definition (defaults of HoldBallMdpSettings; v19 numbers in brackets):
// - World: the holder (player 0, left) at the origin and one opponent (player 1, right) driven
//   by the fixed chaser of skills/hold_ball/chaser.h (METHODS §3.3/§3.5: every cycle to the
//   earliest point where it can reach the rolling ball; turn if more than 10 deg off, else dash
//   100). The same chaser acts in the model and in the real step, so a model successor holds
//   the opponent's deterministic reaction; its noise (dash/turn/motion) only in the real step.
// - Commands: the kick's 536 grid commands (skills/kick: 100 directions x powers {20..100},
//   36 turns); with `dashes`, also dash 50 and dash 100 (actions 536, 537); with exact_actions
//   (default) 7 exact kicks computed from the state: stop the ball, and place it 0.6 / 0.85 m
//   from the holder's next position away from the opponent's next position, at 0 / +-40 deg.
// - S-: after a step, the ball within the opponent's kickable radius, or outside the holder's
//   [R_k = 1.085 m for both]. S+: t reaches t_max = 30 cycles without S-. Costs 0 / 1, c_step 0
//   (J = probability of losing the ball) or 0.002.
// - Start: ball at relative distance U[0.1, 0.9] of the holder's kickable ring at a uniform
//   angle, at rest; opponent U[2, 5] m from the holder at a uniform bearing, body uniform, at
//   rest, redrawn until the ball is farther than its kickable radius + 0.2 m; holder body
//   uniform, at rest.
// - Features (11, y-mirrored when the opponent's body-frame y < 0): ball position and velocity
//   in the holder's body frame (4), opponent position and velocity in that frame (4), the
//   remaining time (t_max - t) / t_max, and cos / sin of the opponent's body angle relative to
//   the holder's [PROP: METHODS lists 8 inputs; survival to t_max needs the time, and the
//   chaser's next command depends on its body angle]. Scales: ball position x1, ball velocity
//   x0.5, opponent position x0.2, opponent velocity x1, time x1, body cos / sin x1.
// - Failure risk (failure_risk): a non-terminal model successor carries P(S-) under the ball's
//   kick noise and motion noise (64-point quadrature of skills/common/noise_quadrature.h; the
//   ball's position offset k + m, and both players' motion noise), and a model successor that
//   survives to t_max costs that same P(S-) instead of 0 (TerminalCost).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "librl/mdp.h"
#include "librl/rng.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/world_state.h"
#include "skills/common/move_mdp.h"
#include "skills/common/move_world.h"
#include "skills/hold_ball/chaser.h"

namespace stormer::skills {

/// Settings of the hold-ball MDP (defaults: METHODS.md §1.7).
struct HoldBallMdpSettings {
  int max_steps = 30;  // t_max: cycles to survive
  // c_step: 0 makes J the probability of losing the ball. Measured with 0.002 (RTDP seed 1): the
  // progress-set rate fell from 91 % after the first cycle to 73-84 %; with 0 it rose to 95 %.
  double step_cost = 0.0;
  bool dashes = false;  // actions 536, 537: dash 50, dash 100
  // Exact placing kicks (after the grid and the dashes): stop the ball (departure velocity 0),
  // and place it at radius {0.6, 0.85} m from the holder's next position on the side away from
  // the opponent's next position, at angle offsets {0, +40, -40} deg (departure velocity = the
  // offset to that point, arriving next cycle). The grid's weakest kick (power 20) moves the ball
  // ~0.5 m per cycle: too coarse to keep it in place.
  bool exact_actions = true;
  double start_rel_dist_min = 0.1;  // start: relative ball distance in the holder's ring
  double start_rel_dist_max = 0.9;
  double start_opp_dist_min = 2.0;  // start: opponent distance from the holder, m
  double start_opp_dist_max = 5.0;
  double start_opp_clearance = 0.2;  // start: ball farther than the opponent's R_k + this, m
  bool failure_risk = true;          // price the ball's step noise in model successors
  bool player_noise_risk = true;     // the risk also prices both players' motion noise
  // 2 more features: cos, sin of the opponent's body angle relative to the holder's (what the
  // chaser's turn-or-dash choice depends on). Measured (RTDP seed 1, progress set, cycles 0-7):
  // 70-95 % with them against 83-88 % without.
  bool opponent_body = true;
  ChaserSettings chaser;  // the opponent's policy
};

/// A hold-ball state.
struct HoldBallState {
  sim::Ball ball;
  sim::Player player;    // the holder
  sim::Player opponent;  // the chaser
  int t = 0;             // cycles since the start
  rl::Terminal terminal = rl::Terminal::kNone;
  double failure_risk = 0.0;  // model successors (non-terminal or S+): P(noisy step ends in S-)
};

inline constexpr int kHoldBallGridActions = 536;
inline constexpr int kHoldBallExactActions = 7;

/// The hold-ball MDP.
class HoldBallMdp {
 public:
  using State = HoldBallState;

  HoldBallMdp(const sim::Params& params, const HoldBallMdpSettings& settings);

  /// A start state (the settings' start_* ranges; ball and opponent redrawn together until the
  /// ball is clear of the opponent's reach); a pure function of seed. Throws StartStateError
  /// (start_sampler.h) after kMaxStartDraws draws without one (e.g. a kickable_margin so large
  /// that the opponent always reaches the ball).
  State Reset(uint64_t seed) const;
  int NumActions() const {
    return kHoldBallGridActions + (settings_.dashes ? 2 : 0) +
           (settings_.exact_actions ? kHoldBallExactActions : 0);
  }
  /// The first exact action's index (stop); then the six placing kicks.
  int FirstExactAction() const { return kHoldBallGridActions + (settings_.dashes ? 2 : 0); }
  /// The continuous kick whose noise-free departure velocity is u (capped at maxpower in the
  /// same acceleration direction); a kick of power 0 if the ball is not kickable.
  sim::Command KickForDeparture(const State& s, sim::Vec2 u) const;
  sim::Command ActionCommand(const State& s, int action) const;
  void Successor(const State& s, int action, State* out) const;
  /// Successor of actions first .. first + count - 1 at once (libsim's batched model).
  void Successors(const State& s, int first, int count, State* out) const;
  void Step(const State& s, int action, rl::Rng* rng, State* out) const;
  /// One cycle: the holder executes `command`, the opponent its chaser command of s.
  void Apply(const State& s, const sim::Command& command, bool noise, uint64_t noise_seed,
             State* out) const;
  /// The cycle Apply steps, and the next state from the stepped world (skills::CycleMdp;
  /// Apply is ApplyMoveCycle of these two).
  MoveCycle Cycle(const State& s, const sim::Command& command) const;
  void Observe(const State& s, const sim::Command& command, const sim::WorldState& after,
               const sim::StepEvents& events, bool noise, State* out) const;

  rl::Terminal Classify(const State& s) const { return s.terminal; }
  /// Non-terminal model successors: P(the noisy step ends in S-).
  double FailureRisk(const State& s) const {
    return s.terminal == rl::Terminal::kNone ? s.failure_risk : 0.0;
  }
  /// 1 on S-; on S+ (t_max survived) 0 for a real transition, and for a model successor the
  /// probability that the step's noise loses the ball after all.
  double TerminalCost(const State& s) const {
    return s.terminal == rl::Terminal::kFailure ? 1.0 : s.failure_risk;
  }
  double StepCost() const { return settings_.step_cost; }
  int MaxSteps() const { return settings_.max_steps; }
  int NumFeatures() const { return settings_.opponent_body ? 11 : 9; }
  void Features(const State& s, double* out) const;
  std::vector<std::string> FeatureNames() const;
  std::vector<double> InputScales() const;

  /// Kickable radius of a player (player_size + ball_size + kickable_margin).
  double KickableRadius(const sim::Player& p) const;
  /// S- of a situation: ball outside the holder's kickable radius or inside the opponent's.
  bool Lost(sim::Vec2 ball, const sim::Player& player, const sim::Player& opponent) const;

  sim::WorldState ToWorld(const State& s) const;
  const sim::Params& params() const { return params_; }
  const HoldBallMdpSettings& settings() const { return settings_; }

 private:
  void PriceNoise(const State& s, const sim::KickModel& kick, const sim::Command& c,
                  State* next) const;
  // The rest of a transition once out->ball, out->player and out->opponent hold the step's
  // result: terminal tests and the noise price. `kick` is the kick model of s.
  void Finish(const State& s, const sim::KickModel& kick, const sim::Command& command, bool noise,
              State* out) const;

  sim::Params params_;
  HoldBallMdpSettings settings_;
};

static_assert(MoveMdp<HoldBallMdp>);
static_assert(rl::BatchSuccessorMdp<HoldBallMdp>);
static_assert(rl::FailureRiskMdp<HoldBallMdp>);
static_assert(rl::TerminalCostMdp<HoldBallMdp>);

}  // namespace stormer::skills
