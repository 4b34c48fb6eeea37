// The kick MDP; see kick_mdp.h.
#include "skills/kick/kick_mdp.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>

#include "libsim/geometry.h"
#include "libsim/step.h"
#include "skills/common/move_world.h"
#include "skills/common/noise_quadrature.h"
#include "skills/common/start_sampler.h"

namespace stormer::skills {
namespace {

constexpr uint64_t kResetStream = 0x4B49434B;  // "KICK"

sim::Command GridCommand(int a) {
  if (a < kKickNumKicks) {
    const double dir = -180.0 + 3.6 * (a / 5);
    const double power = 20.0 * (a % 5 + 1);
    return sim::Command::Kick(power, dir);
  }
  return sim::Command::Turn(-180.0 + 10.0 * (a - kKickNumKicks));
}

// The grid's commands, built once: a decision's successors read them in place instead of
// building 536 commands of 112 bytes each.
const std::array<sim::Command, kKickNumActions>& GridCommands() {
  static const std::array<sim::Command, kKickNumActions> table = [] {
    std::array<sim::Command, kKickNumActions> t;
    for (int a = 0; a < kKickNumActions; ++a) t[a] = GridCommand(a);
    return t;
  }();
  return table;
}

}  // namespace

int KickSpeedClass(double speed) {
  for (int c = 0; c < kNumKickSpeedClasses; ++c) {
    if (speed <= kKickSpeedClasses[c] + 1e-9) return c;
  }
  return kNumKickSpeedClasses - 1;
}

std::string KickTaskName(int speed_class) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "kick-%.1f", kKickSpeedClasses[speed_class]);
  return buf;
}

sim::Command KickActionCommand(int a) {
  return a >= 0 && a < kKickNumActions ? GridCommands()[a] : GridCommand(a);
}

KickMdp::KickMdp(const sim::Params& params, const KickMdpSettings& settings)
    : params_(params), settings_(settings) {
  double sb = 0.0, sp = 0.0, db = 1.0, dp = 1.0;
  const double player_decay = sim::DefaultPlayerType(params).player_decay;
  for (int k = 0; k < 8; ++k) {
    sb += db;
    sp += dp;
    speed_decay_sums_[k] = sb;
    player_decay_sums_[k] = sp;
    db *= params.ball_decay;
    dp *= player_decay;
  }
  if (settings_.clear_cycles > 8) settings_.clear_cycles = 8;
  // The tangent test of IsSuccess, for tolerances where tan is well conditioned; otherwise an
  // empty "certainly inside" range and no "certainly outside" one send every case to atan2.
  const double tol = settings_.angle_tolerance_deg;
  const double tan_tol = std::tan(sim::Deg2Rad(tol));
  const bool usable = tol > 0.0 && tol < 80.0;
  tan_inside_ = usable ? tan_tol * (1.0 - 1e-9) : -1.0;
  tan_outside_ = usable ? tan_tol * (1.0 + 1e-9) : std::numeric_limits<double>::infinity();
  SetSpeedWindow();
}

void KickMdp::SetSpeedWindow() {
  // The window ||u| - v*| <= tol is |u| in [v* - tol, v* + tol]. Squared thresholds with a
  // relative margin of 1e-9 on the speeds (far beyond the rounding of the square root, the
  // subtraction and these products) decide every |u|^2 outside the margins; inside them
  // IsSuccess takes the square root and the exact test.
  const double lo = settings_.target_speed - settings_.speed_tolerance;
  const double hi = settings_.target_speed + settings_.speed_tolerance;
  const bool usable = std::isfinite(lo) && std::isfinite(hi) && hi > 0.0 && lo <= hi;
  if (!usable) {  // everything by the exact test
    in_lo2_ = 1.0;
    in_hi2_ = 0.0;
    out_lo2_ = -1.0;
    out_hi2_ = std::numeric_limits<double>::infinity();
    return;
  }
  const double in_lo = lo > 0.0 ? lo * (1.0 + 1e-9) : 0.0;
  const double in_hi = hi * (1.0 - 1e-9);
  in_lo2_ = lo > 0.0 ? in_lo * in_lo : -1.0;
  in_hi2_ = in_hi * in_hi;
  const double out_lo = lo * (1.0 - 1e-9);
  out_lo2_ = lo > 0.0 ? out_lo * out_lo : -1.0;
  const double out_hi = hi * (1.0 + 1e-9);
  out_hi2_ = out_hi * out_hi;
}

