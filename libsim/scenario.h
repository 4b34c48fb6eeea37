// Scene builders shared by tests, benchmarks and demos (Box2D's habit): small, seeded worlds
// in play_on.
#pragma once

#include <cstdint>

#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/world_state.h"

namespace stormer::sim {

/// One left player at the centre facing +x, the ball 0.5 m in front of him at rest.
WorldState Make1v0World(const Params& params, uint64_t seed);

/// Two left attackers and two right defenders around the ball in the right half, positions
/// drawn from the seed (attacker 1 has the ball 0.6 m in front of him), redrawn until every two
/// players are 2 m apart (a bounded number of draws; std::runtime_error beyond it).
WorldState Make2v2World(const Params& params, uint64_t seed);

/// Two full teams for long games (soak runs, benchmarks): each a goalie (unum 1, goalie set) in
/// front of its goal and a 4-4-2 of field players in its own half, facing the other goal,
/// every position jittered by up to 2 m from the seed; the ball at rest on the centre spot; mode
/// before_kick_off (players may move; the caller starts play, e.g. with kick_off_l). Left
/// players are indices 0..10, right ones 11..21.
WorldState Make11v11World(const Params& params, uint64_t seed);

/// A simple scripted player for demos: kick towards the opponent goal when the ball is
/// kickable, else turn towards the ball (more than 10 degrees off) or dash at it.
Command ChaseBallCommand(const Params& params, const WorldState& state, int player);

/// Settings of a demo episode.
struct DemoSettings {
  uint64_t seed = 1;  // world and noise seed
  int cycles = 300;   // cycles to simulate
};

/// What a demo episode did.
struct DemoResult {
  int cycles = 0;
  int goals_l = 0;
  int goals_r = 0;
};

/// Simulates a noisy 2v2 episode with the referee on, every player chasing the ball, and
/// calls `on_cycle(state)` for the start state and after every step (to log it).
template <typename OnCycle>
DemoResult RunDemoEpisode(const Params& params, const DemoSettings& settings, OnCycle on_cycle);

template <typename OnCycle>
DemoResult RunDemoEpisode(const Params& params, const DemoSettings& settings, OnCycle on_cycle) {
  WorldState s = Make2v2World(params, settings.seed);
  DemoResult result;
  on_cycle(s);
  Command commands[WorldState::kMaxPlayers];
  for (int t = 0; t < settings.cycles; ++t) {
    for (int i = 0; i < s.num_players; ++i) commands[i] = ChaseBallCommand(params, s, i);
    const StepEvents ev = Step(params, &s, std::span<const Command>(commands, s.num_players));
    result.goals_l += ev.goal_l ? 1 : 0;
    result.goals_r += ev.goal_r ? 1 : 0;
    result.cycles++;
    on_cycle(s);
  }
  return result;
}

}  // namespace stormer::sim
