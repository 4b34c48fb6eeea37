// Object-object collisions after motion (PHYSICS.md §9): final positions only, at most ten
// resolver passes with averaged separation targets, then v <- -0.1 v once for every object
// that collided. Outside play_on the ball stays where it is and players are pushed off it.
#pragma once

#include "libsim/params.h"
#include "libsim/world_state.h"

namespace stormer::sim {

/// Resolves overlaps in *state (the server's Stadium::collisions). Sets the players' collision
/// state bits and, for a ball-player contact, the referee's last toucher. Returns true iff the
/// ball collided. `random_separations` (optional) counts the pairs whose centres coincided and
/// were separated at a random angle (the server draws that angle from its own generator, noise
/// or not).
bool ResolveCollisions(const Params& params, WorldState* state, int* random_separations = nullptr);

}  // namespace stormer::sim