KickState KickMdp::Reset(uint64_t seed) const {
  rl::Rng rng(seed, kResetStream);
  const double body = rng.Uniform(-sim::kPi, sim::kPi);
  KickState s;
  s.player = StartPlayer(params_, sim::Side::kLeft, body);
  const sim::PlayerType& type = s.player.type;
  const double touch = type.player_size + params_.ball_size;
  const double rel = rng.Uniform(settings_.body_rel_dist, settings_.lost_rel_dist);
  const double angle = rng.Uniform(-sim::kPi, sim::kPi);
  s.ball.pos = sim::Vec2::Polar(touch + rel * type.kickable_margin, body + angle);
  for (int draw = 0;; ++draw) {
    if (draw == kMaxStartDraws) {
      ThrowNoStartState(
          "kick", "start state",
          "the ball, up to start_ball_speed = " + StartNumber(settings_.start_ball_speed) +
              " m/cycle fast, must stay within [" + StartNumber(settings_.body_rel_dist) + ", " +
              StartNumber(settings_.lost_rel_dist) +
              "] x kickable_margin = " + StartNumber(type.kickable_margin) +
              " m of the touching distance " + StartNumber(touch) + " m next cycle");
    }
    const sim::Vec2 v{rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0)};
    if (v.R2() > 1.0) continue;
    s.ball.vel = v * settings_.start_ball_speed;
    KickState next = s;
    next.ball.pos = s.ball.pos + s.ball.vel;
    const double r = RelativeDistance(next);
    if (r >= settings_.body_rel_dist && r <= settings_.lost_rel_dist) break;
  }
  return s;
}

double KickMdp::RelativeDistance(const State& s) const {
  const sim::PlayerType& type = s.player.type;
  const double d = (s.ball.pos - s.player.pos).R();
  return (d - type.player_size - params_.ball_size) / type.kickable_margin;
}

bool KickMdp::IsSuccess(const State& s, sim::Vec2 u) const {
  // The speed window, by |u|^2 outside the thresholds' margins (SetSpeedWindow) and by the
  // exact test inside them.
  const double u2 = u.R2();
  if (u2 < out_lo2_ || u2 > out_hi2_) return false;
  if (!(u2 >= in_lo2_ && u2 <= in_hi2_) &&
      std::fabs(u.R() - settings_.target_speed) > settings_.speed_tolerance) {
    return false;
  }
  // |angle(u)| <= tolerance, decided by |u.y| / u.x against tan(tolerance) where that is
  // certain (a relative margin of 1e-9, far beyond the rounding of atan2 and tan), by atan2
  // itself only in the margin: the same answer as the atan2 test, mostly without the atan2.
  const double ay = std::fabs(u.y);
  const bool inside = u.x > 0.0 && ay <= tan_inside_ * u.x;
  if (!inside) {
    if (ay > tan_outside_ * u.x) return false;
    if (std::fabs(u.Th()) > sim::Deg2Rad(settings_.angle_tolerance_deg)) return false;
  }
  const double clear = s.player.type.player_size + params_.ball_size + settings_.clear_margin;
  for (int k = 0; k < settings_.clear_cycles; ++k) {
    const sim::Vec2 b = s.ball.pos + u * speed_decay_sums_[k];
    const sim::Vec2 p = s.player.pos + s.player.vel * player_decay_sums_[k];
    if ((b - p).R2() <= clear * clear) return false;
  }
  return true;
}

void KickMdp::Transition(const State& s, const sim::Command& c, bool noise, uint64_t seed,
                         State* out) const {
  ApplyMoveCycle(*this, s, c, noise, seed, out);
}

MoveCycle KickMdp::Cycle(const State& s, const sim::Command& command) const {
  return OnePlayerCycle(s.player, s.ball, s.t, command);
}

