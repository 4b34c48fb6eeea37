// The intercept MDP; see intercept_mdp.h.
#include "skills/intercept/intercept_mdp.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "libsim/geometry.h"
#include "libsim/step.h"
#include "skills/common/move_world.h"
#include "skills/intercept/intercept_analytic.h"

namespace stormer::skills {
namespace {

constexpr uint64_t kResetStream = 0x494E5443;  // "INTC"

}  // namespace

sim::Command InterceptActionCommand(int a) {
  if (a < kInterceptNumTurns) {
    double moment = -180.0 + 5.0 * a;
    if (a == 0) moment = -179.99;
    if (a == kInterceptNumTurns - 1) moment = 179.99;
    return sim::Command::Turn(moment);
  }
  return sim::Command::Dash(40.0 + 20.0 * (a - kInterceptNumTurns));
}

InterceptMdp::InterceptMdp(const sim::Params& params, const InterceptMdpSettings& settings)
    : params_(params), settings_(settings) {}

InterceptState InterceptMdp::Reset(uint64_t seed) const {
  rl::Rng rng(seed, kResetStream);
  const InterceptMdpSettings& c = settings_;
  sim::Vec2 pos{rng.Uniform(-c.start_half_side, c.start_half_side),
                rng.Uniform(-c.start_half_side, c.start_half_side)};
  const double body = rng.Uniform(0.0, sim::kPi);
  sim::Vec2 vel{rng.Uniform(-c.start_speed_max, c.start_speed_max),
                rng.Uniform(-c.start_speed_max, c.start_speed_max)};
  const double align = sim::Deg2Rad(rng.Uniform(-c.start_align_deg, c.start_align_deg));
  const double ball_speed = rng.Uniform(0.0, c.v_range);
  const bool easy = rng.Bernoulli(c.easy_probability);
  const double speed = vel.R();
  if (speed > c.start_speed_max) vel *= c.start_speed_max / speed;
  if (vel.R() > c.start_align_speed) vel = sim::Vec2::Polar(vel.R(), body + align);
  // Pushed out radially (the ball is at the origin); a player exactly on the ball goes to +x.
  const double d = pos.R();
  const sim::Vec2 dir = d > 0.0 ? pos / d : sim::Vec2{1.0, 0.0};
  if (d < c.start_min_distance || easy) pos = dir * c.start_min_distance;

  sim::WorldState w;
  w.AddPlayer(params_, sim::Side::kLeft, 1, pos, body);
  InterceptState s;
  s.player = w.players[0];
  s.player.vel = vel;
  s.ball.pos = {0.0, 0.0};
  s.ball.vel = {ball_speed, 0.0};
  s.t = 0;
  return s;
}

double InterceptMdp::SuccessRadius(const sim::Player& player) const {
  return player.type.player_size + params_.ball_size + player.type.kickable_margin -
         settings_.success_margin;
}

rl::Terminal InterceptMdp::Classify(const State& s) const {
  const double d2 = (s.ball.pos - s.player.pos).R2();
  const double r = SuccessRadius(s.player);
  if (d2 <= r * r) return rl::Terminal::kSuccess;
  if (d2 > settings_.lost_distance * settings_.lost_distance ||
      std::fabs(s.ball.pos.x) > settings_.pitch_half_length ||
      std::fabs(s.ball.pos.y) > settings_.pitch_half_width) {
    return rl::Terminal::kFailure;
  }
  return rl::Terminal::kNone;
}

double InterceptMdp::ValueBound(const State& s) const {
  if (!settings_.analytic_bound) return 1.0;
  const InterceptEstimate e =
      EstimateIntercept(params_, s.ball, s.player, SuccessRadius(s.player),
                        settings_.bound_aim_fraction, settings_.bound_max_cycles);
  if (!e.found) return 1.0;
  double t = e.cycles;
  if (settings_.fractional_bound) t = std::clamp(e.player_time, e.cycles - 1.0, 1.0 * e.cycles);
  return std::min(1.0, settings_.step_cost * std::max(0.0, t - 1.0));
}

std::optional<sim::Command> InterceptMdp::Shortcut(const State& s, double* cost) const {
  if (!settings_.controller_shortcut || !settings_.analytic_bound) return std::nullopt;
  const double r = SuccessRadius(s.player);
  const InterceptEstimate e = EstimateIntercept(
      params_, s.ball, s.player, r, settings_.bound_aim_fraction, settings_.bound_max_cycles);
  if (!e.found) return std::nullopt;
  const sim::Command c =
      InterceptCommandTowards(s.player, e.point, r, settings_.bound_aim_fraction);
  State next;
  Apply(s, c, false, 0, &next);
  const rl::Terminal t = Classify(next);
  if (cost) {
    *cost = t == rl::Terminal::kSuccess   ? 0.0
            : t == rl::Terminal::kFailure ? 1.0
                                          : settings_.step_cost + ValueBound(next);
  }
  return c;
}

void InterceptMdp::Apply(const State& s, const sim::Command& c, bool noise, uint64_t seed,
                         State* out) const {
  ApplyMoveCycle(*this, s, c, noise, seed, out);
}

MoveCycle InterceptMdp::Cycle(const State& s, const sim::Command& c) const {
  return OnePlayerCycle(s.player, s.ball, s.t, c);
}

void InterceptMdp::Observe(const State& s, const sim::Command&, const sim::WorldState& after,
                           const sim::StepEvents&, bool, State* out) const {
  out->ball = after.ball;
  out->player = after.players[0];
  out->t = s.t + 1;
}

void InterceptMdp::Successor(const State& s, int action, State* out) const {
  Apply(s, InterceptActionCommand(action), false, 0, out);
}

void InterceptMdp::Successors(const State& s, int first, int count, State* out) const {
  const std::span<sim::Command> commands = MoveCommandBuffer(count);
  for (int i = 0; i < count; ++i) commands[i] = InterceptActionCommand(first + i);
  const sim::ModelBatch& batch =
      MoveModelSuccessors(params_, s.player, nullptr, s.ball, s.t, commands);
  for (int i = 0; i < count; ++i) {
    out[i].ball = batch.BallOf(i);
    batch.Actor(i, &out[i].player);
    out[i].t = s.t + 1;
  }
}

void InterceptMdp::Step(const State& s, int action, rl::Rng* rng, State* out) const {
  Apply(s, InterceptActionCommand(action), true, rng->NextU64(), out);
}

void InterceptMdp::Features(const State& s, double* out) const {
  thread_local sim::TrigMemo trig;  // the candidates of a decision mostly share to_ball
  const sim::Vec2 to_ball = s.ball.pos - s.player.pos;
  const double dir = trig.Th(to_ball);  // direction player -> ball
  double rel = sim::NormalizeAngle(s.player.body - dir);
  // The frame whose x axis points from the ball to the player: direction dir + pi.
  sim::Vec2 pv = trig.Rotated(s.player.vel, -(dir + sim::kPi));
  sim::Vec2 bv = trig.Rotated(s.ball.vel, -(dir + sim::kPi));
  if (rel < 0.0) {
    rel = -rel;
    pv.y = -pv.y;
    bv.y = -bv.y;
  }
  out[0] = to_ball.R();
  out[1] = rel;
  out[2] = pv.x;
  out[3] = pv.y;
  out[4] = bv.x;
  out[5] = bv.y;
}

std::vector<std::string> InterceptMdp::FeatureNames() const {
  return {"ball_distance",        "abs_body_rel_ball_dir", "player_vx_ball_frame",
          "player_vy_ball_frame", "ball_vx_ball_frame",    "ball_vy_ball_frame"};
}

std::vector<double> InterceptMdp::InputScales() const { return {0.1, 0.5, 2.0, 2.0, 0.5, 0.5}; }

sim::WorldState InterceptMdp::ToWorld(const State& s) const {
  sim::WorldState w = sim::MakeWorld(params_, 0);
  w.num_players = 1;
  w.players[0] = s.player;
  w.ball = s.ball;
  w.time = s.t;
  return w;
}

}  // namespace stormer::skills
