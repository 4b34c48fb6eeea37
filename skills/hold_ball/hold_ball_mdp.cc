// The hold-ball MDP; see hold_ball_mdp.h.
#include "skills/hold_ball/hold_ball_mdp.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "libsim/geometry.h"
#include "libsim/step.h"
#include "skills/common/noise_quadrature.h"
#include "skills/kick/kick_mdp.h"

namespace stormer::skills {
namespace {

constexpr uint64_t kResetStream = 0x484F4C44;  // "HOLD"

sim::WorldState& ScratchWorld() {
  thread_local sim::WorldState world;
  return world;
}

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
  sim::WorldState w = sim::MakeWorld(params_, seed);
  w.AddPlayer(params_, sim::Side::kLeft, 1, {0.0, 0.0}, rng.Uniform(-sim::kPi, sim::kPi));
  w.AddPlayer(params_, sim::Side::kRight, 1, {0.0, 0.0}, rng.Uniform(-sim::kPi, sim::kPi));
  HoldBallState s;
  s.player = w.players[0];
  s.opponent = w.players[1];
  const sim::PlayerType& type = s.player.type;
  const double touch = type.player_size + params_.ball_size;
  for (;;) {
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

sim::Command HoldBallMdp::ActionCommand(const State& s, int action) const {
  (void)s;
  if (action < kHoldBallGridActions) return KickActionCommand(action);
  return sim::Command::Dash(action == kHoldBallGridActions ? 50.0 : 100.0);
}

void HoldBallMdp::Apply(const State& s, const sim::Command& command, bool noise,
                        uint64_t noise_seed, State* out) const {
  sim::WorldState& w = ScratchWorld();
  w.num_players = 2;
  w.players[0] = s.player;
  w.players[1] = s.opponent;
  w.ball = s.ball;
  w.mode = sim::PlayMode::kPlayOn;
  w.time = s.t;
  w.referee = sim::RefereeState{};
  w.wind = {};
  w.wind_rand = 0.0;
  if (noise) w.rng.Seed(noise_seed);
  const sim::Command commands[2] = {command,
                                    ChaserCommand(params_, s.opponent, s.ball, settings_.chaser)};
  sim::Step(params_, &w, std::span<const sim::Command>(commands, 2),
            {.noise = noise, .referee = false});
  out->ball = w.ball;
  out->player = w.players[0];
  out->opponent = w.players[1];
  out->t = s.t + 1;
  out->failure_risk = 0.0;
  if (Lost(out->ball.pos, out->player, out->opponent)) {
    out->terminal = rl::Terminal::kFailure;
  } else if (out->t >= settings_.max_steps) {
    out->terminal = rl::Terminal::kSuccess;
  } else {
    out->terminal = rl::Terminal::kNone;
    if (!noise && settings_.failure_risk) PriceNoise(s, command, out);
  }
}

void HoldBallMdp::PriceNoise(const State& s, const sim::Command& c, State* next) const {
  double kick_noise = 0.0;
  if (c.type == sim::CommandType::kKick && s.player.type.kick_rand > 0.0) {
    const sim::KickModel k = sim::KickModelOf(params_, s.player, s.ball);
    if (k.kickable) {
      const double power = std::clamp(c.power, params_.minpower, params_.maxpower);
      kick_noise = std::fabs(k.NoiseMax(s.player.type.kick_rand, power, params_.maxpower));
    }
  }
  const double motion_noise = params_.ball_rand * next->ball.vel.R() / params_.ball_decay;
  const double reach = kick_noise + motion_noise;
  const double d_me = (next->ball.pos - next->player.pos).R();
  const double d_opp = (next->ball.pos - next->opponent.pos).R();
  if (d_me + reach <= KickableRadius(next->player) &&
      d_opp - reach > KickableRadius(next->opponent)) {
    return;
  }
  const NoisePairTable& t = NoisePairPoints();
  int fails = 0;
  for (int j = 0; j < kNoisePairPoints; ++j) {
    const sim::Vec2 o{kick_noise * t.kx[j] + motion_noise * t.mx[j],
                      kick_noise * t.ky[j] + motion_noise * t.my[j]};
    if (Lost(next->ball.pos + o, next->player, next->opponent)) ++fails;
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
  if (opp.y < 0.0) {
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
}

std::vector<std::string> HoldBallMdp::FeatureNames() const {
  return {"ball_x_body", "ball_y_body", "ball_vx_body", "ball_vy_body",  "opp_x_body",
          "opp_y_body",  "opp_vx_body", "opp_vy_body",  "remaining_time"};
}

std::vector<double> HoldBallMdp::InputScales() const {
  return {1.0, 1.0, 0.5, 0.5, 0.2, 0.2, 1.0, 1.0, 1.0};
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
