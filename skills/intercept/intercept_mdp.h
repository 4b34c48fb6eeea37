// The intercept-ball move as an MDP over libsim (METHODS.md §1.3): run to a rolling ball until
// it is safely kickable.
//
// Frame: the MDP world is libsim's global frame with the ball starting at the origin (the pitch
// centre) and rolling along +x; the learned skill shifts and rotates a real situation into it
// (the physics is invariant under rotation and translation, noise aside).
// Final definition (every number; defaults of InterceptMdpSettings):
// - Actions (77): a = 0..72 turns with moment -180 + 5 a degrees, the ends clipped to -179.99 /
//   +179.99 (so that both extremes are distinct commands under the server's clamp); a = 73..76
//   dashes of power 40, 60, 80, 100 along the body.
// - S+: player-ball distance <= player_size + ball_size + kickable_margin - 0.15 (0.935 m for
//   v19 type 0): kickable with a safety margin.
// - S-: the ball outside the pitch (|x| > 52.5 or |y| > 34 in the MDP frame; with the ball
//   starting at the centre and v_range 2.0 it rolls at most 2.0 / (1 - 0.94) = 33.3 m, so this
//   guard does not fire for sampled starts), or player-ball distance > 30 m.
// - Costs 0 / 1 / c_step = 0.01 (METHODS' option for intercepts longer than ~45 cycles: with
//   v_range 2.0 the far starts need up to ~50 cycles, which at 0.02 would hit the 0.9 target
//   cap; measured with RTDP, 6-20-1, lr 0.1, 200 trials per cycle, on held-out set 0: c_step
//   0.01 stays at 100 % with 17.9-18.0 mean cycles over cycles 10-15, 0.02 gives 17.2-18.3 and
//   drops to 95.7 % at cycle 20); t_max 100 cycles.
// - Features (6, y-mirrored when the body angle relative to the direction player->ball is
//   negative): distance player-ball (m, scale 0.1); |body angle relative to player->ball| (rad,
//   scale 0.5); the player's velocity (x, y) (m/cycle, scale 2) and the ball's velocity (x, y)
//   (m/cycle, scale 0.5), both in the frame whose x axis points from the ball to the player.
// - Start states (METHODS.md §1.3, [C:generate_training_patterns]): ball at the origin rolling
//   along +x with speed U[0, v_range], v_range = 2.0 m/cycle (see InterceptMdpSettings); player
//   at U[-10, 10]^2, pushed out radially to >= 1.2 m from the ball; body angle U[0, 180] deg
//   (the other half is the mirror image); velocity U[-0.4, 0.4]^2 clipped to length 0.4 and, if
//   faster than 0.16, turned to the body direction +- U[-2, 2] deg; with probability 0.1 the
//   player is moved (same direction) to 1.2 m from the ball (the "easy" near-goal states).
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

/// Settings of the intercept MDP (defaults: the final definition of the file comment).
struct InterceptMdpSettings {
  double success_margin = 0.15;     // S+: distance <= kickable area - this, m
  double lost_distance = 30.0;      // S-: distance above this, m
  double pitch_half_length = 52.5;  // S-: ball |x| above this (MDP frame), m
  double pitch_half_width = 34.0;   // S-: ball |y| above this (MDP frame), m
  double step_cost = 0.01;          // c_step
  int max_steps = 100;              // t_max, cycles
  // Start ball speed U[0, v_range], m/cycle. 2.0 covers every pass of the 1.0 and 2.0 kick
  // classes and any harder pass once it has rolled a few cycles (a 2.5 kick decays below 2.0
  // after 4 cycles, 8.6 m), i.e. the balls the tactics' receivers and chasers go for.
  double v_range = 2.0;
  double start_half_side = 10.0;    // player start position U[-this, this]^2, m
  double start_min_distance = 1.2;  // player pushed out to at least this distance, m
  double start_speed_max = 0.4;     // player velocity clipped to this length, m/cycle
  double start_align_speed = 0.16;  // faster start velocities are aligned with the body, m/cycle
  double start_align_deg = 2.0;     // ... within +- this, deg
  double easy_probability = 0.1;    // probability of the "easy" start at start_min_distance
  // Value bound (rl::ValueBoundMdp): J(s) <= c_step * (T - 1) with T the analytic intercept's
  // cycles from s (intercept_analytic.h; the transition into S+ costs 0); lookahead uses
  // min(net, bound). 1 when the estimate finds no intercept within bound_max_cycles.
  // Off by default, so that the learned skill is the nets' own. Measured on held-out set 1
  // (n = 1000, noise on; the analytic baseline: 100 %, 15.72 cycles): RTDP nets alone 100 %,
  // 18.69 cycles; bound + controller_shortcut with a constant (uninformative) net 100 %, 15.77;
  // RTDP nets trained and acting with bound + shortcut 100 %, 17.32 (where the nets are
  // optimistic they override the bound). Integer T without fractional_bound: 20.24 cycles on set
  // 0 (the ties between successors go to the lowest-index command, a wasted turn).
  bool analytic_bound = false;
  double bound_aim_fraction = 1.0;  // the estimate's aim tolerance fraction
  int bound_max_cycles = 100;       // the estimate's prediction horizon, cycles
  // With fractional_bound, T is continuous: clamp(player arrival time, n - 1, n) with n the
  // intercept cycle, so that commands that keep the same integer n but make less progress cost
  // more (integer T ties most of the 77 successors, and the lowest-index tie is a wasted turn).
  bool fractional_bound = true;
  // Shortcut (skills::ShortcutMdp): the analytic controller's command towards the analytic
  // intercept point (intercept_analytic.h), with the expected cost c_step + ValueBound of its
  // noise-free successor (0 / 1 if that is terminal); needs analytic_bound.
  bool controller_shortcut = false;
};

