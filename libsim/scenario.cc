// Scene builders; see scenario.h.
#include "libsim/scenario.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stormer::sim {

WorldState Make1v0World(const Params& params, uint64_t seed) {
  WorldState s = MakeWorld(params, seed);
  s.AddPlayer(params, Side::kLeft, 1, {0.0, 0.0}, 0.0);
  s.ball.pos = {0.5, 0.0};
  s.referee.prev_ball_pos = s.ball.pos;
  return s;
}

WorldState Make2v2World(const Params& params, uint64_t seed) {
  // The draws do not depend on params, and most pass the rejection test below: the cap (that of
  // the start samplers, skills/common/start_sampler.h) only bounds the loop.
  constexpr int kMaxDraws = 100000;
  Rng draw(seed, 0x2B2);
  for (int tries = 0;; ++tries) {
    if (tries == kMaxDraws) {
      throw std::runtime_error("2v2 world start sampler: no start state in " +
                               std::to_string(kMaxDraws) +
                               " draws (players at least 2 m apart, only attacker 1 within 2 m "
                               "of the ball)");
    }
    WorldState s = MakeWorld(params, seed);
    const Vec2 a1{draw.Uniform(20.0, 30.0), draw.Uniform(-10.0, 10.0)};
    const double body = draw.Uniform(-kPi / 4, kPi / 4);
    s.AddPlayer(params, Side::kLeft, 1, a1, body);
    s.AddPlayer(params, Side::kLeft, 2, a1 + Vec2{draw.Uniform(-5.0, 5.0), draw.Uniform(5.0, 12.0)},
                body);
    s.AddPlayer(params, Side::kRight, 1, {draw.Uniform(36.0, 44.0), draw.Uniform(-6.0, 6.0)}, kPi);
    s.AddPlayer(params, Side::kRight, 2, {draw.Uniform(40.0, 48.0), draw.Uniform(-6.0, 6.0)}, kPi);
    s.ball.pos = a1 + Vec2::Polar(0.6, body);
    s.referee.prev_ball_pos = s.ball.pos;
    s.referee.stuck_ref = s.ball.pos;
    // Redraw until every two players are at least 2 m apart and only attacker 1 is near the ball.
    bool ok = true;
    for (int i = 0; i < s.num_players && ok; ++i) {
      if (i > 0 && (s.players[i].pos - s.ball.pos).R() < 2.0) ok = false;
      for (int j = i + 1; j < s.num_players && ok; ++j) {
        if ((s.players[i].pos - s.players[j].pos).R() < 2.0) ok = false;
      }
    }
    if (ok) return s;
  }
}

WorldState Make11v11World(const Params& params, uint64_t seed) {
  // The left team's formation (x < 0); the right team's is its mirror image.
  static constexpr Vec2 kFormation[11] = {
      {-50.0, 0.0},  {-36.0, -20.0}, {-38.0, -7.0}, {-38.0, 7.0},  {-36.0, 20.0}, {-20.0, -22.0},
      {-22.0, -7.0}, {-22.0, 7.0},   {-20.0, 22.0}, {-8.0, -10.0}, {-8.0, 10.0}};
  Rng draw(seed, 0xB11);
  WorldState s = MakeWorld(params, seed);
  s.mode = PlayMode::kBeforeKickOff;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const double sx = side == Side::kLeft ? 1.0 : -1.0;
    for (int k = 0; k < 11; ++k) {
      const Vec2 jitter{draw.Uniform(-2.0, 2.0), draw.Uniform(-2.0, 2.0)};
      const Vec2 pos = (kFormation[k] + jitter) * sx;
      const int i = s.AddPlayer(params, side, k + 1, pos, side == Side::kLeft ? 0.0 : kPi);
      s.players[i].goalie = k == 0;
    }
  }
  s.referee.prev_ball_pos = s.ball.pos;
  s.referee.stuck_ref = s.ball.pos;
  return s;
}

Command ChaseBallCommand(const Params& params, const WorldState& s, int i) {
  const Player& pl = s.players[i];
  const Vec2 to_ball = s.ball.pos - pl.pos;
  if (Kickable(params, s, i)) {
    const Vec2 goal{pl.side == Side::kLeft ? kPitchHalfLength : -kPitchHalfLength, 0.0};
    const double dir = NormalizeAngle((goal - s.ball.pos).Th() - pl.body);
    return Command::Kick(100.0, Rad2Deg(dir));
  }
  const double off = NormalizeAngle(to_ball.Th() - pl.body);
  if (std::fabs(off) > Deg2Rad(10.0)) return Command::Turn(Rad2Deg(off));
  return Command::Dash(100.0);
}

}  // namespace stormer::sim
