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
// decision's observation, or the episode's outcome: kGoal for a goal, kFailure otherwise), and
// the world each started in (for learners that replay decisions in the simulator).
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "librl/rng.h"
#include "librl/smdp_q.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "tactics/attack_engine.h"
#include "tactics/attack_env.h"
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
  int cycles = 0;              // steps until the end
  double cost = 0.0;           // step_cost * cycles + (0 for a goal, 1 otherwise)
  int decisions = 0;           // moves started by all attackers
  int passes = 0;              // pass moves started
  int random_separations = 0;  // steps' StepEvents::random_separations, summed
  std::vector<std::vector<rl::SmdpTransition>> transitions;  // per attacker, with record only
  /// Per attacker, with record only: the world in which each of its transitions started (the
  /// state before that cycle's step, where it decided), one per transition.
  std::vector<std::vector<sim::WorldState>> decision_worlds;
};

/// How an episode is played besides its start and policies.
struct EpisodeOptions {
  bool record = false;         // keep each attacker's SMDP transitions
  rl::Rng* explore = nullptr;  // handed to the policies (may be null)
  const EpisodeHooks* hooks = nullptr;
  AttackEngine* engine = nullptr;  // steps the cycles (null: libsim, sim::Step)
};

/// Plays `start` to its end with policies[i] deciding for attacker i (one per attacker).
/// `skills` are the calling thread's own (env.MakeSkills()).
AttackEpisodeResult RunAttackEpisode(const AttackEnv& env, AttackSkills* skills,
                                     sim::WorldState start, std::span<AttackPolicy* const> policies,
                                     const EpisodeOptions& options = {});

}  // namespace stormer::tactics
