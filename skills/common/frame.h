// Move frames: a move MDP works in a canonical frame (the kick's target frame: origin at the
// kicker, the target direction along +x); a skill rotates and shifts a real world situation into
// it, decides there, and returns a command relative to the player's body, which is invariant
// under the transform (the physics is invariant under rotation and translation, noise aside).
#pragma once

#include "libsim/geometry.h"
#include "libsim/world_state.h"

namespace stormer::skills {

/// A rigid transform world -> frame: p_frame = (p_world - origin) rotated by -angle.
struct Frame {
  sim::Vec2 origin;    // frame origin in world coordinates, m
  double angle = 0.0;  // world direction of the frame's +x axis, rad

  sim::Vec2 Point(sim::Vec2 world) const { return (world - origin).Rotated(-angle); }
  sim::Vec2 Vector(sim::Vec2 world) const { return world.Rotated(-angle); }
  double Angle(double world) const { return sim::NormalizeAngle(world - angle); }

  /// The ball in this frame (pending acceleration dropped: frames are taken between cycles).
  sim::Ball Ball(const sim::Ball& b) const {
    sim::Ball out;
    out.pos = Point(b.pos);
    out.vel = Vector(b.vel);
    return out;
  }
  /// The player in this frame (position, velocity, body; the rest unchanged).
  sim::Player Player(const sim::Player& p) const {
    sim::Player out = p;
    out.pos = Point(p.pos);
    out.vel = Vector(p.vel);
    out.accel = {};
    out.body = Angle(p.body);
    out.body_pending = out.body;
    return out;
  }
};

}  // namespace stormer::skills
