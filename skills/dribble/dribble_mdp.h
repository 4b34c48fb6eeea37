// The dribble move (carry the ball) as an MDP over libsim (METHODS.md §1.5, mostly [PROP]: only
// the Brainstormers' nets survive): move with the ball to a target point 8 m away while keeping
// it.
//
// Final definition (defaults of DribbleMdpSettings):
// - Frame: the player starts at the origin (the pitch centre), the target at (8, 0): the
//   dribble direction delta is +x (the skill rotates a real situation into this frame).
// - Commands (88): dashes {40, 60, 80, 100} (actions 0..3), 12 turns -180 + 30 k, k = 0..11
//   (4..15), 72 kicks: directions -180 + 15 i (i = 0..23) relative to the body x powers
//   {10, 20, 30} (16..87; action 16 + 3 i + j).
// - S+: after a step, the player within 1.0 m of the target and the ball within its kickable
//   radius. S-: the ball farther than 2.5 m from the player, or out of the pitch (|x| > 52.5
//   or |y| > 34 m). Costs 0 / 1 / 0.01; t_max 40.
// - Start: player at the origin, speed U[0, 0.6] along its body, body angle relative to delta
//   U[-90, 90] deg; ball at rest at relative distance U[0.1, 0.9] of the kickable ring at a
//   uniform angle. (Training may draw the target distance U[start_target_min, 8] instead: a
//   curriculum whose short dribbles reach S+ early; held-out sets use the fixed 8 m.)
// - Features (8, y-mirrored when the target angle relative to the body is negative), in the
//   target frame (origin at the player, x towards the target): distance to the target (x0.1),
//   |target angle relative to the body| (rad, x0.5), own velocity (x2, x2), ball position
//   relative to the player (x1, x1) and ball velocity (x1, x1).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "librl/mdp.h"
#include "librl/rng.h"
#include "libsim/command.h"
#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/common/move_mdp.h"
#include "skills/common/move_world.h"

namespace stormer::skills {

/// Settings of the dribble MDP (defaults: METHODS.md §1.5).
struct DribbleMdpSettings {
  double target_distance = 8.0;      // target (target_distance, 0), m
  double target_tolerance = 1.0;     // S+: player within this of the target, m
  double lost_distance = 2.5;        // S-: ball farther than this from the player, m
  double step_cost = 0.01;           // c_step
  int max_steps = 40;                // t_max, cycles
  double start_speed_max = 0.6;      // start: player speed U[0, this] along its body, m/cycle
  double start_body_max_deg = 90.0;  // start: body angle U[-this, this] relative to delta, deg
  double start_rel_dist_min = 0.1;   // start: relative ball distance in the kickable ring
  double start_rel_dist_max = 0.9;
  // Training curriculum: with start_target_min < target_distance the start's target distance is
  // U[start_target_min, target_distance] (the test sets keep the fixed 8 m: default).
  double start_target_min = 8.0;
  // Training only: broad starts (ball anywhere within start_broad_ball m of the player with a
  // velocity in a disc of radius 1 m/cycle, player velocity in a disc of 1 m/cycle, body angle
  // relative to delta uniform), so that a value net sees the states a dribble passes through.
  bool start_broad = false;
  double start_broad_ball = 2.0;
};

/// A dribble state (the MDP frame: target at (target_distance, 0)).
struct DribbleState {
  sim::Ball ball;
  sim::Player player;
  sim::Vec2 target;  // m
  int t = 0;         // cycles since the start
  rl::Terminal terminal = rl::Terminal::kNone;
};

inline constexpr int kDribbleNumActions = 88;

/// The command of action a (see the file comment).
sim::Command DribbleActionCommand(int action);

/// The dribble MDP.
class DribbleMdp {
 public:
  using State = DribbleState;

  DribbleMdp(const sim::Params& params, const DribbleMdpSettings& settings);

  State Reset(uint64_t seed) const;
  int NumActions() const { return kDribbleNumActions; }
  sim::Command ActionCommand(const State& s, int action) const;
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
  /// S+ / S- / none of a situation.
  rl::Terminal ClassifyWorld(const sim::Ball& ball, const sim::Player& player,
                             sim::Vec2 target) const;
  double StepCost() const { return settings_.step_cost; }
  int MaxSteps() const { return settings_.max_steps; }
  int NumFeatures() const { return 8; }
  void Features(const State& s, double* out) const;
  std::vector<std::string> FeatureNames() const;
  std::vector<double> InputScales() const;

  double KickableRadius(const sim::Player& p) const;
  sim::WorldState ToWorld(const State& s) const;
  const sim::Params& params() const { return params_; }
  const DribbleMdpSettings& settings() const { return settings_; }

 private:
  sim::Params params_;
  DribbleMdpSettings settings_;
};

static_assert(MoveMdp<DribbleMdp>);
static_assert(rl::BatchSuccessorMdp<DribbleMdp>);

}  // namespace stormer::skills
