// The kick move as an MDP over libsim (METHODS.md §1.2; the paper's "learning to kick").
//
// Goal: the ball leaves the player with a target speed v* in a target direction. Without loss
// of generality the MDP works in the target frame: the target direction is +x (the physics is
// invariant under rotation; the learned skill rotates a real situation into this frame).
// Actions: 500 kicks (100 directions x 5 powers) and 36 turns. S+: a kick produced a departure
// velocity u (ball velocity plus the kick's acceleration, kick noise included, after the accel
// and speed clamps, before the cycle's motion noise) with ||u| - v*| <= 0.1, angle(u) within 5
// degrees of the target, and a straight path that stays clear of the player for 3 cycles.
// S-: otherwise, the ball's relative distance (d - player_size - ball_size)/kickable_margin
// leaves [0.1, 1.0] (lost, or about to hit the body). Costs 0 / 1 / 0.002, t_max 20.
// Features: K5 (one net per speed class) or K4 (one net per 20-degree sector of the target
// direction relative to the body, 4 inputs in the body frame); both use y-mirroring.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "librl/mdp.h"
#include "librl/rng.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/world_state.h"
#include "skills/common/move_mdp.h"
#include "skills/common/move_world.h"

namespace stormer::skills {

/// The learned speed classes: the paper's three (1.0, 2.0, 2.5) and 3.0 for v19's
/// ball_speed_max. Each class net is trained with v* = the class maximum.
inline constexpr double kKickSpeedClasses[] = {1.0, 2.0, 2.5, 3.0};
inline constexpr int kNumKickSpeedClasses = 4;

/// The index of the smallest class whose maximum is >= speed (the last class above that).
int KickSpeedClass(double speed);

/// "kick-1.0", "kick-2.0", ... (task names of benchmark rows and net files).
std::string KickTaskName(int speed_class);

/// State encodings for the value nets (METHODS.md §1.2).
enum class KickEncoding : uint8_t {
  kK5 = 5,  // ball pos and vel in the target frame, |phi| (body vs target + 180): 5 inputs
  kK4 = 4,  // ball pos and vel in the body frame, one net per 20-degree target sector
};

/// Settings of the kick MDP (defaults: METHODS.md §1.2).
struct KickMdpSettings {
  double target_speed = 2.5;         // v*, m/cycle
  double speed_tolerance = 0.1;      // S+: ||u| - v*| <= this, m/cycle
  double angle_tolerance_deg = 5.0;  // S+: |angle(u)| <= this, deg
  int clear_cycles = 3;              // S+: cycles of straight ball path checked
  double clear_margin = 0.05;        // S+: path farther than player_size + ball_size + this, m
  double lost_rel_dist = 1.0;        // S-: relative ball distance above this
  double body_rel_dist = 0.1;        // S-: relative ball distance below this
  double step_cost = 0.002;          // cost of a non-terminal transition
  int max_steps = 20;                // t_max, cycles
  double start_ball_speed = 0.6;     // start: relative ball velocity uniform in this disc, m/cycle
  KickEncoding encoding = KickEncoding::kK5;
  // Adds action 536, the exact final kick: the continuous (power, direction) that turns the
  // ball's velocity into the target velocity (power capped at maxpower). The 536 grid commands
  // cannot hit the +-0.1 speed window reliably; this action lets the learner plan for a final
  // kick it can aim exactly, as the Brainstormers' "quick win" did at run time.
  bool exact_final_kick = true;
  // Value bound (rl::ValueBoundMdp): a state from which the exact final kick succeeds in the
  // model is worth at most 1 - P(S+ under kick noise); lookahead uses min(net, bound). Used only
  // when kicks are noise-free (kick_rand 0, the paper-era server): with v19 kick noise the
  // precise model promise of a perfect kick one cycle later invites an optimistic delay trap
  // (measured on the 2.5 class: 64% with the bound against 88% without).
  bool exact_kick_bound = true;
  // Model successors carry the probability that the noise of the step (kick noise, the ball's
  // motion noise) ends the episode in S- (rl::FailureRiskMdp): without it the greedy policy
  // parks the ball at the edge of the ring, where the noisy step loses it (measured on the v19
  // 2.5 class: 137 of 147 failures were the ball pushed within 0.1 of the body).
  bool failure_risk = true;
  bool bound_with_kick_noise = false;  // also with kick noise (off: see above)
  double bound_power_fraction = 0.85;  // bound only if the exact kick needs <= this x maxpower
  double bound_max_rel_dist = 0.9;     // ... and the ball's relative distance is <= this
};

/// A kick-MDP state: the ball and the kicking player in the target frame (target = +x), plus
/// what the transition into it decided.
struct KickState {
  sim::Ball ball;
  sim::Player player;
  int t = 0;                                    // cycles since the start
  rl::Terminal terminal = rl::Terminal::kNone;  // S+ / S- decided by the transition
  sim::Vec2 u;                                  // departure velocity of the last kick
  bool kicked = false;                          // the last transition was an effective kick
  bool success_observed = false;  // S+ also holds for the observed velocity / ball_decay
  double success_cost = 0.0;      // model successors in S+: 1 - P(S+ under kick noise)
  double kick_noise = 0.0;        // max kick-noise radius of the transition into this state
  double failure_risk = 0.0;      // model successors: P(the noisy transition ends in S-)
};

/// The 536 grid actions: a = 0..499 kicks (direction index a / 5, power index a % 5), 500..535
/// turns; with KickMdpSettings::exact_final_kick, action 536 is the exact final kick.
inline constexpr int kKickNumActions = 536;
inline constexpr int kKickNumKicks = 500;
inline constexpr int kKickExactAction = 536;

/// The command of action a: kick directions -180 + 3.6 i (i = 0..99) relative to the body,
/// powers 20, 40, 60, 80, 100; turn moments -180 + 10 k (k = 0..35).
sim::Command KickActionCommand(int action);

/// The kick MDP (satisfies rl::Mdp; a MultiNetMdp with the K4 encoding).
class KickMdp {
 public:
  using State = KickState;

