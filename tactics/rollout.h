// Monte-Carlo rollouts of the attack, shared by the rollout planner (planner_policy.h) and the
// rollout learner (learner_rollout.cc): from a decision's world, one attacker starts a given move
// and from then on every attacker plays a base policy, in the true simulator (noise and referee
// on) with the world's noise reseeded, to the episode's end.
#pragma once

#include <cstdint>

#include "libsim/world_state.h"
#include "tactics/attack_env.h"
#include "tactics/attack_episode.h"
#include "tactics/attack_eval.h"
#include "tactics/attack_policy.h"

namespace stormer::tactics {

/// A hash of a decision: the world's cycle, the ball's and every player's position and
/// velocity, the bodies, and the deciding attacker (seeds rollouts as a function of the state).
uint64_t DecisionKey(const sim::WorldState& world, int attacker);

/// Plays `world` to its end: `attacker` starts `move` (in its observation frame, legal for it),
/// then attacker i plays base[i] (fresh policies, one per attacker); the noise stream is reseeded
/// with `seed`. `skills` are the calling thread's own.
AttackEpisodeResult Rollout(const AttackEnv& env, AttackSkills* skills, sim::WorldState world,
                            int attacker, int move, AttackPolicies base, uint64_t seed);

/// The same with every attacker playing the baseline `base`.
AttackEpisodeResult Rollout(const AttackEnv& env, AttackSkills* skills, sim::WorldState world,
                            int attacker, int move, const AttackBaselineDef& base, uint64_t seed);

}  // namespace stormer::tactics
