// The dribble MDP; see dribble_mdp.h.
#include "skills/dribble/dribble_mdp.h"

#include <cmath>
#include <span>

#include "libsim/step.h"
#include "skills/common/move_world.h"

namespace stormer::skills {
namespace {

constexpr uint64_t kResetStream = 0x44524942;  // "DRIB"

}  // namespace

sim::Command DribbleActionCommand(int a) {
  if (a < 4) return sim::Command::Dash(40.0 + 20.0 * a);
  if (a < 16) return sim::Command::Turn(-180.0 + 30.0 * (a - 4));
  const int k = a - 16;
  return sim::Command::Kick(10.0 * (k % 3 + 1), -180.0 + 15.0 * (k / 3));
}

DribbleMdp::DribbleMdp(const sim::Params& params, const DribbleMdpSettings& settings)
    : params_(params), settings_(settings) {}

double DribbleMdp::KickableRadius(const sim::Player& p) const {
  return p.type.player_size + params_.ball_size + p.type.kickable_margin;
}

DribbleState DribbleMdp::Reset(uint64_t seed) const {
  rl::Rng rng(seed, kResetStream);
  const double body_max = sim::Deg2Rad(settings_.start_body_max_deg);
  const double body = rng.Uniform(-body_max, body_max);
  DribbleState s;
  s.player = StartPlayer(params_, sim::Side::kLeft, body);
  s.player.vel = sim::Vec2::Polar(rng.Uniform(0.0, settings_.start_speed_max), body);
  s.target = {settings_.target_distance, 0.0};
  if (settings_.start_target_min < settings_.target_distance) {
    s.target.x = rng.Uniform(settings_.start_target_min, settings_.target_distance);
  }
  const sim::PlayerType& type = s.player.type;
  if (settings_.start_broad) {
    auto disc = [&rng](double r) {
      for (;;) {
        const sim::Vec2 v{rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0)};
        if (v.R2() <= 1.0) return v * r;
      }
    };
    s.player.body = rng.Uniform(-sim::kPi, sim::kPi);
    s.player.body_pending = s.player.body;
    s.player.vel = disc(std::min(1.0, type.player_speed_max));
    s.ball.pos = disc(settings_.start_broad_ball);
    s.ball.vel = disc(1.0);
    s.terminal = ClassifyWorld(s.ball, s.player, s.target);
    return s;
  }
  const double rel = rng.Uniform(settings_.start_rel_dist_min, settings_.start_rel_dist_max);
  s.ball.pos = sim::Vec2::Polar(type.player_size + params_.ball_size + rel * type.kickable_margin,
                                rng.Uniform(-sim::kPi, sim::kPi));
  return s;
}

sim::Command DribbleMdp::ActionCommand(const State& s, int action) const {
  (void)s;
  return DribbleActionCommand(action);
}

rl::Terminal DribbleMdp::ClassifyWorld(const sim::Ball& ball, const sim::Player& player,
                                       sim::Vec2 target) const {
  const double d = (ball.pos - player.pos).R();
  if (d > settings_.lost_distance || std::fabs(ball.pos.x) > sim::kPitchHalfLength ||
      std::fabs(ball.pos.y) > sim::kPitchHalfWidth) {
    return rl::Terminal::kFailure;
  }
  if ((player.pos - target).R() <= settings_.target_tolerance && d <= KickableRadius(player)) {
    return rl::Terminal::kSuccess;
  }
  return rl::Terminal::kNone;
}

void DribbleMdp::Apply(const State& s, const sim::Command& command, bool noise, uint64_t noise_seed,
                       State* out) const {
  ApplyMoveCycle(*this, s, command, noise, noise_seed, out);
}

MoveCycle DribbleMdp::Cycle(const State& s, const sim::Command& command) const {
  return OnePlayerCycle(s.player, s.ball, s.t, command);
}

void DribbleMdp::Observe(const State& s, const sim::Command&, const sim::WorldState& after,
                         const sim::StepEvents&, bool, State* out) const {
  out->ball = after.ball;
  out->player = after.players[0];
  out->target = s.target;
  out->t = s.t + 1;
  out->terminal = ClassifyWorld(out->ball, out->player, out->target);
}

void DribbleMdp::Successor(const State& s, int action, State* out) const {
  Apply(s, DribbleActionCommand(action), false, 0, out);
}

void DribbleMdp::Successors(const State& s, int first, int count, State* out) const {
  const std::span<sim::Command> commands = MoveCommandBuffer(count);
  for (int i = 0; i < count; ++i) commands[i] = DribbleActionCommand(first + i);
  const sim::ModelBatch& batch =
      MoveModelSuccessors(params_, s.player, nullptr, s.ball, s.t, commands);
  for (int i = 0; i < count; ++i) {
    State& next = out[i];
    next.ball = batch.BallOf(i);
    batch.Actor(i, &next.player);
    next.target = s.target;
    next.t = s.t + 1;
    next.terminal = ClassifyWorld(next.ball, next.player, next.target);
  }
}

void DribbleMdp::Step(const State& s, int action, rl::Rng* rng, State* out) const {
  Apply(s, DribbleActionCommand(action), true, rng->NextU64(), out);
}

void DribbleMdp::Features(const State& s, double* out) const {
  thread_local sim::TrigMemo trig;  // the candidates of a decision mostly share the frame
  const sim::Vec2 to = s.target - s.player.pos;
  const double frame = to.R2() > 0.0 ? trig.Th(to) : 0.0;
  double angle = sim::NormalizeAngle(frame - s.player.body);  // target relative to the body
  sim::Vec2 own = trig.Rotated(s.player.vel, -frame);
  sim::Vec2 ball = trig.Rotated(s.ball.pos - s.player.pos, -frame);
  sim::Vec2 ball_vel = trig.Rotated(s.ball.vel, -frame);
  if (angle < 0.0) {
    angle = -angle;
    own.y = -own.y;
    ball.y = -ball.y;
    ball_vel.y = -ball_vel.y;
  }
  out[0] = to.R();
  out[1] = angle;
  out[2] = own.x;
  out[3] = own.y;
  out[4] = ball.x;
  out[5] = ball.y;
  out[6] = ball_vel.x;
  out[7] = ball_vel.y;
}

std::vector<std::string> DribbleMdp::FeatureNames() const {
  return {"target_distance", "abs_target_angle_body", "own_vx_target",  "own_vy_target",
          "ball_x_target",   "ball_y_target",         "ball_vx_target", "ball_vy_target"};
}

std::vector<double> DribbleMdp::InputScales() const {
  return {0.1, 0.5, 2.0, 2.0, 1.0, 1.0, 1.0, 1.0};
}

sim::WorldState DribbleMdp::ToWorld(const State& s) const {
  sim::WorldState w = sim::MakeWorld(params_, 0);
  w.num_players = 1;
  w.players[0] = s.player;
  w.ball = s.ball;
  w.time = s.t;
  return w;
}

}  // namespace stormer::skills
