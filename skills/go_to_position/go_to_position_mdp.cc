// The go-to-position MDP; see go_to_position_mdp.h.
#include "skills/go_to_position/go_to_position_mdp.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "libsim/geometry.h"
#include "libsim/step.h"
#include "skills/common/move_world.h"
#include "skills/common/noise_quadrature.h"
#include "skills/common/start_sampler.h"

namespace stormer::skills {
namespace {

constexpr uint64_t kResetStream = 0x47325053;  // "G2PS"

}  // namespace

sim::Command GoToPositionActionCommand(int a) {
  if (a < kGoToPositionNumTurns) {
    double moment = -180.0 + 5.0 * a;
    if (a == 0) moment = -179.99;
    if (a == kGoToPositionNumTurns - 1) moment = 179.99;
    return sim::Command::Turn(moment);
  }
  return sim::Command::Dash(40.0 + 20.0 * (a - kGoToPositionNumTurns));
}

GoToPositionMdp::GoToPositionMdp(const sim::Params& params, const GoToPositionMdpSettings& settings)
    : params_(params), settings_(settings) {}

GoToPositionState GoToPositionMdp::Reset(uint64_t seed) const {
  rl::Rng rng(seed, kResetStream);
  const GoToPositionMdpSettings& c = settings_;
  double dist = rng.Uniform(0.0, c.start_max_distance);
  for (int draw = 1; dist <= c.tolerance; ++draw) {
    if (draw == kMaxStartDraws) {
      ThrowNoStartState("go-to-position", "target distance",
                        "U[0, start_max_distance = " + StartNumber(c.start_max_distance) +
                            "] m must exceed tolerance = " + StartNumber(c.tolerance) + " m");
    }
    dist = rng.Uniform(0.0, c.start_max_distance);
  }
  const double body = rng.Uniform(-sim::kPi, sim::kPi);
  sim::Vec2 vel;
  for (;;) {
    vel = {rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0)};
    if (vel.R2() <= 1.0) break;
  }
  vel *= c.start_speed_max;
  sim::WorldState w;
  w.AddPlayer(params_, sim::Side::kLeft, 1, {0.0, 0.0}, body);
  w.AddPlayer(params_, sim::Side::kRight, 1, {0.0, 0.0}, 0.0);
  GoToPositionState s;
  s.player = w.players[0];
  s.player.vel = vel;
  s.target = {dist, 0.0};
  s.opponent = w.players[1];
  if (rng.Bernoulli(c.obstacle_probability)) {
    for (int k = 0; k < 20; ++k) {
      const double f = rng.Uniform(c.obstacle_min_fraction, c.obstacle_max_fraction);
      const double off = rng.Uniform(-c.obstacle_max_offset, c.obstacle_max_offset);
      const sim::Vec2 p{f * dist, off};
      if (p.R() < c.obstacle_min_distance) continue;
      s.opponent.pos = p;
      s.opponent.body = rng.Uniform(-sim::kPi, sim::kPi);
      s.opponent.body_pending = s.opponent.body;
      s.has_opponent = true;
      break;
    }
  }
  return s;
}

rl::Terminal GoToPositionMdp::Classify(const State& s) const {
  if (s.collided) return rl::Terminal::kFailure;
  if (s.has_opponent && (s.opponent.pos - s.player.pos).R2() <
                            settings_.collision_distance * settings_.collision_distance) {
    return rl::Terminal::kFailure;
  }
  if ((s.target - s.player.pos).R2() <= settings_.tolerance * settings_.tolerance) {
    return rl::Terminal::kSuccess;
  }
  return rl::Terminal::kNone;
}

void GoToPositionMdp::Apply(const State& s, const sim::Command& c, bool noise, uint64_t seed,
                            State* out) const {
  ApplyMoveCycle(*this, s, c, noise, seed, out);
}

MoveCycle GoToPositionMdp::Cycle(const State& s, const sim::Command& c) const {
  // The ball is parked far away at rest (it does not move and touches no one); the opponent,
  // if any, stands (no command).
  MoveCycle cycle;
  cycle.player = &s.player;
  cycle.second = s.has_opponent ? &s.opponent : nullptr;
  cycle.t = s.t;
  cycle.ball.pos = {0.0, -60.0};
  cycle.commands[0] = c;
  return cycle;
}

void GoToPositionMdp::Observe(const State& s, const sim::Command&, const sim::WorldState& after,
                              const sim::StepEvents&, bool noise, State* out) const {
  out->player = after.players[0];
  out->opponent = s.has_opponent ? after.players[1] : s.opponent;
  Finish(s, noise, out);
}

void GoToPositionMdp::Successors(const State& s, int first, int count, State* out) const {
  const std::span<sim::Command> commands = MoveCommandBuffer(count);
  for (int i = 0; i < count; ++i) commands[i] = GoToPositionActionCommand(first + i);
  sim::Ball parked;
  parked.pos = {0.0, -60.0};
  const sim::ModelBatch& batch = MoveModelSuccessors(
      params_, s.player, s.has_opponent ? &s.opponent : nullptr, parked, s.t, commands);
  for (int i = 0; i < count; ++i) {
    batch.Actor(i, &out[i].player);
    if (s.has_opponent) {
      batch.PlayerOf(i, 1, &out[i].opponent);
    } else {
      out[i].opponent = s.opponent;
    }
    Finish(s, false, &out[i]);
  }
}

