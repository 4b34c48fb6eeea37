// The hold-ball MDP; see hold_ball_mdp.h.
#include "skills/hold_ball/hold_ball_mdp.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "libsim/geometry.h"
#include "libsim/step.h"
#include "skills/common/move_world.h"
#include "skills/common/noise_quadrature.h"
#include "skills/common/start_sampler.h"
#include "skills/kick/kick_mdp.h"

namespace stormer::skills {
namespace {

constexpr uint64_t kResetStream = 0x484F4C44;  // "HOLD"

}  // namespace

HoldBallMdp::HoldBallMdp(const sim::Params& params, const HoldBallMdpSettings& settings)
    : params_(params), settings_(settings) {}

double HoldBallMdp::KickableRadius(const sim::Player& p) const {
  return p.type.player_size + params_.ball_size + p.type.kickable_margin;
}

bool HoldBallMdp::Lost(sim::Vec2 ball, const sim::Player& player,
                       const sim::Player& opponent) const {
  return (ball - player.pos).R() > KickableRadius(player) ||
         (ball - opponent.pos).R() <= KickableRadius(opponent);
}

HoldBallState HoldBallMdp::Reset(uint64_t seed) const {
  rl::Rng rng(seed, kResetStream);
  HoldBallState s;
  s.player = StartPlayer(params_, sim::Side::kLeft, rng.Uniform(-sim::kPi, sim::kPi));
  s.opponent = StartPlayer(params_, sim::Side::kRight, rng.Uniform(-sim::kPi, sim::kPi));
  const sim::PlayerType& type = s.player.type;
  const double touch = type.player_size + params_.ball_size;
  for (int draw = 0;; ++draw) {
    if (draw == kMaxStartDraws) {
      ThrowNoStartState("hold-ball", "start state",
                        "the ball within [" + StartNumber(settings_.start_rel_dist_min) + ", " +
                            StartNumber(settings_.start_rel_dist_max) +
                            "] x kickable_margin = " + StartNumber(type.kickable_margin) +
                            " m of the holder's touching distance " + StartNumber(touch) +
                            " m must lie farther than the opponent's kickable radius " +
                            StartNumber(KickableRadius(s.opponent)) + " m + start_opp_clearance " +
                            StartNumber(settings_.start_opp_clearance) + " m from an opponent " +
                            StartNumber(settings_.start_opp_dist_min) + " to " +
                            StartNumber(settings_.start_opp_dist_max) + " m away");
    }
    const double rel = rng.Uniform(settings_.start_rel_dist_min, settings_.start_rel_dist_max);
    s.ball.pos =
        sim::Vec2::Polar(touch + rel * type.kickable_margin, rng.Uniform(-sim::kPi, sim::kPi));
    const double d = rng.Uniform(settings_.start_opp_dist_min, settings_.start_opp_dist_max);
    s.opponent.pos = sim::Vec2::Polar(d, rng.Uniform(-sim::kPi, sim::kPi));
    if ((s.ball.pos - s.opponent.pos).R() >
        KickableRadius(s.opponent) + settings_.start_opp_clearance) {
      break;
    }
  }
  return s;
}

sim::Command HoldBallMdp::KickForDeparture(const State& s, sim::Vec2 u) const {
  const sim::KickModel k = sim::KickModelOf(params_, s.player, s.ball);
  const double per_power = k.kickable ? k.Accel(s.player.type, 1.0) : 0.0;
  if (per_power <= 0.0) return sim::Command::Kick(0.0, 0.0);
  const sim::Vec2 a = u - s.ball.vel;
  const double power =
      std::min({a.R() / per_power, params_.maxpower, params_.ball_accel_max / per_power});
  const double dir = a.R2() > 0.0 ? sim::Rad2Deg(sim::NormalizeAngle(a.Th() - s.player.body)) : 0.0;
  return sim::Command::Kick(power, dir);
}

sim::Command HoldBallMdp::ActionCommand(const State& s, int action) const {
  if (action < kHoldBallGridActions) return KickActionCommand(action);
  const int exact = action - FirstExactAction();
  if (exact < 0) return sim::Command::Dash(action == kHoldBallGridActions ? 50.0 : 100.0);
  if (exact == 0) return KickForDeparture(s, {0.0, 0.0});
  // Place the ball away from the opponent: radius 0.6 / 0.85 m, offsets 0 / +40 / -40 deg.
  const sim::Vec2 me = s.player.pos + s.player.vel;
  const sim::Vec2 opp = s.opponent.pos + s.opponent.vel;
  const sim::Vec2 away = me - opp;
  const double base = away.R2() > 0.0 ? away.Th() : 0.0;
  const double radius = exact <= 3 ? 0.6 : 0.85;
  const double offsets[3] = {0.0, sim::Deg2Rad(40.0), sim::Deg2Rad(-40.0)};
  const sim::Vec2 point = me + sim::Vec2::Polar(radius, base + offsets[(exact - 1) % 3]);
  return KickForDeparture(s, point - s.ball.pos);
}

void HoldBallMdp::Apply(const State& s, const sim::Command& command, bool noise,
                        uint64_t noise_seed, State* out) const {
  ApplyMoveCycle(*this, s, command, noise, noise_seed, out);
}

MoveCycle HoldBallMdp::Cycle(const State& s, const sim::Command& command) const {
  MoveCycle cycle{
      .player = &s.player,
      .second = &s.opponent,
      .ball = s.ball,
      .t = s.t,
      .commands = {command, ChaserCommand(params_, s.opponent, s.ball, settings_.chaser)},
      .num_commands = 2};
  return cycle;
}

void HoldBallMdp::Observe(const State& s, const sim::Command& command, const sim::WorldState& after,
                          const sim::StepEvents&, bool noise, State* out) const {
  out->ball = after.ball;
  out->player = after.players[0];
  out->opponent = after.players[1];
  Finish(s, sim::KickModelOf(params_, s.player, s.ball), command, noise, out);
}

void HoldBallMdp::Successors(const State& s, int first, int count, State* out) const {
  const std::span<sim::Command> commands = MoveCommandBuffer(count);
  for (int i = 0; i < count; ++i) commands[i] = ActionCommand(s, first + i);
  const sim::Command chaser = ChaserCommand(params_, s.opponent, s.ball, settings_.chaser);
  const sim::ModelBatch& batch =
      MoveModelSuccessors(params_, s.player, &s.opponent, s.ball, s.t, commands, &chaser);
  const sim::KickModel kick = sim::KickModelOf(params_, s.player, s.ball);
  for (int i = 0; i < count; ++i) {
    out[i].ball = batch.BallOf(i);
    batch.Actor(i, &out[i].player);
    batch.PlayerOf(i, 1, &out[i].opponent);
    Finish(s, kick, commands[i], false, &out[i]);
  }
}

void HoldBallMdp::Finish(const State& s, const sim::KickModel& kick, const sim::Command& command,
                         bool noise, State* out) const {
  out->t = s.t + 1;
  out->failure_risk = 0.0;
  if (Lost(out->ball.pos, out->player, out->opponent)) {
    out->terminal = rl::Terminal::kFailure;
  } else {
    out->terminal = out->t >= settings_.max_steps ? rl::Terminal::kSuccess : rl::Terminal::kNone;
    // Also the last step: a model successor that survives to t_max is S+ only if the noise of
    // that step does not lose the ball (without this the final command gambles: measured, 28 of
    // 68 failures on 200 starts came on the last step).
    if (!noise && settings_.failure_risk) PriceNoise(s, kick, command, out);
  }
}

void HoldBallMdp::PriceNoise(const State& s, const sim::KickModel& k, const sim::Command& c,
                             State* next) const {
  double kick_noise = 0.0;
  if (c.type == sim::CommandType::kKick && s.player.type.kick_rand > 0.0) {
    if (k.kickable) {
      const double power = std::clamp(c.power, params_.minpower, params_.maxpower);
      kick_noise = std::fabs(k.NoiseMax(s.player.type.kick_rand, power, params_.maxpower));
    }
  }
  const double motion_noise = params_.ball_rand * next->ball.vel.R() / params_.ball_decay;
  // The players' own motion noise (player_rand |v| on the post-dash velocity) moves the centres
  // of the two kickable discs; with player_noise_risk it is priced too.
  const double decay = next->player.type.player_decay;
  const double me_noise =
      settings_.player_noise_risk ? params_.player_rand * next->player.vel.R() / decay : 0.0;
  const double opp_noise =
      settings_.player_noise_risk
          ? params_.player_rand * next->opponent.vel.R() / next->opponent.type.player_decay
          : 0.0;
  const double ball_noise = kick_noise + motion_noise;
  const double d_me = (next->ball.pos - next->player.pos).R();
  const double d_opp = (next->ball.pos - next->opponent.pos).R();
  if (d_me + ball_noise + me_noise <= KickableRadius(next->player) &&
      d_opp - ball_noise - opp_noise > KickableRadius(next->opponent)) {
    return;
  }
  // 64 points of two discs: the ball's offset (kick and motion noise as one disc of the summed
  // radius when players are priced, else the two discs) and a player's offset.
  const NoisePairTable& t = NoisePairPoints();
  int fails = 0;
  for (int j = 0; j < kNoisePairPoints; ++j) {
    sim::Vec2 ob, op;
    if (settings_.player_noise_risk) {
      ob = {ball_noise * t.kx[j], ball_noise * t.ky[j]};
      op = {t.mx[j], t.my[j]};
    } else {
      ob = {kick_noise * t.kx[j] + motion_noise * t.mx[j],
            kick_noise * t.ky[j] + motion_noise * t.my[j]};
    }
    const sim::Vec2 b = next->ball.pos + ob;
    const bool lost =
        (b - (next->player.pos + op * me_noise)).R() > KickableRadius(next->player) ||
        (b - (next->opponent.pos + op * opp_noise)).R() <= KickableRadius(next->opponent);
    if (lost) ++fails;
  }
  next->failure_risk = static_cast<double>(fails) / kNoisePairPoints;
}

void HoldBallMdp::Successor(const State& s, int action, State* out) const {
  Apply(s, ActionCommand(s, action), false, 0, out);
}

void HoldBallMdp::Step(const State& s, int action, rl::Rng* rng, State* out) const {
  Apply(s, ActionCommand(s, action), true, rng->NextU64(), out);
}

void HoldBallMdp::Features(const State& s, double* out) const {
  const double body = s.player.body;
  sim::Vec2 ball = (s.ball.pos - s.player.pos).Rotated(-body);
  sim::Vec2 ball_vel = s.ball.vel.Rotated(-body);
  sim::Vec2 opp = (s.opponent.pos - s.player.pos).Rotated(-body);
  sim::Vec2 opp_vel = s.opponent.vel.Rotated(-body);
  const bool mirror = opp.y < 0.0;
  if (mirror) {
    ball.y = -ball.y;
    ball_vel.y = -ball_vel.y;
    opp.y = -opp.y;
    opp_vel.y = -opp_vel.y;
  }
  out[0] = ball.x;
  out[1] = ball.y;
  out[2] = ball_vel.x;
  out[3] = ball_vel.y;
  out[4] = opp.x;
  out[5] = opp.y;
  out[6] = opp_vel.x;
  out[7] = opp_vel.y;
  out[8] = static_cast<double>(settings_.max_steps - s.t) / settings_.max_steps;
  if (settings_.opponent_body) {
    const double rel = sim::NormalizeAngle(s.opponent.body - body);
    out[9] = std::cos(rel);
    out[10] = mirror ? -std::sin(rel) : std::sin(rel);
  }
}

std::vector<std::string> HoldBallMdp::FeatureNames() const {
  std::vector<std::string> names = {"ball_x_body",  "ball_y_body", "ball_vx_body",
                                    "ball_vy_body", "opp_x_body",  "opp_y_body",
                                    "opp_vx_body",  "opp_vy_body", "remaining_time"};
  if (settings_.opponent_body) {
    names.push_back("opp_body_cos");
    names.push_back("opp_body_sin");
  }
  return names;
}

std::vector<double> HoldBallMdp::InputScales() const {
  std::vector<double> scales = {1.0, 1.0, 0.5, 0.5, 0.2, 0.2, 1.0, 1.0, 1.0};
  if (settings_.opponent_body) scales.insert(scales.end(), {1.0, 1.0});
  return scales;
}

sim::WorldState HoldBallMdp::ToWorld(const State& s) const {
  sim::WorldState w = sim::MakeWorld(params_, 0);
  w.num_players = 2;
  w.players[0] = s.player;
  w.players[1] = s.opponent;
  w.ball = s.ball;
  w.time = s.t;
  return w;
}

}  // namespace stormer::skills