  /// `params` are the physics (its noise parameters drive Step); the MDP keeps a copy.
  KickMdp(const sim::Params& params, const KickMdpSettings& settings);

  /// A start state from the METHODS.md §1.2 sampler: ball uniform in the kickable ring
  /// (relative distance U[0.1, 1.0], uniform angle), relative velocity uniform in a disc of
  /// radius start_ball_speed (redrawn until the ball is still in the ring next cycle), player at
  /// rest at the origin, body angle relative to the target uniform. Throws StartStateError
  /// (start_sampler.h) if kMaxStartDraws velocities leave the ring (a kickable_margin too thin
  /// for start_ball_speed).
  State Reset(uint64_t seed) const;

  int NumActions() const {
    return settings_.exact_final_kick ? kKickNumActions + 1 : kKickNumActions;
  }

  /// The command of action a in state s (the grid's, or the exact final kick).
  sim::Command ActionCommand(const State& s, int action) const;

  /// The exact final kick from s: the kick whose noise-free departure velocity is the target
  /// velocity, and the power it needs (may exceed maxpower; the command is capped). nullopt if
  /// the ball is not kickable or the needed acceleration exceeds ball_accel_max.
  std::optional<std::pair<sim::Command, double>> ExactFinalKick(const State& s) const;

  /// The noise-free model M(s, a): libsim's Step with every noise source off.
  void Successor(const State& s, int action, State* out) const;
  /// Successor of actions first .. first + count - 1 at once (libsim's batched model).
  void Successors(const State& s, int first, int count, State* out) const;

  /// The real transition: libsim's Step with noise, the world RNG seeded from *rng*.
  void Step(const State& s, int action, rl::Rng* rng, State* out) const;

  /// Applies a command (any kick/turn, not only the grid's) from s; noise on iff `noise`.
  void Apply(const State& s, const sim::Command& command, bool noise, uint64_t noise_seed,
             State* out) const;
  /// The cycle Apply steps, and the next state from the stepped world (skills::CycleMdp;
  /// Apply is ApplyMoveCycle of these two).
  MoveCycle Cycle(const State& s, const sim::Command& command) const;
  void Observe(const State& s, const sim::Command& command, const sim::WorldState& after,
               const sim::StepEvents& events, bool noise, State* out) const;

  rl::Terminal Classify(const State& s) const { return s.terminal; }
  /// The expected cost of entering terminal s: 1 on S-; on S+ 0 for a real transition and, for
  /// a model successor, the probability that the kick's noise would have missed S+.
  double TerminalCost(const State& s) const {
    return s.terminal == rl::Terminal::kFailure ? 1.0 : s.success_cost;
  }
  /// For a non-terminal model successor: the probability that the real transition ends in S-
  /// (the kick noise and the ball's motion noise push the ball out of the kickable ring, or
  /// too close to the body); see KickFailureRisk.
  double FailureRisk(const State& s) const { return s.failure_risk; }
  /// An upper bound on J(s) (see KickMdpSettings::exact_kick_bound); 1 when none is known.
  double ValueBound(const State& s) const;
  double StepCost() const { return settings_.step_cost; }
  int MaxSteps() const { return settings_.max_steps; }
  int NumFeatures() const { return settings_.encoding == KickEncoding::kK5 ? 5 : 4; }
  void Features(const State& s, double* out) const;
  int NumNets() const { return settings_.encoding == KickEncoding::kK5 ? 1 : kK4Sectors; }
  int NetIndex(const State& s) const;

