// The referees that can change the physics (PHYSICS.md §11): ball stuck, free kick (per-cycle
// clearing, end of restarts), touch (goals, goal line, touch lines, the after-goal pause and
// kick-off placement) and the catch outcome. Offside, fouls, halves and penalties are not
// simulated (see README).
#pragma once

#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/world_state.h"

namespace stormer::sim {

/// Runs the referees after the motion phase of a cycle, in the server's order.
void RunReferees(const Params& params, WorldState* state, StepEvents* events);

/// The referee's reaction to a successful catch by player `goalie` (free kick or catch fault).
void RefereeOnCatch(const Params& params, WorldState* state, int goalie);

/// The clearing rule (the server's clearPlayersFromBall) for one team: every player of that
/// side within clear_dist + size of the ball is put at clear_dist + size + 1e-5 from it, with
/// velocity 0; repeated with the collision resolver while anyone moved (at most 10 passes).
void ClearPlayersFromBall(const Params& params, WorldState* state, Side side, double clear_dist);

/// The same for both teams (drop ball).
void ClearAllPlayersFromBall(const Params& params, WorldState* state, double clear_dist);

}  // namespace stormer::sim