/// An intercept-MDP state: the ball and the player in the MDP frame.
struct InterceptState {
  sim::Ball ball;
  sim::Player player;
  int t = 0;  // cycles since the start
};

/// The 77 actions: 73 turns then 4 dashes.
inline constexpr int kInterceptNumTurns = 73;
inline constexpr int kInterceptNumActions = 77;

/// The command of action a (see the file comment).
sim::Command InterceptActionCommand(int action);

/// The intercept MDP (satisfies rl::Mdp and skills::MoveMdp).
class InterceptMdp {
 public:
  using State = InterceptState;

  /// `params` are the physics (its noise parameters drive Step); the MDP keeps a copy.
  InterceptMdp(const sim::Params& params, const InterceptMdpSettings& settings = {});

  /// A start state from the sampler of the file comment; a pure function of seed.
  State Reset(uint64_t seed) const;

  int NumActions() const { return kInterceptNumActions; }
  sim::Command ActionCommand(const State&, int action) const {
    return InterceptActionCommand(action);
  }

  /// The noise-free model M(s, a): libsim's Step with every noise source off.
  void Successor(const State& s, int action, State* out) const;
  /// Successor of actions first .. first + count - 1 at once (libsim's batched model).
  void Successors(const State& s, int first, int count, State* out) const;
  /// The real transition: libsim's Step with noise, the world RNG seeded from *rng*.
  void Step(const State& s, int action, rl::Rng* rng, State* out) const;
  /// One cycle under any command; noise on iff `noise`.
  void Apply(const State& s, const sim::Command& command, bool noise, uint64_t noise_seed,
             State* out) const;
  /// The cycle Apply steps, and the next state from the stepped world (skills::CycleMdp;
  /// Apply is ApplyMoveCycle of these two).
  MoveCycle Cycle(const State& s, const sim::Command& command) const;
  void Observe(const State& s, const sim::Command& command, const sim::WorldState& after,
               const sim::StepEvents& events, bool noise, State* out) const;

  /// S+ / S- from the geometry of s (see the file comment).
  rl::Terminal Classify(const State& s) const;
  double StepCost() const { return settings_.step_cost; }
  int MaxSteps() const { return settings_.max_steps; }
  int NumFeatures() const { return 6; }
  void Features(const State& s, double* out) const;
  std::vector<std::string> FeatureNames() const;
  /// dist 0.1, angle 0.5, player velocity 2, ball velocity 0.5 (METHODS.md §1.3).
  std::vector<double> InputScales() const;

  /// The analytic value bound (InterceptMdpSettings::analytic_bound); 1 when off or unknown.
  double ValueBound(const State& s) const;

  /// The analytic controller's command and its cost (see controller_shortcut); nullopt when
  /// off.
  std::optional<sim::Command> Shortcut(const State& s, double* cost) const;

  /// The S+ radius: kickable area minus the safety margin, m.
  double SuccessRadius(const sim::Player& player) const;

  /// The world of a state (one player, the ball, play_on), e.g. for logs.
  sim::WorldState ToWorld(const State& s) const;

  const sim::Params& params() const { return params_; }
  const InterceptMdpSettings& settings() const { return settings_; }

 private:
  sim::Params params_;
  InterceptMdpSettings settings_;
};

static_assert(rl::Mdp<InterceptMdp>);
static_assert(rl::BatchSuccessorMdp<InterceptMdp>);
static_assert(MoveMdp<InterceptMdp>);
static_assert(rl::ValueBoundMdp<InterceptMdp>);
static_assert(ShortcutMdp<InterceptMdp>);

}  // namespace stormer::skills
