// The go-to-position move as an MDP over libsim (METHODS.md §1.4): run to a target point,
// around a static opponent if one stands near the way.
//
// Frame: libsim's global frame with the player starting at the origin and the target on +x
// (the skill rotates and shifts a real situation into it). The opponent is a second player of
// the scratch world that gets no command, so libsim's player-player collisions happen.
// Final definition (every number; defaults of GoToPositionMdpSettings):
// - Actions (77): a = 0..72 turns with moment -180 + 5 a degrees, the ends clipped to -179.99 /
//   +179.99; a = 73..76 dashes of power 40, 60, 80, 100 along the body.
// - S+: distance player-target <= 1.0 m.
// - S-: a collision with the opponent: the step's player-player collision (libsim separates
//   overlapping players, centre distance < 2 player_size = 0.6 m, so METHODS' "centre distance
//   < 0.3 m" can never be observed after a step) or a centre distance < 0.3 m.
// - Costs 0 / 1 / c_step = 0.05; t_max 50 cycles. Model successors carry the collision risk
//   (rl::FailureRiskMdp): the fraction of a 4 x 16 polar quadrature of the step's motion noise
//   (radius player_rand * |v| / player_decay) that brings the centres within 2 player_size +
//   0.1 m, or 1 when the next cycle's collision is unavoidable whatever the command (see
//   GoToPositionMdpSettings::failure_risk and risk_margin).
// - Features (8, y-mirrored when the target angle relative to the body is negative): distance to
//   the target clamped to 5 m (scale 0.2); |target angle relative to the body| (rad, 0.5); the
//   player's velocity in the target frame (x, y) (m/cycle, 2, 2); obstacle features of the
//   opponent if it lies within 2 m of the segment player -> (clamped) target: its distance (m,
//   0.2), its distance to the segment (m, 0.5), a constant 0 (1), the angle from the target
//   direction to the opponent direction (rad, 0.5); without one (3, 3, 0, 90 deg).
// - Start states ([PROP] of METHODS.md §1.4): target at distance U[0, 8] m along +x, redrawn
//   while within the 1.0 m tolerance (such starts are successes with no command); body angle
//   U[-180, 180); velocity uniform in the disc of radius 0.4 m/cycle (the largest observed
//   post-decay speed); with probability 0.5 one static opponent near the line: at fraction
//   U[0.25, 0.75] of the way to the target, offset sideways by U[-1, 1] m, redrawn (up to 20
//   times, else no opponent) while within 1.0 m of the player.
#pragma once

#include <cstdint>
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

/// Settings of the go-to-position MDP (defaults: the final definition of the file comment).
struct GoToPositionMdpSettings {
  double tolerance = 1.0;               // S+: distance to the target <= this, m
  double collision_distance = 0.3;      // S-: centre distance below this, m (and any collision)
  double step_cost = 0.05;              // c_step
  int max_steps = 50;                   // t_max, cycles
  double target_clamp = 5.0;            // features: the target clamped to this distance, m
  double obstacle_corridor = 2.0;       // features: opponents within this of the segment, m
  double start_max_distance = 8.0;      // start: target distance U[0, this], m
  double start_speed_max = 0.4;         // start: velocity uniform in this disc, m/cycle
  double obstacle_probability = 0.5;    // start: probability of an opponent
  double obstacle_min_fraction = 0.25;  // start: opponent at this .. max fraction of the way
  double obstacle_max_fraction = 0.75;
  double obstacle_max_offset = 1.0;    // start: sideways offset U[-this, this], m
  double obstacle_min_distance = 1.0;  // start: opponent at least this far from the player, m
  // Model successors carry the probability that the step's motion noise (radius player_rand *
  // |velocity| on the player's velocity, uniform in the disc) makes the players overlap
  // (rl::FailureRiskMdp); the lookahead then prices it. Without it the greedy policy brushes
  // past the opponent where the noise-free model just misses it. A successor from which the
  // next cycle's collision is unavoidable (its drift plus any dash of the grid along the body,
  // or none, overlaps the opponent) gets risk 1: measured with RTDP (10 x 300 trials), without
  // it 25 of 27 set-0 failures were the player drifting into the opponent from 0.6-0.9 m.
  bool failure_risk = true;
  // The risk counts centre distances below 2 player_size + this, m: a safety margin for the
  // noise of the cycles after the next. Measured with RTDP (8-32-32-1, lr 0.05, 80 x 300
  // trials) on held-out set 1 (n = 1000), starts with an opponent near the line (n = 495):
  // margin 0 -> 97.98 % / 98.59 % (seeds 1 / 2), 0.1 -> 99.19 % / 99.60 %, 0.2 -> 96.97 %
  // (seed 1; the player hesitates: 12 timeouts).
  double risk_margin = 0.1;
};

/// A go-to-position state in the MDP frame.
struct GoToPositionState {
  sim::Player player;
  sim::Player opponent;  // meaningful only with has_opponent
  bool has_opponent = false;
  sim::Vec2 target;           // m
  int t = 0;                  // cycles since the start
  bool collided = false;      // the transition into this state had a player-player collision
  double failure_risk = 0.0;  // model successors: P(the noisy transition collides)
};

inline constexpr int kGoToPositionNumTurns = 73;
inline constexpr int kGoToPositionNumActions = 77;

/// The command of action a (the intercept's grid).
sim::Command GoToPositionActionCommand(int action);

/// The go-to-position MDP (satisfies rl::Mdp and skills::MoveMdp).
class GoToPositionMdp {
 public:
  using State = GoToPositionState;

  GoToPositionMdp(const sim::Params& params, const GoToPositionMdpSettings& settings = {});

  /// A start state from the sampler of the file comment; a pure function of seed. Throws
  /// StartStateError (start_sampler.h) if kMaxStartDraws target distances are all within the
  /// tolerance (start_max_distance <= tolerance).
  State Reset(uint64_t seed) const;
  int NumActions() const { return kGoToPositionNumActions; }
  sim::Command ActionCommand(const State&, int action) const {
    return GoToPositionActionCommand(action);
  }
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
  rl::Terminal Classify(const State& s) const;
  double FailureRisk(const State& s) const { return s.failure_risk; }
  double StepCost() const { return settings_.step_cost; }
  int MaxSteps() const { return settings_.max_steps; }
  int NumFeatures() const { return 8; }
  void Features(const State& s, double* out) const;
  std::vector<std::string> FeatureNames() const;
  /// 0.2, 0.5, 2, 2 (METHODS.md §1.4) and 0.2, 0.5, 1, 0.5 for the obstacle features.
  std::vector<double> InputScales() const;

  /// Whether the opponent lies within the corridor of the segment player -> clamped target,
  /// with its distance and its distance to the segment.
  bool ObstacleInCorridor(const State& s, double* distance = nullptr,
                          double* segment_distance = nullptr) const;

  const sim::Params& params() const { return params_; }
  const GoToPositionMdpSettings& settings() const { return settings_; }

 private:
  // The rest of a transition once out->player and out->opponent hold the step's result:
  // collision and failure risk.
  void Finish(const State& s, bool noise, State* out) const;

  sim::Params params_;
  GoToPositionMdpSettings settings_;
};

static_assert(rl::Mdp<GoToPositionMdp>);
static_assert(rl::BatchSuccessorMdp<GoToPositionMdp>);
static_assert(MoveMdp<GoToPositionMdp>);
static_assert(rl::FailureRiskMdp<GoToPositionMdp>);

}  // namespace stormer::skills