  /// The names of the features, in order (stored in net files).
  std::vector<std::string> FeatureNames() const;
  /// Input scale factors (n++ input_scale, METHODS.md 2.1): positions x1 (m), velocities x0.5
  /// (m/cycle; a kickable ball moves at most ~3 m/cycle), the K5 angle |phi| x 1/pi (rad ->
  /// [0, 1]), so every input is roughly within [-1.1, 1.1].
  std::vector<double> InputScales() const;

  /// The Brainstormers' quick win (skills::ShortcutMdp): the exact final kick if it is
  /// executable (power <= maxpower) and the model classifies its successor as S+; *cost* gets
  /// its expected cost 1 - P(S+ under kick noise).
  std::optional<sim::Command> Shortcut(const State& s, double* cost) const;
  /// The same from the model successors of every action of s (skills::SuccessorShortcutMdp):
  /// with exact_final_kick, the successor of action 536 is the quick win's.
  std::optional<sim::Command> Shortcut(const State& s, const State* successors, double* cost) const;

  /// Relative ball distance (d - player_size - ball_size) / kickable_margin.
  double RelativeDistance(const State& s) const;

  /// The S+ test for a departure velocity u from the pre-kick state s (speed, angle and the
  /// clear path). Exposed for the baseline and tests.
  bool IsSuccess(const State& s, sim::Vec2 u) const;

  /// The probability that `kick` from s yields S+ under the kick noise (PHYSICS.md §5.6), by a
  /// fixed midpoint quadrature over the noise radius (uniform) and angle (`radii` x 16 points;
  /// exact accel and speed clamps; the whole S+ test, clear path included, at every point).
  /// 1 without kick noise.
  double KickSuccessProbability(const State& s, const sim::Command& kick, int radii = 8) const;

  /// The maximum kick-noise radius max_rand of `command` from s (PHYSICS.md §5.6); 0 for
  /// anything but an effective kick.
  double KickNoiseRadius(const State& s, const sim::Command& command) const;
  /// The same with the kick model of s already computed (sim::KickModelOf).
  double KickNoiseRadius(const State& s, const sim::KickModel& kick,
                         const sim::Command& command) const;

  /// The world of a state (one player, the ball, play_on), e.g. for logs.
  sim::WorldState ToWorld(const State& s) const;

  const sim::Params& params() const { return params_; }
  const KickMdpSettings& settings() const { return settings_; }
  /// Sets v* (the kick skill serves any requested speed with its class's MDP object).
  void set_target_speed(double speed) {
    settings_.target_speed = speed;
    SetSpeedWindow();
  }

  static constexpr int kK4Sectors = 9;  // 20-degree sectors of |target - body| in [0, 180]

 private:
  void Transition(const State& s, const sim::Command& c, bool noise, uint64_t seed,
                  State* out) const;
  // The rest of a transition once out->ball and out->player hold the step's result: terminal
  // tests, noise prices. `kick` is the kick model of s.
  void Finish(const State& s, const sim::KickModel& kick, const sim::Command& c,
              const sim::StepEvents& ev, bool noise, State* out) const;
  // P(S-) of the noisy version of model successor `next`: the ball displaced by kick noise of
  // radius <= kick_noise and motion noise of radius <= motion_noise (fixed quadrature).
  double NoisyFailureRisk(const State& next, double kick_noise, double motion_noise) const;
  // The squared-speed thresholds of IsSuccess's speed test, from target_speed and
  // speed_tolerance.
  void SetSpeedWindow();

  sim::Params params_;
  KickMdpSettings settings_;
  double speed_decay_sums_[8];  // 1 + d + ... + d^(k-1), k = 1..clear_cycles (ball)
  double player_decay_sums_[8];
  double tan_inside_ = 0.0;   // tan(angle tolerance) (1 - 1e-9): |u.y| <= this u.x is inside
  double tan_outside_ = 0.0;  // tan(angle tolerance) (1 + 1e-9): |u.y| > this u.x is outside
  // |u|^2 within [in_lo2_, in_hi2_] is certainly inside the speed window, below out_lo2_ or
  // above out_hi2_ certainly outside (relative margins of 1e-9 on the speeds).
  double in_lo2_ = 0.0, in_hi2_ = 0.0, out_lo2_ = 0.0, out_hi2_ = 0.0;
};

static_assert(rl::Mdp<KickMdp>);
static_assert(rl::BatchSuccessorMdp<KickMdp>);
static_assert(rl::MultiNetMdp<KickMdp>);
static_assert(rl::TerminalCostMdp<KickMdp>);
static_assert(rl::ValueBoundMdp<KickMdp>);
static_assert(rl::FailureRiskMdp<KickMdp>);
static_assert(ShortcutMdp<KickMdp>);
static_assert(SuccessorShortcutMdp<KickMdp>);

}  // namespace stormer::skills
