// Tests of the moves' scratch world (skills/common/move_world.h).
#include "skills/common/move_world.h"

#include <gtest/gtest.h>

#include "libsim/step.h"

namespace stormer::skills {
namespace {

// A player at rest dashing 100 onto a ball 0.6 m ahead lands exactly on it: the collision
// separates the coincident centres in a random direction. Before the fix the noise-free model
// drew that direction from whatever state the thread's scratch RNG was left in, so the same
// model successor came out differently from call to call (found through the dribble skill).
TEST(MoveScratchWorld, TheNoiseFreeModelIsAFunctionOfTheState) {
  const sim::Params params = sim::LoadPreset("v19");
  const sim::Player player = StartPlayer(params, sim::Side::kLeft, 0.0);
  sim::Ball ball;
  ball.pos = {0.6, 0.0};
  const sim::Command dash = sim::Command::Dash(100.0);
  auto model_step = [&]() {
    sim::WorldState& w = MoveScratchWorld(player, nullptr, ball, 0, false, 0);
    const sim::StepEvents ev =
        StepMoveWorld(params, &w, std::span<const sim::Command>(&dash, 1), false);
    EXPECT_TRUE(ev.ball_collided);
    return std::make_pair(w.players[0].pos, w.ball.pos);
  };
  const auto first = model_step();
  for (uint64_t seed = 1; seed < 20; ++seed) {
    // A noisy step in between leaves the scratch RNG somewhere else.
    sim::WorldState& w = MoveScratchWorld(player, nullptr, ball, 0, true, seed);
    StepMoveWorld(params, &w, std::span<const sim::Command>(&dash, 1), true);
    const auto again = model_step();
    EXPECT_EQ(again.first, first.first) << seed;
    EXPECT_EQ(again.second, first.second) << seed;
    const auto twice = model_step();
    EXPECT_EQ(twice.first, first.first) << seed;
  }
}

}  // namespace
}  // namespace stormer::skills