void KickMdp::Observe(const State& s, const sim::Command& command, const sim::WorldState& after,
                      const sim::StepEvents& events, bool noise, State* out) const {
  out->ball = after.ball;
  out->player = after.players[0];
  Finish(s, sim::KickModelOf(params_, s.player, s.ball), command, events, noise, out);
}

void KickMdp::Successors(const State& s, int first, int count, State* out) const {
  // The grid's commands in place; a range reaching the exact final kick reads the calling
  // thread's copy of the grid, whose last slot takes this state's exact kick.
  assert(first >= 0 && count >= 0 && first + count <= NumActions());
  std::span<const sim::Command> commands;
  if (first + count <= kKickNumActions) {
    commands = std::span<const sim::Command>(GridCommands().data() + first, count);
  } else {
    thread_local std::vector<sim::Command> buffer;
    if (buffer.empty()) {
      buffer.assign(GridCommands().begin(), GridCommands().end());
      buffer.emplace_back();
    }
    buffer[kKickExactAction] = ActionCommand(s, kKickExactAction);
    commands = std::span<const sim::Command>(buffer.data() + first, count);
  }
  const sim::ModelBatch& batch =
      MoveModelSuccessors(params_, s.player, nullptr, s.ball, s.t, commands);
  const sim::KickModel kick = sim::KickModelOf(params_, s.player, s.ball);
  for (int i = 0; i < count; ++i) {
    out[i].ball = batch.BallOf(i);
    batch.Actor(i, &out[i].player);
    Finish(s, kick, commands[i], batch.Events(i), false, &out[i]);
  }
}

void KickMdp::Finish(const State& s, const sim::KickModel& kick, const sim::Command& c,
                     const sim::StepEvents& ev, bool noise, State* out) const {
  out->t = s.t + 1;
  out->kicked = ev.kicks > 0;
  out->u = ev.ball_vel_after_accel;
  out->success_observed = false;
  out->success_cost = 0.0;
  out->kick_noise = out->kicked ? KickNoiseRadius(s, kick, c) : 0.0;
  if (out->kicked && IsSuccess(s, out->u)) {
    out->terminal = rl::Terminal::kSuccess;
    out->success_observed = IsSuccess(s, out->ball.vel / params_.ball_decay);
    if (!noise) out->success_cost = 1.0 - KickSuccessProbability(s, c);
    return;
  }
  const double r = RelativeDistance(*out);
  out->terminal = (r > settings_.lost_rel_dist || r < settings_.body_rel_dist)
                      ? rl::Terminal::kFailure
                      : rl::Terminal::kNone;
  out->failure_risk = 0.0;
  if (!noise && out->terminal == rl::Terminal::kNone && settings_.failure_risk) {
    out->failure_risk = NoisyFailureRisk(*out, out->kick_noise, params_.ball_rand * out->u.R());
  }
}

double KickMdp::NoisyFailureRisk(const State& next, double kick_noise, double motion_noise) const {
  const sim::PlayerType& type = next.player.type;
  const double touch = type.player_size + params_.ball_size;
  const double d_lo = touch + settings_.body_rel_dist * type.kickable_margin;
  const double d_hi = touch + settings_.lost_rel_dist * type.kickable_margin;
  const sim::Vec2 rel = next.ball.pos - next.player.pos;
  const double d = rel.R();
  const double reach = kick_noise + motion_noise;
  if (d - reach >= d_lo && d + reach <= d_hi) return 0.0;
  // The noise moves the ball's position by the kick's noise plus the motion noise (both are
  // added to the velocity before the ball moves); the player's position is unaffected.
  const int fails = NoisePairPointsOutsideRing(rel.x, rel.y, kick_noise, motion_noise, d_lo, d_hi);
  return static_cast<double>(fails) / kNoisePairPoints;
}

