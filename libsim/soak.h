// The soak run: long refereed games (a 2v2 and an 11v11 world, in turn) under random commands
// from a seeded generator, legal and illegal (garbage powers and angles, NaN, infinities, huge
// values, every command type including catch, tackle and move, commands for absent players),
// all through Step with noise and referee on, and the invariants PHYSICS.md implies checked
// after every cycle:
//   * every value of the world is finite;
//   * objects stay inside the pitch plus its 5 m margin plus a slack (ball 1 m: |x| <= 58.5,
//     |y| <= 40; players 2 m): the referee puts a ball that leaves the pitch back (§11) and no
//     cycle carries it further than 3.15 m; the server bounds no player (one may run off the
//     pitch), but the generator sends a player beyond a pitch line back (only purposeful
//     commands for him), moves and clearings stop at the margin, and the slack covers what the
//     server adds there (a ball held by a goalie standing on the margin; the collision resolver
//     spreading players moved onto one point of it into a cluster); so an object beyond that
//     was put there by Step;
//   * stamina in [0, stamina_max], effort in [effort_min, effort_max] of the type, recovery
//     between recover_min and recover_init, capacity in [0, stamina_capacity] (§8); body angles
//     normalised, neck angles within [minneckang, maxneckang]; lock and ban counters in range;
//   * speeds after the step within decay * speed_max * (1 + rand) (§4: the clamp applies to the
//     post-acceleration velocity only when something accelerated the object, motion noise adds
//     up to rand * |v| after it, then the velocity decays; a coasting object only slows down),
//     and the ball's post-acceleration velocity within ball_speed_max; without wind only;
//   * the play mode changes only as referee.cc can change it in one step (LegalModeTransition),
//     the score only by one goal at a time and only together with the after-goal mode, the time
//     by 0 or 1 as the mode allows (§3 B2), the cycle by exactly 1.
// Resident memory (VmRSS) is read before the first cycle, once a game of each kind has been
// played (the code and data those touch for the first time are resident then) and after the
// last cycle; the growth between the last two readings should be 0.
//
// Not simulated by libsim, so not soaked: halves and time_over, offside, fouls, penalties, and
// the end of a catch fault (the server ends it with an indirect free kick; libsim's catch_fault
// lasts): a game that enters catch_fault ends there and the next game starts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "libsim/params.h"
#include "libsim/play_mode.h"
#include "libsim/step.h"
#include "libsim/world_state.h"

namespace stormer::sim {

/// Settings of a soak run.
struct SoakSettings {
  int64_t cycles = 1000000;  // cycles to simulate, all games together
  uint64_t seed = 1;         // worlds, commands and noise
  int game_cycles = 3000;    // cycles per game (a half) before the next game's fresh world
  int max_reports = 5;       // violations described in SoakResult::first_violations
};

/// What a soak run did and found.
struct SoakResult {
  int64_t cycles = 0;             // cycles simulated
  int64_t cycles_2v2 = 0;         // of them in 2v2 games
  int64_t cycles_11v11 = 0;       // of them in 11v11 games
  int64_t games = 0;              // games played (started)
  int64_t catch_fault_games = 0;  // games ended early by a catch fault (see the file comment)
  int64_t violations = 0;         // invariant violations, all cycles (a cycle may have several)
  std::vector<std::string> first_violations;  // the first max_reports, described
  // Coverage: how much of the physics the commands reached.
  int64_t commands = 0;          // commands handed to Step for live players
  int64_t garbage_commands = 0;  // of them with illegal arguments (NaN, inf, huge, out of range)
  int64_t absent_commands = 0;   // commands beyond num_players (Step ignores them)
  int64_t kicks = 0;             // effective kicks (StepEvents::kicks)
  int64_t catches = 0;           // successful catches
  int64_t tackles = 0;           // tackles tried
  int64_t moves = 0;             // moves executed (teleports)
  int64_t goals = 0;
  int64_t mode_changes = 0;
  int64_t ball_out = 0;  // balls out of the pitch (restarts)
  int64_t post_collisions = 0;
  double max_ball_beyond_pitch = -1e9;     // largest |x| - 52.5 or |y| - 34 of the ball, m
  double max_player_beyond_margin = -1e9;  // largest |x| - 57.5 or |y| - 39 of a player, m
  double seconds = 0.0;                    // wall time, s
  double cycles_per_s = 0.0;
  int64_t rss_start_kb = 0;   // resident memory before the first cycle, kB (0: unknown)
  int64_t rss_warm_kb = 0;    // after the first two games (one of each kind: code and data
                              // touched once), kB; the start when fewer games were played
  int64_t rss_end_kb = 0;     // after the last cycle, kB
  int64_t rss_growth_kb = 0;  // end minus warm, kB: what the games themselves added
};

/// Plays the soak run (see the file comment) under `params` (noise and referee on).
/// Deterministic apart from the timings and memory figures: the same settings give the same
/// counts and violations.
SoakResult RunSoak(const Params& params, const SoakSettings& settings);

/// Whether one Step can take the play mode from `from` to `to` (equal modes included): the
/// transitions referee.cc and Step's catch make, composed within a cycle.
bool LegalModeTransition(PlayMode from, PlayMode to);

/// The invariants of the file comment for one step from `before` to `after` (with its events),
/// each violation described in one line (naming the object and the value); empty if all hold.
/// Allocates only when something is wrong.
std::vector<std::string> CheckStepInvariants(const Params& params, const WorldState& before,
                                             const WorldState& after, const StepEvents& events);

/// The process's resident memory (VmRSS of /proc/self/status), kB; 0 where unavailable.
int64_t ResidentMemoryKb();

}  // namespace stormer::sim
