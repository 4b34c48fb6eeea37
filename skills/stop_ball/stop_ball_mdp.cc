// The stop-ball MDP; see stop_ball_mdp.h.
#include "skills/stop_ball/stop_ball_mdp.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>

#include "libsim/geometry.h"
#include "libsim/step.h"
#include "skills/common/move_world.h"
#include "skills/common/noise_quadrature.h"
#include "skills/kick/kick_mdp.h"

namespace stormer::skills {
namespace {

constexpr uint64_t kResetStream = 0x53544F50;  // "STOP"

}  // namespace

std::string StopBallTaskName(const StopBallMdpSettings& settings) {
  if (std::fabs(settings.max_residual_speed - 0.1) < 1e-12) return "stop-ball";
  char buf[48];
  std::snprintf(buf, sizeof buf, "stop-ball-%.1f", settings.max_residual_speed);
  return buf;
}

StopBallMdp::StopBallMdp(const sim::Params& params, const StopBallMdpSettings& settings)
    : params_(params), settings_(settings) {}

double StopBallMdp::KickableRadius(const State& s) const {
  const sim::PlayerType& type = s.player.type;
  return type.player_size + params_.ball_size + type.kickable_margin;
}

StopBallState StopBallMdp::Reset(uint64_t seed) const {
  rl::Rng rng(seed, kResetStream);
  const double body = rng.Uniform(-sim::kPi, sim::kPi);
  StopBallState s;
  s.player = StartPlayer(params_, sim::Side::kLeft, body);
  const sim::PlayerType& type = s.player.type;
  const double touch = type.player_size + params_.ball_size;
  const double rel = rng.Uniform(settings_.start_rel_dist_min, settings_.start_rel_dist_max);
  const double d = touch + rel * type.kickable_margin;
  const double angle = rng.Uniform(-sim::kPi, sim::kPi);
  s.ball.pos = sim::Vec2::Polar(d, angle);
  // Heading towards the player, offset so that the line passes within R_k - margin.
  const double max_offset = std::asin(std::min(1.0, SuccessRadius(s) / d));
  const double heading = angle + sim::kPi + rng.Uniform(-max_offset, max_offset);
  const double speed = std::min(rng.Uniform(settings_.start_speed_min, settings_.start_speed_max),
                                params_.ball_speed_max);
  s.ball.vel = sim::Vec2::Polar(speed, heading);
  return s;
}

std::optional<sim::Command> StopBallMdp::KickForDeparture(const State& s, sim::Vec2 u) const {
  const sim::KickModel k = sim::KickModelOf(params_, s.player, s.ball);
  if (!k.kickable) return std::nullopt;
  const double per_power = k.Accel(s.player.type, 1.0);
  if (per_power <= 0.0) return std::nullopt;
  const sim::Vec2 a = u - s.ball.vel;
  const double need = a.R();
  const double max_power = std::min(params_.maxpower, params_.ball_accel_max / per_power);
  const double power = std::min(need / per_power, max_power);
  const double dir = need > 0.0 ? sim::Rad2Deg(sim::NormalizeAngle(a.Th() - s.player.body)) : 0.0;
  return sim::Command::Kick(power, dir);
}

sim::Vec2 StopBallMdp::SettleVelocity(const State& s) const {
  // Where the player will be after the step (players at rest stay; a moving one coasts).
  const sim::Vec2 player_next = s.player.pos + s.player.vel;
  const sim::Vec2 rel = s.ball.pos - player_next;
  const double d = rel.R();
  const double goal = SuccessRadius(s) - settings_.settle_depth;
  if (d <= goal || d <= 0.0) return {0.0, 0.0};
  // Roll inwards by (d - goal), at most at settle_speed x max_residual_speed: well below the S+
  // speed, so that the kick and motion noise of the step do not push it over.
  const double cap = settings_.settle_speed * settings_.max_residual_speed;
  const double len = std::min(d - goal, cap);
  return rel * (-len / d);
}

sim::Command StopBallMdp::ActionCommand(const State& s, int action) const {
  if (action < kStopBallGridActions) return KickActionCommand(action);
  const sim::Vec2 u = action == kStopBallStopAction ? sim::Vec2{0.0, 0.0} : SettleVelocity(s);
  const std::optional<sim::Command> kick = KickForDeparture(s, u);
  // Without a kickable ball the action is a kick of power 0: it leaves the ball untouched.
  return kick ? *kick : sim::Command::Kick(0.0, 0.0);
}

void StopBallMdp::Transition(const State& s, const sim::Command& c, bool noise, uint64_t seed,
                             State* out) const {
  ApplyMoveCycle(*this, s, c, noise, seed, out);
}

MoveCycle StopBallMdp::Cycle(const State& s, const sim::Command& command) const {
  return OnePlayerCycle(s.player, s.ball, s.t, command);
}

void StopBallMdp::Observe(const State& s, const sim::Command& command, const sim::WorldState& after,
                          const sim::StepEvents&, bool noise, State* out) const {
  out->ball = after.ball;
  out->player = after.players[0];
  Finish(s, command, noise, out);
}

void StopBallMdp::Successors(const State& s, int first, int count, State* out) const {
  const std::span<sim::Command> commands = MoveCommandBuffer(count);
  for (int i = 0; i < count; ++i) commands[i] = ActionCommand(s, first + i);
  const sim::ModelBatch& batch =
      MoveModelSuccessors(params_, s.player, nullptr, s.ball, s.t, commands);
  for (int i = 0; i < count; ++i) {
    out[i].ball = batch.BallOf(i);
    batch.Actor(i, &out[i].player);
    Finish(s, commands[i], false, &out[i]);
  }
}

void StopBallMdp::Finish(const State& s, const sim::Command& c, bool noise, State* out) const {
  out->t = s.t + 1;
  out->success_cost = 0.0;
  out->failure_risk = 0.0;
  const double d = (out->ball.pos - out->player.pos).R();
  if (d > KickableRadius(*out)) {
    out->terminal = rl::Terminal::kFailure;
  } else if (d <= SuccessRadius(*out) && out->ball.vel.R() <= settings_.max_residual_speed) {
    out->terminal = rl::Terminal::kSuccess;
  } else {
    out->terminal = rl::Terminal::kNone;
  }
  if (!noise && settings_.price_noise && out->terminal != rl::Terminal::kFailure) {
    PriceNoise(s, c, out);
  }
}

void StopBallMdp::PriceNoise(const State& s, const sim::Command& c, State* next) const {
  // The noisy step differs from the model by the kick noise k (|k| <= max_rand, on the
  // acceleration) and the motion noise m (|m| <= ball_rand |u|, on the velocity): the ball's
  // position moves by k + m and its velocity by ball_decay (k + m). The player at rest has no
  // motion noise; collisions are not modelled here.
  double kick_noise = 0.0;
  if (c.type == sim::CommandType::kKick && s.player.type.kick_rand > 0.0) {
    const sim::KickModel k = sim::KickModelOf(params_, s.player, s.ball);
    if (k.kickable) {
      const double power = std::clamp(c.power, params_.minpower, params_.maxpower);
      kick_noise = std::fabs(k.NoiseMax(s.player.type.kick_rand, power, params_.maxpower));
    }
  }
  const double decay = params_.ball_decay;
  const sim::Vec2 u = next->ball.vel / decay;  // the departure velocity (model)
  const double motion_noise = params_.ball_rand * u.R();
  const double reach = kick_noise + motion_noise;
  const sim::Vec2 rel = next->ball.pos - next->player.pos;
  const double d = rel.R();
  const double r_k = KickableRadius(*next);
  const double r_s = SuccessRadius(*next);
  const double v_max = settings_.max_residual_speed;
  const double speed = next->ball.vel.R();
  if (next->terminal == rl::Terminal::kSuccess) {
    if (d + reach <= r_s && speed + decay * reach <= v_max) return;  // success whatever the noise
  } else if (d + reach <= r_k) {
    return;  // no noise can lose the ball
  }
  const NoisePairTable& t = NoisePairPoints();
  int fails = 0, successes = 0;
  for (int j = 0; j < kNoisePairPoints; ++j) {
    const sim::Vec2 o{kick_noise * t.kx[j] + motion_noise * t.mx[j],
                      kick_noise * t.ky[j] + motion_noise * t.my[j]};
    const sim::Vec2 p = rel + o;
    const double dp = p.R();
    if (dp > r_k) {
      ++fails;
    } else if (dp <= r_s && (next->ball.vel + o * decay).R() <= v_max) {
      ++successes;
    }
  }
  const double p_fail = static_cast<double>(fails) / kNoisePairPoints;
  const double p_success = static_cast<double>(successes) / kNoisePairPoints;
  if (next->terminal == rl::Terminal::kSuccess) {
    next->success_cost = p_fail + settings_.miss_cost * (1.0 - p_fail - p_success);
  } else {
    next->failure_risk = p_fail;
  }
}

void StopBallMdp::Successor(const State& s, int action, State* out) const {
  Transition(s, ActionCommand(s, action), false, 0, out);
}

void StopBallMdp::Step(const State& s, int action, rl::Rng* rng, State* out) const {
  Transition(s, ActionCommand(s, action), true, rng->NextU64(), out);
}

void StopBallMdp::Apply(const State& s, const sim::Command& command, bool noise,
                        uint64_t noise_seed, State* out) const {
  Transition(s, command, noise, noise_seed, out);
}

void StopBallMdp::Features(const State& s, double* out) const {
  const double body = s.player.body;
  sim::Vec2 rel = (s.ball.pos - s.player.pos).Rotated(-body);
  sim::Vec2 vel = s.ball.vel.Rotated(-body);
  sim::Vec2 own = s.player.vel.Rotated(-body);
  if (rel.y < 0.0) {
    rel.y = -rel.y;
    vel.y = -vel.y;
    own.y = -own.y;
  }
  out[0] = rel.x;
  out[1] = rel.y;
  out[2] = vel.x;
  out[3] = vel.y;
  out[4] = own.x;
  out[5] = own.y;
}

std::vector<std::string> StopBallMdp::FeatureNames() const {
  return {"ball_x_body",  "ball_y_body", "ball_vx_body",
          "ball_vy_body", "own_vx_body", "own_vy_body"};
}

std::vector<double> StopBallMdp::InputScales() const { return {1.0, 1.0, 0.5, 0.5, 2.0, 2.0}; }

std::optional<sim::Command> StopBallMdp::Shortcut(const State& s, double* cost) const {
  return Shortcut(s, nullptr, cost);
}

std::optional<sim::Command> StopBallMdp::Shortcut(const State& s, const State* successors,
                                                  double* cost) const {
  std::optional<sim::Command> best;
  double best_cost = 2.0;
  State next;
  for (int a : {kStopBallStopAction, kStopBallSettleAction}) {
    const sim::Vec2 u = a == kStopBallStopAction ? sim::Vec2{0.0, 0.0} : SettleVelocity(s);
    const std::optional<sim::Command> kick = KickForDeparture(s, u);
    if (!kick) continue;
    // The kick is action a's command, so that action's model successor is this one.
    const State* after = &next;
    if (successors != nullptr && settings_.exact_actions) {
      after = &successors[a];
    } else {
      Transition(s, *kick, false, 0, &next);
    }
    if (after->terminal != rl::Terminal::kSuccess) continue;
    const double c = settings_.price_noise ? after->success_cost : 0.0;
    if (c < best_cost) {
      best_cost = c;
      best = kick;
    }
  }
  if (best && cost) *cost = best_cost;
  return best;
}

sim::WorldState StopBallMdp::ToWorld(const State& s) const {
  sim::WorldState w = sim::MakeWorld(params_, 0);
  w.num_players = 1;
  w.players[0] = s.player;
  w.ball = s.ball;
  w.time = s.t;
  return w;
}

}  // namespace stormer::skills
