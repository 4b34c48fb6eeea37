// Batched noise-free model successors: the successors of one world under many candidate
// commands of one player at once, as a one-step lookahead needs them (537 kick candidates, 77
// intercept candidates, ... per decision).
//
// ModelBatch::Compute(params, state, actor, candidates) gives, for every candidate c, exactly
// the world that
//     WorldState w = state;  commands = others;  commands[actor] = candidates[c];
//     Step(params, &w, commands, {.noise = false, .referee = false});
// gives (same StateHash, same StepEvents), without a world copy per candidate. What does not
// depend on the candidate is computed once: the other players' and the idle ball's motion, the
// actor's kick model (one atan2 and one sqrt instead of one per kick), the idle actor's motion
// and stamina for kicks and turns; the directions of kicks of equal direction share one
// sin/cos. Per candidate only the actor's command, the motion it changes and an overlap test
// remain, written to structure-of-arrays buffers.
//
// The fast path uses the very pieces Step uses (step_kernels.h), in Step's order. A candidate
// the fast path does not cover is stepped by the scalar Step instead, so the result never
// depends on the fast path's coverage: a mode other than play_on, a goalie holding the ball, an
// actor in a tackle lock, a command other than none/kick/dash/turn or with a neck turn (for the
// others: other than none/dash/turn), any two objects overlapping after the motion (the
// collision resolver), a goal-post collision.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/world_state.h"

namespace stormer::sim {

/// See the file comment. Not thread-safe: one object per thread. Compute allocates only when
/// the number of candidates (or of fallbacks) grows.
class ModelBatch {
 public:
  /// Computes the successors of `state` under each candidate command of player `actor`, every
  /// other player i issuing others[i] (none where `others` is shorter; others[actor] is
  /// ignored). `params` and `state` are only read during the call. Throws std::out_of_range
  /// for an actor that is not a live player.
  void Compute(const Params& params, const WorldState& state, int actor,
               std::span<const Command> candidates, std::span<const Command> others = {});

  /// Number of candidates of the last Compute.
  int size() const { return n_; }

  /// Candidate c's successor of the actor.
  void Actor(int c, Player* out) const;
  /// Candidate c's successor of the ball.
  Ball BallOf(int c) const;
  /// Candidate c's successor of player i (the actor or another player).
  void PlayerOf(int c, int i, Player* out) const;
  /// The events of candidate c's step.
  StepEvents Events(int c) const;
  /// Candidate c's whole successor world.
  void World(int c, WorldState* out) const;

  /// True iff candidate c was computed by the fast path (false: by the scalar Step).
  bool fast(int c) const { return fallback_[c] < 0; }
  /// Number of candidates of the last Compute that took the scalar Step.
  int fallbacks() const { return num_fallbacks_; }

 private:
  void Resize(int n);
  void Fallback(const Params& params, const WorldState& state, int c, const Command& command);

  int actor_ = 0;
  int num_fallbacks_ = 0;
  int n_ = 0;
  bool all_fallback_ = false;

  // Candidate-independent parts: the successor world with the actor idle (no command), valid
  // for every fast candidate except for the actor, the ball, the events and last_toucher.
  WorldState idle_;
  Ball idle_ball_;
  Vec2 idle_ball_u_;  // the idle ball's velocity after accelerations (events)
  bool idle_ball_post_ = false;

  // Per candidate (structure of arrays).
  std::vector<double> px_, py_, vx_, vy_, body_, stamina_, effort_, recovery_, capacity_;
  std::vector<double> bx_, by_, bvx_, bvy_, ux_, uy_;
  std::vector<uint32_t> bits_;
  std::vector<uint8_t> kind_;                // CommandType of the counted command
  std::vector<uint8_t> kicked_;              // an effective kick accelerated the ball
  std::vector<int> fallback_;                // index into fallback_worlds_, or -1
  std::vector<WorldState> fallback_worlds_;  // the first num_fallbacks_ are valid
  std::vector<StepEvents> fallback_events_;
  std::vector<Command> commands_;  // the others' commands, the actor's slot set per fallback
};

}  // namespace stormer::sim
