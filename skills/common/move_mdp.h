// The move-MDP contract shared by every skill (kick, intercept, go-to-position, dribble,
// stop-ball, hold-ball; METHODS.md section 1): an rl::Mdp over libsim whose actions are player
// commands, plus what the soccer-generic layer needs to act, evaluate, train and ship nets.
//
// Required members of a move MDP type M, beyond rl::Mdp (all const):
//   sim::Command ActionCommand(const State& s, int a) const;
//                         the command of action a in s (the grid's, or a state-dependent one
//                         such as the kick's exact final kick).
//   void Apply(const State& s, const sim::Command& c, bool noise, uint64_t noise_seed,
//              State* out) const;
//                         one cycle under any command (not only the grid's): libsim's Step with
//                         noise on iff `noise`, the world RNG seeded with noise_seed. Successor
//                         and Step are Apply of ActionCommand without and with noise.
//   std::vector<std::string> FeatureNames() const;   one name per feature (stored in net files).
//   std::vector<double> InputScales() const;          the n++ input scale factor per feature
//                                                     (METHODS.md 2.1), used by fresh nets.
//   const sim::Params& params() const;                the physics.
// Every move also satisfies skills::CycleMdp (move_world.h): Apply is its MoveCycle (what it
// steps and every player's command) stepped in libsim, then Observe (the next state from the
// stepped world), so that the same move can be played on another engine (the real server).
// Optional (detected at compile time):
//   std::optional<sim::Command> Shortcut(const State& s, double* cost) const;
//                         an exact command the move can compute analytically (the kick's "quick
//                         win": the exact final kick) with its expected cost; the lookahead
//                         policy takes it when that cost is <= the lookahead's best q.
//   std::optional<sim::Command> Shortcut(const State& s, const State* successors,
//                                        double* cost) const;
//                         the same, equal in every bit, from the model successors of all of
//                         s's actions (successors[a] = Successor(s, a)), for a shortcut that is
//                         the command of one of its actions: the lookahead policy has them
//                         already and so saves the shortcut's own model step.
#pragma once

#include <concepts>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "librl/mdp.h"
#include "libsim/command.h"
#include "libsim/params.h"

namespace stormer::skills {

/// See the file comment.
template <typename M>
concept MoveMdp = rl::Mdp<M> &&
    requires(const M& mdp, const typename M::State& s, const sim::Command& c,
             typename M::State* out, int a, uint64_t seed, bool noise) {
  { mdp.ActionCommand(s, a) } -> std::same_as<sim::Command>;
  { mdp.Apply(s, c, noise, seed, out) } -> std::same_as<void>;
  { mdp.FeatureNames() } -> std::convertible_to<std::vector<std::string>>;
  { mdp.InputScales() } -> std::convertible_to<std::vector<double>>;
  { mdp.params() } -> std::convertible_to<const sim::Params&>;
};

/// A move MDP with an analytic shortcut command (see the file comment).
template <typename M>
concept ShortcutMdp = MoveMdp<M> &&
    requires(const M& mdp, const typename M::State& s, double* cost) {
  { mdp.Shortcut(s, cost) } -> std::same_as<std::optional<sim::Command>>;
};

/// A ShortcutMdp that can price its shortcut from the model successors of its actions (see the
/// file comment).
template <typename M>
concept SuccessorShortcutMdp = ShortcutMdp<M> &&
    requires(const M& mdp, const typename M::State& s, const typename M::State* successors,
             double* cost) {
  { mdp.Shortcut(s, successors, cost) } -> std::same_as<std::optional<sim::Command>>;
};

}  // namespace stormer::skills
