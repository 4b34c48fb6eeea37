// WorldState construction, cheap copies, equality and hashing; see world_state.h.
#include "libsim/world_state.h"

#include <cstring>
#include <stdexcept>

namespace stormer::sim {
namespace {

// FNV-1a over raw bytes of trivially copyable values.
class Hasher {
 public:
  template <typename T>
  void Add(const T& v) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    for (unsigned char b : bytes) h_ = (h_ ^ b) * 0x100000001B3ULL;
  }
  void Add(const Vec2& v) {
    Add(v.x);
    Add(v.y);
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xCBF29CE484222325ULL;
};

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }
bool SameBits(const Vec2& a, const Vec2& b) { return SameBits(a.x, b.x) && SameBits(a.y, b.y); }

bool SamePlayer(const Player& a, const Player& b) {
  return a.side == b.side && a.unum == b.unum && a.goalie == b.goalie && a.type_id == b.type_id &&
         a.type == b.type && SameBits(a.pos, b.pos) && SameBits(a.vel, b.vel) &&
         SameBits(a.accel, b.accel) && SameBits(a.body, b.body) &&
         SameBits(a.body_pending, b.body_pending) && SameBits(a.neck, b.neck) &&
         SameBits(a.neck_pending, b.neck_pending) && SameBits(a.stamina, b.stamina) &&
         SameBits(a.effort, b.effort) && SameBits(a.recovery, b.recovery) &&
         SameBits(a.capacity, b.capacity) && a.tackle_cycles_left == b.tackle_cycles_left &&
         a.catch_ban_left == b.catch_ban_left && a.goalie_moves == b.goalie_moves &&
         a.state_bits == b.state_bits;
}

}  // namespace

WorldState& WorldState::operator=(const WorldState& o) {
  if (this == &o) return *this;
  ball = o.ball;
  num_players = o.num_players;
  for (int i = 0; i < o.num_players; ++i) players[i] = o.players[i];
  time = o.time;
  cycle = o.cycle;
  mode = o.mode;
  score_l = o.score_l;
  score_r = o.score_r;
  referee = o.referee;
  wind = o.wind;
  wind_rand = o.wind_rand;
  rng = o.rng;
  return *this;
}

int WorldState::AddPlayer(const Params& params, Side side, int unum, Vec2 pos, double body_rad) {
  if (num_players >= kMaxPlayers) throw std::length_error("WorldState::AddPlayer: 22 players");
  Player& p = players[num_players];
  p = Player{};
  p.side = side;
  p.unum = unum;
  p.type = DefaultPlayerType(params);
  p.pos = pos;
  p.body = body_rad;
  p.body_pending = body_rad;
  ResetStamina(params, &p);
  return num_players++;
}

bool WorldState::operator==(const WorldState& o) const {
  if (num_players != o.num_players || time != o.time || cycle != o.cycle || mode != o.mode ||
      score_l != o.score_l || score_r != o.score_r || !(rng == o.rng) || !SameBits(wind, o.wind) ||
      !SameBits(wind_rand, o.wind_rand)) {
    return false;
  }
  if (!SameBits(ball.pos, o.ball.pos) || !SameBits(ball.vel, o.ball.vel) ||
      !SameBits(ball.accel, o.ball.accel)) {
    return false;
  }
  const RefereeState& a = referee;
  const RefereeState& b = o.referee;
  if (!SameBits(a.prev_ball_pos, b.prev_ball_pos) || a.after_goal_cycles != b.after_goal_cycles ||
      a.restart_cycles != b.restart_cycles || a.last_toucher != b.last_toucher ||
      a.holder != b.holder || !SameBits(a.stuck_ref, b.stuck_ref) ||
      a.stuck_cycles != b.stuck_cycles) {
    return false;
  }
  for (int i = 0; i < num_players; ++i) {
    if (!SamePlayer(players[i], o.players[i])) return false;
  }
  return true;
}

WorldState MakeWorld(const Params& params, uint64_t seed) {
  WorldState s;
  s.rng.Seed(seed);
  s.mode = PlayMode::kPlayOn;
  if (params.wind_none) {
    s.wind = {};
    s.wind_rand = 0.0;
  } else if (params.wind_random) {
    const double force = s.rng.Uniform(0.0, 100.0);
    const double dir = s.rng.Uniform(-kPi, kPi);
    s.wind = Vec2::Polar(force, dir);
    s.wind_rand = s.rng.Uniform(0.0, 0.5);
  } else {
    s.wind = Vec2::Polar(params.wind_force, Deg2Rad(params.wind_dir));
    s.wind_rand = params.wind_rand;
  }
  return s;
}

void ResetStamina(const Params& params, Player* player) {
  player->stamina = params.stamina_max;
  player->recovery = params.recover_init;
  player->effort = player->type.effort_max;
  player->capacity = params.stamina_capacity;
}

uint64_t StateHash(const WorldState& s) {
  // Everything operator== compares, so that states that evolve differently hash differently.
  Hasher h;
  h.Add(s.ball.pos);
  h.Add(s.ball.vel);
  h.Add(s.ball.accel);
  h.Add(s.num_players);
  for (int i = 0; i < s.num_players; ++i) {
    const Player& p = s.players[i];
    h.Add(static_cast<int>(p.side));
    h.Add(p.unum);
    h.Add(p.goalie);
    h.Add(p.type_id);
    const PlayerType& t = p.type;
    for (double v : {t.player_speed_max, t.stamina_inc_max, t.player_decay, t.inertia_moment,
                     t.dash_power_rate, t.player_size, t.kickable_margin, t.kick_rand,
                     t.extra_stamina, t.effort_max, t.effort_min, t.kick_power_rate,
                     t.foul_detect_probability, t.catchable_area_l_stretch}) {
      h.Add(v);
    }
    h.Add(p.pos);
    h.Add(p.vel);
    h.Add(p.accel);
    h.Add(p.body);
    h.Add(p.body_pending);
    h.Add(p.neck);
    h.Add(p.neck_pending);
    h.Add(p.stamina);
    h.Add(p.effort);
    h.Add(p.recovery);
    h.Add(p.capacity);
    h.Add(p.tackle_cycles_left);
    h.Add(p.catch_ban_left);
    h.Add(p.goalie_moves);
    h.Add(p.state_bits);
  }
  h.Add(s.time);
  h.Add(s.cycle);
  h.Add(static_cast<int>(s.mode));
  h.Add(s.score_l);
  h.Add(s.score_r);
  h.Add(s.referee.prev_ball_pos);
  h.Add(s.referee.after_goal_cycles);
  h.Add(s.referee.restart_cycles);
  h.Add(s.referee.last_toucher);
  h.Add(s.referee.holder);
  h.Add(s.referee.stuck_ref);
  h.Add(s.referee.stuck_cycles);
  h.Add(s.wind);
  h.Add(s.wind_rand);
  for (int i = 0; i < 4; ++i) h.Add(s.rng.state()[i]);
  return h.value();
}

}  // namespace stormer::sim