double KickMdp::ValueBound(const State& s) const {
  if (!settings_.exact_kick_bound) return 1.0;
  if (s.player.type.kick_rand > 0.0 && !settings_.bound_with_kick_noise) return 1.0;
  // Only with a margin: the real state will differ from this model state by the motion noise of
  // the step that leads here, and the final kick is then re-aimed from the real state.
  const auto exact = ExactFinalKick(s);
  if (!exact || exact->second > settings_.bound_power_fraction * params_.maxpower) return 1.0;
  if (RelativeDistance(s) > settings_.bound_max_rel_dist) return 1.0;
  if (!IsSuccess(s, sim::Vec2{settings_.target_speed, 0.0})) return 1.0;
  return 1.0 - KickSuccessProbability(s, exact->first, 4);
}

double KickMdp::KickNoiseRadius(const State& s, const sim::Command& kick) const {
  return KickNoiseRadius(s, sim::KickModelOf(params_, s.player, s.ball), kick);
}

double KickMdp::KickNoiseRadius(const State& s, const sim::KickModel& k,
                                const sim::Command& kick) const {
  if (kick.type != sim::CommandType::kKick || s.player.type.kick_rand <= 0.0) return 0.0;
  if (!k.kickable) return 0.0;
  const double power = std::clamp(kick.power, params_.minpower, params_.maxpower);
  return std::fabs(k.NoiseMax(s.player.type.kick_rand, power, params_.maxpower));
}

double KickMdp::KickSuccessProbability(const State& s, const sim::Command& kick, int radii) const {
  if (kick.type != sim::CommandType::kKick || s.player.type.kick_rand <= 0.0) return 1.0;
  const sim::Params& p = params_;
  const sim::KickModel k = sim::KickModelOf(p, s.player, s.ball);
  if (!k.kickable) return 0.0;
  const double max_rand = KickNoiseRadius(s, kick);
  const double power = std::clamp(kick.power, p.minpower, p.maxpower);
  const double dir = sim::Deg2Rad(std::clamp(kick.dir, p.minmoment, p.maxmoment));
  const sim::Vec2 a0 = sim::Vec2::Polar(k.Accel(s.player.type, power), dir + s.player.body);
  const double lo = std::max(0.0, settings_.target_speed - settings_.speed_tolerance);
  const double hi = settings_.target_speed + settings_.speed_tolerance;
  const double tan_max = std::tan(sim::Deg2Rad(settings_.angle_tolerance_deg));
  const QuadratureAngles& table = PolarQuadratureAngles();
  int hits = 0;
  for (int i = 0; i < radii; ++i) {
    const double r = max_rand * (i + 0.5) / radii;
    for (int j = 0; j < kQuadratureAngles; ++j) {
      sim::Vec2 a = a0 + sim::Vec2{r * table.c[j], r * table.s[j]};
      const double am = a.R();
      if (am > p.ball_accel_max) a *= p.ball_accel_max / am;
      sim::Vec2 u = s.ball.vel + a;
      const double um = u.R();
      if (um > p.ball_speed_max) u *= p.ball_speed_max / um;
      const double speed = u.R();
      if (speed >= lo && speed <= hi && u.x > 0.0 && std::fabs(u.y) <= tan_max * u.x &&
          IsSuccess(s, u)) {
        ++hits;
      }
    }
  }
  return static_cast<double>(hits) / (radii * kQuadratureAngles);
}

std::optional<std::pair<sim::Command, double>> KickMdp::ExactFinalKick(const State& s) const {
  const sim::KickModel k = sim::KickModelOf(params_, s.player, s.ball);
  if (!k.kickable) return std::nullopt;
  const sim::Vec2 a = sim::Vec2{settings_.target_speed, 0.0} - s.ball.vel;
  if (a.R() > params_.ball_accel_max) return std::nullopt;
  const double per_power = k.Accel(s.player.type, 1.0);
  if (per_power <= 0.0) return std::nullopt;
  const double power = a.R() / per_power;
  const double dir = sim::Rad2Deg(sim::NormalizeAngle(a.Th() - s.player.body));
  return std::make_pair(sim::Command::Kick(std::min(power, params_.maxpower), dir), power);
}

sim::Command KickMdp::ActionCommand(const State& s, int action) const {
  if (action < kKickNumActions) return KickActionCommand(action);
  const auto exact = ExactFinalKick(s);
  // Without an exact kick the action is a kick of power 0: it keeps the ball untouched.
  return exact ? exact->first : sim::Command::Kick(0.0, 0.0);
}