void GoToPositionMdp::Finish(const State& s, bool noise, State* out) const {
  out->has_opponent = s.has_opponent;
  out->target = s.target;
  out->t = s.t + 1;
  out->collided = s.has_opponent && (out->player.state_bits & sim::kPlayerCollide) != 0;
  out->failure_risk = 0.0;
  if (!noise && settings_.failure_risk && s.has_opponent && !out->collided) {
    // The noisy step moves the player by up to player_rand * |v| (v after the dash, before
    // decay: the stored velocity / player_decay); the opponent stands still.
    const sim::Player& pl = out->player;
    const double radius = params_.player_rand * pl.vel.R() / pl.type.player_decay;
    const double touch =
        pl.type.player_size + out->opponent.type.player_size + settings_.risk_margin;
    const sim::Vec2 rel = pl.pos - out->opponent.pos;
    // A collision the next cycle cannot avoid (the drift p + v plus any grid dash along the
    // body, or none, all end overlapping the drifting opponent) is the failure it will be.
    const sim::Vec2 drift = pl.pos + pl.vel - (out->opponent.pos + out->opponent.vel);
    bool doomed = drift.R2() < touch * touch;
    const double rate = pl.type.dash_power_rate * pl.effort;
    for (int k = 0; doomed && k < 4; ++k) {
      const double accel = std::min((40.0 + 20.0 * k) * rate, params_.player_accel_max);
      doomed = (drift + sim::Vec2::Polar(accel, pl.body)).R2() < touch * touch;
    }
    if (doomed) {
      out->failure_risk = 1.0;
    } else if (radius > 0.0 && rel.R() - radius < touch) {
      constexpr int kRadii = 4;
      const QuadratureAngles& q = PolarQuadratureAngles();
      int hits = 0;
      for (int i = 0; i < kRadii; ++i) {
        const double r = radius * (i + 0.5) / kRadii;
        for (int j = 0; j < kQuadratureAngles; ++j) {
          const sim::Vec2 p{rel.x + r * q.c[j], rel.y + r * q.s[j]};
          hits += p.R2() < touch * touch ? 1 : 0;
        }
      }
      out->failure_risk = static_cast<double>(hits) / (kRadii * kQuadratureAngles);
    }
  }
}

void GoToPositionMdp::Successor(const State& s, int action, State* out) const {
  Apply(s, GoToPositionActionCommand(action), false, 0, out);
}

void GoToPositionMdp::Step(const State& s, int action, rl::Rng* rng, State* out) const {
  Apply(s, GoToPositionActionCommand(action), true, rng->NextU64(), out);
}

bool GoToPositionMdp::ObstacleInCorridor(const State& s, double* distance,
                                         double* segment_distance) const {
  if (!s.has_opponent) return false;
  sim::Vec2 to_target = s.target - s.player.pos;
  const double d = to_target.R();
  if (d > settings_.target_clamp) to_target *= settings_.target_clamp / d;
  const sim::Vec2 rel = s.opponent.pos - s.player.pos;
  const double len2 = to_target.R2();
  const double u = len2 > 0.0 ? std::clamp(rel.Dot(to_target) / len2, 0.0, 1.0) : 0.0;
  const double seg = (rel - to_target * u).R();
  if (seg > settings_.obstacle_corridor) return false;
  if (distance) *distance = rel.R();
  if (segment_distance) *segment_distance = seg;
  return true;
}

void GoToPositionMdp::Features(const State& s, double* out) const {
  const sim::Vec2 to_target = s.target - s.player.pos;
  const double dir = to_target.Th();
  double angle = sim::NormalizeAngle(dir - s.player.body);  // target rel. body
  sim::Vec2 v = s.player.vel.Rotated(-dir);
  double obstacle_angle = 0.0;
  double dist = 0.0, seg = 0.0;
  const bool obstacle = ObstacleInCorridor(s, &dist, &seg);
  if (obstacle) {
    obstacle_angle = sim::NormalizeAngle((s.opponent.pos - s.player.pos).Th() - dir);
  }
  if (angle < 0.0) {
    angle = -angle;
    v.y = -v.y;
    obstacle_angle = -obstacle_angle;
  }
  out[0] = std::min(to_target.R(), settings_.target_clamp);
  out[1] = angle;
  out[2] = v.x;
  out[3] = v.y;
  if (obstacle) {
    out[4] = dist;
    out[5] = seg;
    out[6] = 0.0;
    out[7] = obstacle_angle;
  } else {
    out[4] = 3.0;
    out[5] = 3.0;
    out[6] = 0.0;
    out[7] = sim::kPi / 2;
  }
}

std::vector<std::string> GoToPositionMdp::FeatureNames() const {
  return {"target_distance_clamped", "abs_target_angle_rel_body", "vx_target_frame",
          "vy_target_frame",         "obstacle_distance",         "obstacle_segment_distance",
          "obstacle_constant",       "obstacle_angle_rel_target"};
}

std::vector<double> GoToPositionMdp::InputScales() const {
  return {0.2, 0.5, 2.0, 2.0, 0.2, 0.5, 1.0, 0.5};
}

}  // namespace stormer::skills
