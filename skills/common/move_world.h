// The small world a move's transition steps: one or two players and the ball in libsim's
// WorldState, play_on, no wind, no referee. Step needs a WorldState, and building one per model
// successor would cost more than the step itself, so every move steps a per-thread scratch
// world that MoveScratchWorld resets for the cycle (all that Step reads is overwritten; the
// rest, such as the cycle counter, Step never reads with the referee off).
#pragma once

#include <array>
#include <concepts>
#include <cstdint>
#include <span>

#include "libsim/command.h"
#include "libsim/model_batch.h"
#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/world_state.h"

namespace stormer::skills {

/// The RNG seed of every noise-free model step.
inline constexpr uint64_t kModelRngSeed = 0x30DE1;

/// The calling thread's scratch world, reset to `player` (index 0), `second` (index 1, if not
/// null) and `ball`, play_on at time t, no wind, fresh referee memory; its RNG seeded with
/// noise_seed when `noise`, else with the fixed kModelRngSeed: the noise-free model still draws
/// where the server does regardless of noise (separating objects whose centres coincide, e.g. a
/// player dashing exactly onto the ball), and must be a function of the state alone.
sim::WorldState& MoveScratchWorld(const sim::Player& player, const sim::Player* second,
                                  const sim::Ball& ball, int t, bool noise, uint64_t noise_seed);

/// The calling thread's batched noise-free model successors of the move world (as
/// MoveScratchWorld builds it, noise off) under `commands` of the player (index 0; the second
/// player, if any, issues `second_command`, or nothing if null): sim::ModelBatch, candidate i =
/// commands[i]. Valid until the next call on this thread. Bit-identical to stepping
/// MoveScratchWorld with StepMoveWorld.
const sim::ModelBatch& MoveModelSuccessors(const sim::Params& params, const sim::Player& player,
                                           const sim::Player* second, const sim::Ball& ball, int t,
                                           std::span<const sim::Command> commands,
                                           const sim::Command* second_command = nullptr);

/// The calling thread's buffer of `n` commands for MoveModelSuccessors (reused: no allocation
/// once large enough).
std::span<sim::Command> MoveCommandBuffer(int n);

/// A player for a move's start state: unum 1 of `side`, at rest at the origin with body angle
/// body_rad, the default player type and start-of-half stamina (WorldState::AddPlayer's player).
sim::Player StartPlayer(const sim::Params& params, sim::Side side, double body_rad);

/// One cycle of that world: sim::Step with every noise source on iff `noise`, no referee.
inline sim::StepEvents StepMoveWorld(const sim::Params& params, sim::WorldState* world,
                                     std::span<const sim::Command> commands, bool noise) {
  return sim::Step(params, world, commands, {.noise = noise, .referee = false});
}

/// One cycle of a move as what it steps: the move's player (index 0), a second player (index 1,
/// an opponent, if not null), the ball, the time, and every player's command (the player's own
/// first, then the second's by the move's rule, if it issues one). Apply steps exactly this in
/// libsim; a transfer to another engine (the real server) sets up the same objects, sends the
/// same commands and builds the next state with the move's Observe.
struct MoveCycle {
  const sim::Player* player = nullptr;
  const sim::Player* second = nullptr;
  sim::Ball ball;
  int t = 0;
  std::array<sim::Command, 2> commands;
  int num_commands = 1;
};

/// The cycle of a one-player move: `player` issues `command`, the ball rolls, nobody else.
inline MoveCycle OnePlayerCycle(const sim::Player& player, const sim::Ball& ball, int t,
                                const sim::Command& command) {
  MoveCycle cycle;
  cycle.player = &player;
  cycle.ball = ball;
  cycle.t = t;
  cycle.commands[0] = command;
  return cycle;
}

/// The events of `cycle`'s step as a client sees them from the world `after` it: a kick took
/// effect iff the player sent one (`kick_seen`: its fullstate flags it), it was a kick command
/// and the ball was kickable before the step; its departure velocity is the observed ball
/// velocity / ball_decay (the server shows no other: the ball's motion noise is in it).
sim::StepEvents ClientViewEvents(const sim::Params& params, const MoveCycle& cycle,
                                 const sim::WorldState& after, bool kick_seen);

/// A move MDP whose transition is a MoveCycle (every move): the members
///   MoveCycle Cycle(const State& s, const sim::Command& c) const;
///   void Observe(const State& s, const sim::Command& c, const sim::WorldState& after,
///                const sim::StepEvents& events, bool noise, State* out) const;
/// where `after` is the world once the cycle is stepped (players in MoveCycle order) and
/// `events` the step's (StepEvents), and Apply is ApplyMoveCycle.
template <typename M>
concept CycleMdp = requires(const M& mdp, const typename M::State& s, const sim::Command& c,
                            const sim::WorldState& after, const sim::StepEvents& events,
                            typename M::State* out) {
  { mdp.Cycle(s, c) } -> std::same_as<MoveCycle>;
  { mdp.Observe(s, c, after, events, true, out) } -> std::same_as<void>;
};

/// A move's Apply: its cycle on the calling thread's scratch world (MoveScratchWorld, the RNG
/// seeded with noise_seed when `noise`), stepped (StepMoveWorld), then Observe.
template <CycleMdp M>
void ApplyMoveCycle(const M& mdp, const typename M::State& s, const sim::Command& c, bool noise,
                    uint64_t noise_seed, typename M::State* out) {
  const MoveCycle cycle = mdp.Cycle(s, c);
  sim::WorldState& w =
      MoveScratchWorld(*cycle.player, cycle.second, cycle.ball, cycle.t, noise, noise_seed);
  const sim::StepEvents events = StepMoveWorld(
      mdp.params(), &w, std::span<const sim::Command>(cycle.commands.data(), cycle.num_commands),
      noise);
  mdp.Observe(s, c, w, events, noise, out);
}

}  // namespace stormer::skills