void KickMdp::Successor(const State& s, int action, State* out) const {
  Transition(s, ActionCommand(s, action), false, 0, out);
}

void KickMdp::Step(const State& s, int action, rl::Rng* rng, State* out) const {
  Transition(s, ActionCommand(s, action), true, rng->NextU64(), out);
}

void KickMdp::Apply(const State& s, const sim::Command& command, bool noise, uint64_t noise_seed,
                    State* out) const {
  Transition(s, command, noise, noise_seed, out);
}

void KickMdp::Features(const State& s, double* out) const {
  sim::Vec2 rel = s.ball.pos - s.player.pos;
  sim::Vec2 vel = s.ball.vel;
  if (settings_.encoding == KickEncoding::kK5) {
    // Target frame = world frame. phi = body - (target + 180); mirror y when phi < 0.
    double phi = sim::NormalizeAngle(s.player.body - sim::kPi);
    if (phi < 0.0) {
      rel.y = -rel.y;
      vel.y = -vel.y;
      phi = -phi;
    }
    out[0] = rel.x;
    out[1] = rel.y;
    out[2] = vel.x;
    out[3] = vel.y;
    out[4] = phi;
    return;
  }
  // K4: body frame; mirror so that the target direction relative to the body is >= 0.
  const double body = s.player.body;
  rel = rel.Rotated(-body);
  vel = vel.Rotated(-body);
  if (sim::NormalizeAngle(-body) < 0.0) {
    rel.y = -rel.y;
    vel.y = -vel.y;
  }
  out[0] = rel.x;
  out[1] = rel.y;
  out[2] = vel.x;
  out[3] = vel.y;
}

int KickMdp::NetIndex(const State& s) const {
  if (settings_.encoding == KickEncoding::kK5) return 0;
  const double tau = std::fabs(sim::NormalizeAngle(-s.player.body));  // target rel. body
  const int sector = static_cast<int>(tau / sim::Deg2Rad(20.0));
  return sector < kK4Sectors ? sector : kK4Sectors - 1;
}

std::vector<std::string> KickMdp::FeatureNames() const {
  if (settings_.encoding == KickEncoding::kK5) {
    return {"ball_x_target", "ball_y_target", "ball_vx_target", "ball_vy_target",
            "abs_body_minus_target_plus_180"};
  }
  return {"ball_x_body", "ball_y_body", "ball_vx_body", "ball_vy_body"};
}

std::vector<double> KickMdp::InputScales() const {
  std::vector<double> scales;
  for (const std::string& name : FeatureNames()) {
    if (name.find("_vx") != std::string::npos || name.find("_vy") != std::string::npos) {
      scales.push_back(0.5);  // velocity, m/cycle
    } else if (name.rfind("abs_", 0) == 0 || name.find("angle") != std::string::npos) {
      scales.push_back(1.0 / sim::kPi);  // angle in [0, pi] rad
    } else {
      scales.push_back(1.0);  // position, m
    }
  }
  return scales;
}

std::optional<sim::Command> KickMdp::Shortcut(const State& s, double* cost) const {
  return Shortcut(s, nullptr, cost);
}

std::optional<sim::Command> KickMdp::Shortcut(const State& s, const State* successors,
                                              double* cost) const {
  const auto exact = ExactFinalKick(s);
  if (!exact || exact->second > params_.maxpower) return std::nullopt;
  // An executable exact kick is action 536's command itself (its power needs no cap), so that
  // action's model successor is the quick win's.
  State next;
  const State* after = &next;
  if (successors != nullptr && settings_.exact_final_kick) {
    after = &successors[kKickExactAction];
  } else {
    Apply(s, exact->first, false, 0, &next);
  }
  if (after->terminal != rl::Terminal::kSuccess) return std::nullopt;
  if (cost) *cost = after->success_cost;
  return exact->first;
}

sim::WorldState KickMdp::ToWorld(const State& s) const {
  sim::WorldState w = sim::MakeWorld(params_, 0);
  w.num_players = 1;
  w.players[0] = s.player;
  w.ball = s.ball;
  w.time = s.t;
  return w;
}

}  // namespace stormer::skills
