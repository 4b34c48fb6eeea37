// The analytic intercept estimate from ball-decay prediction (the standard one of agent2d-style
// teams; METHODS.md §2.2's hand-coded opponent): the shared core of the intercept baseline and
// of the intercept MDP's value bound.
//
// Controller (one cycle, from a player state towards a point at rest): aim error = direction
// from the drifted position (pos + vel) to the point minus the body angle; tolerance =
// asin(min(1, aim_fraction * r / distance)); turn by the error (moment = error * (1 +
// inertia_moment * speed), clamped to +-180 deg) when it exceeds the tolerance, else dash 100.
// Player cycles to a point: that controller simulated noise-free with libsim's motion rules
// (accel = dash_power_rate * effort * 100 capped at player_accel_max; velocity capped at
// player_speed_max; pos += vel; vel *= player_decay) until within r of the point.
// Intercept: for n = 1, 2, ... predict the ball after n cycles (p += v, v *= ball_decay) and
// take the earliest n whose point the player reaches within n cycles. Points farther than the
// player can run in n cycles (|vel| + n * player_speed_max) are skipped without simulation.
#pragma once

#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/world_state.h"

namespace stormer::skills {

/// One controller decision.
struct InterceptControl {
  bool turn = false;         // false: dash 100
  double moment = 0.0;       // commanded turn moment, deg
  double actual_turn = 0.0;  // its noise-free body change, rad
};

/// The controller's decision for player `pl` towards `target` with reach radius r.
InterceptControl InterceptControlTowards(const sim::Player& pl, sim::Vec2 target, double r,
                                         double aim_fraction);

/// The command of that decision.
sim::Command InterceptCommandTowards(const sim::Player& pl, sim::Vec2 target, double r,
                                     double aim_fraction);

/// Cycles the controller needs from `pl` to come within r of `target`; cap + 1 if more than
/// cap. With `fraction`, also the fractional arrival time in *fraction*: k - 1 + (d_{k-1} - r) /
/// (d_{k-1} - d_k) for an arrival in cycle k (distances d to the target), 0 if already within r.
int InterceptPlayerCycles(const sim::Params& params, const sim::Player& pl, sim::Vec2 target,
                          double r, double aim_fraction, int cap, double* fraction = nullptr);

/// The analytic intercept.
struct InterceptEstimate {
  bool found = false;        // some n <= max_cycles works
  int cycles = 0;            // the earliest such n (max_cycles + 1 if none)
  int player_cycles = 0;     // the controller's cycles to that point (<= cycles when found)
  double player_time = 0.0;  // its fractional arrival time (InterceptPlayerCycles), cycles
  sim::Vec2 point;           // the ball's predicted position after `cycles` (the last one if none)
};

/// The analytic intercept of `ball` by `pl` with reach radius r, searching n <= max_cycles.
InterceptEstimate EstimateIntercept(const sim::Params& params, const sim::Ball& ball,
                                    const sim::Player& pl, double r, double aim_fraction,
                                    int max_cycles);

}  // namespace stormer::skills
