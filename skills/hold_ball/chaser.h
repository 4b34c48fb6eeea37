// The fixed chasing opponent of the hold-ball move and of the tactical defenders (METHODS.md
// §3.3, §3.5, [PROP]: "they run to the ball"): every cycle compute the earliest point where the
// player can reach the ball — the ball rolling on with ball_decay, the player running at full
// dash (dash 100 from its current speed along the line, after one turn cycle if its body is more
// than 10 degrees off) and reaching once within its kickable radius — and go there: turn if the
// angle error exceeds 10 degrees (the moment compensated for the turn inertia), else dash 100.
// Deterministic, a pure function of the world (no noise, no memory).
#pragma once

#include "libsim/command.h"
#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/world_state.h"

namespace stormer::skills {

/// Settings of the chaser.
struct ChaserSettings {
  double turn_threshold_deg = 10.0;  // turn when the body is further off the target, deg
  double dash_power = 100.0;         // power of every dash
  int horizon = 50;                  // cycles of ball roll searched for the intercept point
};

/// The earliest point where `chaser` can reach the ball rolling from `ball` (see the file
/// comment); the ball's position after `horizon` cycles if it is never reachable.
sim::Vec2 ChaserTarget(const sim::Params& params, const sim::Player& chaser, const sim::Ball& ball,
                       const ChaserSettings& settings = {});

/// The chaser's command this cycle.
sim::Command ChaserCommand(const sim::Params& params, const sim::Player& chaser,
                           const sim::Ball& ball, const ChaserSettings& settings = {});

}  // namespace stormer::skills
