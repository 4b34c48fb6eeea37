// One attack episode as an asynchronous semi-MDP per attacker (METHODS.md §3.2, §3.5).
//
// Every cycle: each attacker whose move has ended decides (its policy sees its observation) and
// starts a new move; the moves give the attackers' commands, the defender policy the defenders';
// the world steps (noise and referee on); the cycle is classified (goal, lost, out, timeout). Then
// a possession change (the ball becomes kickable for a player other than the last one who had
// it) ends every running move; otherwise each move ends by its own rule (moves.h).
//
// With `record` on, each attacker's SMDP transitions are kept: (observation where the move
// started, the move in the observation frame, step_cost x the cycles it ran, and the next
// decision's observation, or the episode's outcome: kGoal for a goal, kFailure otherwise).
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "librl/rng.h"
#include "librl/smdp_q.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "tactics/attack_policy.h"
#include "tactics/attack_task.h"
#include "tactics/moves.h"

namespace stormer::tactics {

/// Observers of an episode (e.g. a .rcg log).
struct EpisodeHooks {
  /// The start state and the state after every step.
  std::function<void(const sim::WorldState&)> on_cycle;
  /// Attacker `attacker` started field-frame move `move` in `world` (before the cycle's step).
  std::function<void(const sim::WorldState& world, int attacker, int move)> on_decision;
};

/// What an episode did.
struct AttackEpisodeResult {
  AttackOutcome outcome = AttackOutcome::kRunning;
  int cycles = 0;     // steps until the end
  double cost = 0.0;  // step_cost * cycles + (0 for a goal, 1 otherwise)
  int decisions = 0;  // moves started by both attackers
  int passes = 0;     // pass moves started
  std::array<std::vector<rl::SmdpTransition>, kNumAttackers> transitions;  // with record only
};

/// Plays `start` to its end with policies[i] deciding for attacker i. `explore` (may be null) is
/// handed to the policies; `hooks` may be null.
AttackEpisodeResult RunAttackEpisode(const sim::Params& params, const AttackSettings& settings,
                                     const MoveRules& rules, AttackSkills* skills,
                                     sim::WorldState start,
                                     const std::array<AttackPolicy*, kNumAttackers>& policies,
                                     bool record, rl::Rng* explore,
                                     const EpisodeHooks* hooks = nullptr);

}  // namespace stormer::tactics
