// The batch step; see batch_step.h.
//
// Every value the fast path computes is computed as Step computes it (libsim/step.cc): the same
// operands in the same order, the same clamps, the same shortcut conditions (the at-rest test,
// the forward-dash shortcut of the dash, the turn's and the noise's "range below 1e-10 draws
// nothing"), the same calls into libm. Vector lanes only ever do + - * / and sqrt, which IEEE
// rounds the same in a SIMD lane as in a scalar register (the build forbids contraction into
// FMA), compares and selects; every branch of Step becomes a select between the values both
// sides would have, so the lane of a world gets exactly the bits Step would.
//
// Layout: player slot k of world w is element k * n + w of each player array, so that a loop
// over worlds for one slot (and a loop over all players of all worlds) reads contiguous memory.
// The mutable arrays come in two banks: a cycle reads bank `cur` and writes bank `1 - cur` for
// every world, then worlds that leave the fast path are stepped by Step from bank `cur` (still
// untouched) into bank `1 - cur`, and the banks swap. What the fast path never changes (play
// mode, scores, tackle counters, the player types, ...) lives only in the per-world WorldState
// `cold`, which is also where the players' body-direction caches live: the fast path's dash asks
// the very Player object for Player::BodyUnit, so the cache behaves as it does under Step.
#include "libsim/batch_step.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace stormer::sim {

namespace {

constexpr double kPostX = kPitchHalfLength - kGoalPostRadius;  // post centre |x|, as Step's

static_assert(sizeof(Rng) == 4 * sizeof(uint64_t) && std::is_trivially_copyable_v<Rng>,
              "the batch keeps a world's generator as its four state words");

Rng RngOf(uint64_t a, uint64_t b, uint64_t c, uint64_t d) {
  return std::bit_cast<Rng>(std::array<uint64_t, 4>{a, b, c, d});
}

double Clamp(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }

// ---- Scalar helpers (Step's, for one world) -------------------------------------------------

// The server's polar noise by rejection from the unit disc, as Step draws it.
Vec2 PolarNoise(Rng* rng, double max_r) {
  const double m = std::fabs(max_r);
  if (m < 1e-10) return {};
  for (;;) {
    const double x = 2.0 * rng->Uniform01() - 1.0;
    const double y = 2.0 * rng->Uniform01() - 1.0;
    const double r2 = x * x + y * y;
    if (r2 >= 1.0) continue;
    const double k = m * std::sqrt(r2);
    return {k * x, k * y};
  }
}

double PlayerRand(const Params& p, bool left) {
  double r = p.player_rand;
  if (p.team_actuator_noise) r *= left ? p.prand_factor_l : p.prand_factor_r;
  return r;
}

double KickRand(const Params& p, bool left, double type_kick_rand) {
  double r = type_kick_rand;
  if (p.team_actuator_noise) r *= left ? p.kick_rand_factor_l : p.kick_rand_factor_r;
  return r;
}

double SlownessOnTop(const Params& p, bool left) {
  return left ? p.slowness_on_top_for_left_team : p.slowness_on_top_for_right_team;
}

struct Leg {
  bool active;
  double power;  // clamped dash power
  double dir;    // clamped and rounded direction, deg
};
struct Dash {
  Leg left, right;
};

Leg ClampLeg(const Params& p, const DashLeg& leg) {
  if (!leg.active) return {false, 0.0, 0.0};
  double dir = Clamp(leg.dir, p.min_dash_angle, p.max_dash_angle);
  if (dir != 0.0 && p.dash_angle_step > 1e-10) {
    dir = p.dash_angle_step * std::rint(dir / p.dash_angle_step);
  }
  return {true, Clamp(leg.power, p.min_dash_power, p.max_dash_power), dir};
}

double DirRate(const Params& p, double dir_deg) {
  const double a = std::fabs(dir_deg);
  double r;
  if (a <= 90.0) {
    r = p.side_dash_rate + (1.0 - p.side_dash_rate) * (1.0 - a / 90.0);
  } else {
    r = p.back_dash_rate - (p.back_dash_rate - p.side_dash_rate) * (1.0 - (a - 90.0) / 90.0);
  }
  return Clamp(r, 0.0, 1.0);
}

Vec2 LegDirection(Vec2 body_u, double body, double dir_deg) {
  return dir_deg == 0.0 ? body_u : Vec2::Polar(1.0, body + Deg2Rad(dir_deg));
}

bool FastCommand(const Command& c) {
  return c.type == CommandType::kNone || c.type == CommandType::kDash ||
         c.type == CommandType::kTurn || c.type == CommandType::kKick;
}

// ---- Vector helpers (one lane per world) ----------------------------------------------------

inline uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// One xoshiro256** output and state advance, as Rng::NextU64, for one lane. The multiplications
// by 5 and 9 are written as shifts and adds (the same numbers modulo 2^64) so that targets
// without a 64-bit vector multiply still vectorise them.
inline uint64_t NextU64(uint64_t& s0, uint64_t& s1, uint64_t& s2, uint64_t& s3) {
  const uint64_t m5 = (s1 << 2) + s1;
  const uint64_t r = Rotl(m5, 7);
  const uint64_t result = (r << 3) + r;
  const uint64_t t = s1 << 17;
  s2 ^= s0;
  s3 ^= s1;
  s1 ^= s2;
  s0 ^= s3;
  s2 ^= t;
  s3 = Rotl(s3, 45);
  return result;
}

// Rng::Uniform01 of 64 bits: static_cast<double>(bits >> 11) * 2^-53. The 53-bit integer is
// converted exactly in two halves through the 2^52 exponent trick (no 64-bit integer to double
// conversion in vector registers before AVX-512); the sum is exact, so is the scaling.
inline double Uniform01Of(uint64_t bits) {
  const uint64_t v = bits >> 11;
  const uint64_t hi = v >> 32;
  const uint64_t lo = v & 0xFFFFFFFFULL;
  const double dhi = std::bit_cast<double>(0x4330000000000000ULL | hi) - 0x1.0p52;
  const double dlo = std::bit_cast<double>(0x4330000000000000ULL | lo) - 0x1.0p52;
  return (dhi * 0x1.0p32 + dlo) * 0x1.0p-53;
}

}  // namespace

// ---- The arrays -----------------------------------------------------------------------------

struct WorldBatch::Impl {
  // The state a cycle changes (two banks).
  struct Bank {
    // Per world, [w].
    std::vector<double> bpx, bpy, bvx, bvy, bax, bay;  // ball
    std::vector<uint64_t> r0, r1, r2, r3;              // generator words
    std::vector<int> time, cycle, last_toucher;
    std::vector<int64_t> stuck_cycles;  // 64 bits: used beside doubles in a vectorised loop
    std::vector<double> prev_x, prev_y, stuck_x, stuck_y;  // referee memory
    // Per player slot, [k * n + w].
    std::vector<double> px, py, vx, vy, ax, ay, body, body_pending, neck, neck_pending, stamina,
        effort, recovery, capacity;
    std::vector<uint32_t> bits;
    std::vector<int> catch_ban;

    void Resize(int n, int np) {
      for (auto* v : {&bpx, &bpy, &bvx, &bvy, &bax, &bay, &prev_x, &prev_y, &stuck_x, &stuck_y}) {
        v->assign(n, 0.0);
      }
      for (auto* v : {&r0, &r1, &r2, &r3}) v->assign(n, 0);
      for (auto* v : {&time, &cycle, &last_toucher}) v->assign(n, 0);
      stuck_cycles.assign(n, 0);
      for (auto* v : {&px, &py, &vx, &vy, &ax, &ay, &body, &body_pending, &neck, &neck_pending,
                      &stamina, &effort, &recovery, &capacity}) {
        v->assign(static_cast<size_t>(n) * np, 0.0);
      }
      bits.assign(static_cast<size_t>(n) * np, 0);
      catch_ban.assign(static_cast<size_t>(n) * np, 0);
    }
  };

  int n = 0;   // worlds
  int np = 0;  // players per world
  Bank bank[2];
  int cur = 0;

  // Constant per player slot while a world is loaded, [k * n + w].
  std::vector<int64_t> left;        // side == left
  std::vector<uint32_t> base_bits;  // kStand, plus kGoalie for a goalie
  std::vector<double> size, decay, speed_max, inertia, dash_rate, extra_stamina, effort_min,
      effort_max, stamina_inc_max;

  // Per world.
  std::vector<uint8_t> steady;    // play_on, nobody holds the ball, no tackle lock
  std::vector<double> wind_rand;  // the world's wind noise
  std::vector<WorldState> cold;   // everything else (authoritative for what the arrays lack)

  // Scratch of one StepBatch call.
  // Lane flags are 64 bits wide, like the doubles beside them in the vectorised loops.
  std::vector<int64_t> ok;      // [w] on the fast path so far
  std::vector<int64_t> fail;    // [w] the fast path found an uncommon cycle
  std::vector<int64_t> retry;   // [w] the first noise draw of the current slot was rejected
  std::vector<double> noise_r;  // [w] the current slot's noise radius
  std::vector<int64_t> rest;    // [slot * n + w], slot 0 = ball, slot k + 1 = player k
  std::vector<int> kicks;       // [w]
  std::vector<uint8_t> accelerated;
  std::vector<double> vaa_x, vaa_y;  // [w] the ball's velocity after the accelerations

  Impl(int worlds, int players) : n(worlds), np(players) {
    bank[0].Resize(n, np);
    bank[1].Resize(n, np);
    const size_t m = static_cast<size_t>(n) * np;
    left.assign(m, 1);
    base_bits.assign(m, kStand);
    for (auto* v : {&size, &decay, &speed_max, &inertia, &dash_rate, &extra_stamina, &effort_min,
                    &effort_max, &stamina_inc_max}) {
      v->assign(m, 0.0);
    }
    steady.assign(n, 0);
    wind_rand.assign(n, 0.0);
    ok.assign(n, 0);
    fail.assign(n, 0);
    retry.assign(n, 0);
    noise_r.assign(n, 0.0);
    rest.assign(static_cast<size_t>(n) * (np + 1), 0);
    kicks.assign(n, 0);
    accelerated.assign(n, 0);
    vaa_x.assign(n, 0.0);
    vaa_y.assign(n, 0.0);
    WorldState blank;
    Params defaults;
    for (int k = 0; k < np; ++k) blank.AddPlayer(defaults, Side::kLeft, k + 1, {});
    cold.assign(n, blank);
    for (int w = 0; w < n; ++w) {
      ReadConstants(w, cold[w]);
      ReadHot(&bank[0], w, cold[w]);
      ReadHot(&bank[1], w, cold[w]);
    }
  }

  size_t J(int k, int w) const { return static_cast<size_t>(k) * n + w; }

  void ReadConstants(int w, const WorldState& s) {
    for (int k = 0; k < np; ++k) {
      const size_t j = J(k, w);
      const Player& pl = s.players[k];
      left[j] = pl.side == Side::kLeft ? 1 : 0;
      base_bits[j] = kStand | (pl.goalie ? kGoalie : 0u);
      size[j] = pl.type.player_size;
      decay[j] = pl.type.player_decay;
      speed_max[j] = pl.type.player_speed_max;
      inertia[j] = pl.type.inertia_moment;
      dash_rate[j] = pl.type.dash_power_rate;
      extra_stamina[j] = pl.type.extra_stamina;
      effort_min[j] = pl.type.effort_min;
      effort_max[j] = pl.type.effort_max;
      stamina_inc_max[j] = pl.type.stamina_inc_max;
    }
    wind_rand[w] = s.wind_rand;
  }

  // The arrays of world w in bank *b from s (and whether its cycles can be common ones).
  void ReadHot(Bank* b, int w, const WorldState& s) {
    b->bpx[w] = s.ball.pos.x;
    b->bpy[w] = s.ball.pos.y;
    b->bvx[w] = s.ball.vel.x;
    b->bvy[w] = s.ball.vel.y;
    b->bax[w] = s.ball.accel.x;
    b->bay[w] = s.ball.accel.y;
    const uint64_t* r = s.rng.state();
    b->r0[w] = r[0];
    b->r1[w] = r[1];
    b->r2[w] = r[2];
    b->r3[w] = r[3];
    b->time[w] = s.time;
    b->cycle[w] = s.cycle;
    b->last_toucher[w] = s.referee.last_toucher;
    b->stuck_cycles[w] = s.referee.stuck_cycles;
    b->prev_x[w] = s.referee.prev_ball_pos.x;
    b->prev_y[w] = s.referee.prev_ball_pos.y;
    b->stuck_x[w] = s.referee.stuck_ref.x;
    b->stuck_y[w] = s.referee.stuck_ref.y;
    bool common = s.mode == PlayMode::kPlayOn && s.referee.holder < 0;
    for (int k = 0; k < np; ++k) {
      const size_t j = J(k, w);
      const Player& pl = s.players[k];
      b->px[j] = pl.pos.x;
      b->py[j] = pl.pos.y;
      b->vx[j] = pl.vel.x;
      b->vy[j] = pl.vel.y;
      b->ax[j] = pl.accel.x;
      b->ay[j] = pl.accel.y;
      b->body[j] = pl.body;
      b->body_pending[j] = pl.body_pending;
      b->neck[j] = pl.neck;
      b->neck_pending[j] = pl.neck_pending;
      b->stamina[j] = pl.stamina;
      b->effort[j] = pl.effort;
      b->recovery[j] = pl.recovery;
      b->capacity[j] = pl.capacity;
      b->bits[j] = pl.state_bits;
      b->catch_ban[j] = pl.catch_ban_left;
      common = common && pl.tackle_cycles_left <= 0;
    }
    steady[w] = common ? 1 : 0;
  }

  // The arrays of world w in bank b into *s (whose other fields are world w's).
  void WriteHot(const Bank& b, int w, WorldState* s) const {
    s->ball.pos = {b.bpx[w], b.bpy[w]};
    s->ball.vel = {b.bvx[w], b.bvy[w]};
    s->ball.accel = {b.bax[w], b.bay[w]};
    s->rng = RngOf(b.r0[w], b.r1[w], b.r2[w], b.r3[w]);
    s->time = b.time[w];
    s->cycle = b.cycle[w];
    s->referee.last_toucher = b.last_toucher[w];
    s->referee.stuck_cycles = static_cast<int>(b.stuck_cycles[w]);
    s->referee.prev_ball_pos = {b.prev_x[w], b.prev_y[w]};
    s->referee.stuck_ref = {b.stuck_x[w], b.stuck_y[w]};
    for (int k = 0; k < np; ++k) {
      const size_t j = J(k, w);
      Player& pl = s->players[k];
      pl.pos = {b.px[j], b.py[j]};
      pl.vel = {b.vx[j], b.vy[j]};
      pl.accel = {b.ax[j], b.ay[j]};
      pl.body = b.body[j];
      pl.body_pending = b.body_pending[j];
      pl.neck = b.neck[j];
      pl.neck_pending = b.neck_pending[j];
      pl.stamina = b.stamina[j];
      pl.effort = b.effort[j];
      pl.recovery = b.recovery[j];
      pl.capacity = b.capacity[j];
      pl.state_bits = b.bits[j];
      pl.catch_ban_left = b.catch_ban[j];
    }
  }
};

WorldBatch::WorldBatch(int num_worlds, int num_players) {
  if (num_worlds < 0 || num_players < 0 || num_players > WorldState::kMaxPlayers) {
    throw std::invalid_argument("WorldBatch: " + std::to_string(num_worlds) + " worlds of " +
                                std::to_string(num_players) + " players");
  }
  impl_ = std::make_unique<Impl>(num_worlds, num_players);
}

WorldBatch::~WorldBatch() = default;
WorldBatch::WorldBatch(WorldBatch&&) noexcept = default;
WorldBatch& WorldBatch::operator=(WorldBatch&&) noexcept = default;

int WorldBatch::size() const { return impl_->n; }
int WorldBatch::num_players() const { return impl_->np; }

void WorldBatch::Load(int i, const WorldState& state) {
  Impl& b = *impl_;
  if (i < 0 || i >= b.n) throw std::out_of_range("WorldBatch::Load: world " + std::to_string(i));
  if (state.num_players != b.np) {
    throw std::invalid_argument("WorldBatch::Load: a world of " +
                                std::to_string(state.num_players) + " players into a batch of " +
                                std::to_string(b.np));
  }
  b.cold[i] = state;
  b.ReadConstants(i, state);
  b.ReadHot(&b.bank[b.cur], i, state);
}

void WorldBatch::Store(int i, WorldState* state) const {
  const Impl& b = *impl_;
  if (i < 0 || i >= b.n) throw std::out_of_range("WorldBatch::Store: world " + std::to_string(i));
  *state = b.cold[i];
  b.WriteHot(b.bank[b.cur], i, state);
}

WorldState WorldBatch::Get(int i) const {
  WorldState s;
  Store(i, &s);
  return s;
}

Rng WorldBatch::rng(int i) const {
  const Impl& b = *impl_;
  if (i < 0 || i >= b.n) throw std::out_of_range("WorldBatch::rng: world " + std::to_string(i));
  const Impl::Bank& k = b.bank[b.cur];
  return RngOf(k.r0[i], k.r1[i], k.r2[i], k.r3[i]);
}

namespace {

using Bank = WorldBatch::Impl::Bank;

// ---- Phase A: intake and dashes of one world (scalar) ---------------------------------------

void ApplyDash(const Params& p, const StepOptions& opt, WorldBatch::Impl& b, const Bank& c, Bank& x,
               int w, int k, const Dash& d, Rng* rng) {
  const size_t j = b.J(k, w);
  Player& pl = b.cold[w].players[k];
  pl.body = c.body[j];
  const double body = c.body[j];
  const bool left = b.left[j] != 0;
  auto cost = [](const Leg& leg) {
    if (!leg.active) return 0.0;
    return leg.power >= 0.0 ? leg.power * 0.5 : -leg.power;
  };
  const double slowness = (c.py[j] < 0.0) ? SlownessOnTop(p, left) : 1.0;
  const Vec2 body_u = pl.BodyUnit();
  const double stamina = c.stamina[j];
  const double extra = b.extra_stamina[j];
  const double effort = c.effort[j];
  const double dash_rate = b.dash_rate[j];
  Vec2 accel{x.ax[j], x.ay[j]};

  if (d.left.active && d.right.active && d.left.power == d.right.power &&
      d.left.dir == d.right.dir && d.left.power >= 0.0) {
    const double power = d.left.power;
    if (power < 1e-5) return;
    if (power <= stamina + extra) {
      const double mag = std::fabs(effort * power * DirRate(p, d.left.dir) * dash_rate) / slowness;
      accel += LegDirection(body_u, body, d.left.dir) * mag;
      x.ax[j] = accel.x;
      x.ay[j] = accel.y;
      x.stamina[j] = std::max(0.0, stamina - power);
      return;
    }
  }

  const double c_l = cost(d.left);
  const double c_r = cost(d.right);
  double total = c_l + c_r;
  if (total < 1e-5) return;
  total = std::min(total, stamina + extra);
  const double c_l2 = total * c_l / (c_l + c_r);
  const double c_r2 = (c_r > 0.0) ? total * c_r / (c_l2 + c_r) : 0.0;

  auto leg_accel = [&](const Leg& leg, double cst, Vec2 dir_u) -> Vec2 {
    if (!leg.active) return {};
    double power = leg.power >= 0.0 ? 2.0 * cst : -cst;
    power = Clamp(power, p.min_dash_power, p.max_dash_power);
    const double mag = std::fabs(effort * power * DirRate(p, leg.dir) * dash_rate) / slowness;
    return power < 0.0 ? dir_u * -mag : dir_u * mag;
  };
  const Vec2 u_l = d.left.active ? LegDirection(body_u, body, d.left.dir) : Vec2{};
  const Vec2 u_r = !d.right.active ? Vec2{}
                   : (d.left.active && d.right.dir == d.left.dir)
                       ? u_l
                       : LegDirection(body_u, body, d.right.dir);
  const Vec2 a_l = leg_accel(d.left, c_l2, u_l);
  const Vec2 a_r = leg_accel(d.right, c_r2, u_r);
  accel += (a_l + a_r) * 0.5;
  x.ax[j] = accel.x;
  x.ay[j] = accel.y;

  if (d.left.active) {
    const double omega = (a_l - a_r).Dot(body_u) / (2.0 * b.size[j]);
    if (omega != 0.0) {
      const double r = opt.noise ? PlayerRand(p, left) : 0.0;
      x.body_pending[j] = NormalizeAngle(body + (1.0 + rng->Uniform(-r, r)) * omega);
    }
  }
  x.stamina[j] = std::max(0.0, stamina - total);
}

// Step's phase A (intake in player order) and the dashes at step start, for a world on the fast
// path: writes bank x's generator, ball acceleration, last toucher and the players' pending
// angles, accelerations, stamina after the dash and state bits.
void Intake(const Params& p, const StepOptions& opt, WorldBatch::Impl& b, const Bank& c, Bank& x,
            int w, const Command* cmds) {
  const int np = b.np;
  WorldState& cold = b.cold[w];
  Rng rng = RngOf(c.r0[w], c.r1[w], c.r2[w], c.r3[w]);
  double bax = c.bax[w];
  double bay = c.bay[w];
  int last_toucher = c.last_toucher[w];
  int kicks = 0;
  bool accelerated = false;
  double best_kick = -1.0;
  const Ball ball{{c.bpx[w], c.bpy[w]}, {c.bvx[w], c.bvy[w]}, {}};
  Dash dashes[WorldState::kMaxPlayers];
  uint32_t dash_mask = 0;

  for (int k = 0; k < np; ++k) {
    const size_t j = b.J(k, w);
    x.bits[j] = b.base_bits[j];
    x.body_pending[j] = c.body[j];
    x.neck_pending[j] = c.neck[j];
    x.ax[j] = c.ax[j];
    x.ay[j] = c.ay[j];
    x.stamina[j] = c.stamina[j];
  }
  for (int k = 0; k < np; ++k) {
    const Command& cm = cmds[k];
    const size_t j = b.J(k, w);
    switch (cm.type) {
      case CommandType::kKick: {
        x.bits[j] |= kKick;
        Player& pl = cold.players[k];
        pl.pos = {c.px[j], c.py[j]};
        pl.body = c.body[j];
        const KickModel km = KickModelOf(p, pl, ball);
        if (!km.kickable) {
          x.bits[j] |= kKickFault;
          break;
        }
        const double power = Clamp(cm.power, p.minpower, p.maxpower);
        const double dir = Deg2Rad(Clamp(cm.dir, p.minmoment, p.maxmoment));
        Vec2 accel = Vec2::Polar(km.Accel(pl.type, power), dir + pl.body);
        const double kick_rand = KickRand(p, b.left[j] != 0, pl.type.kick_rand);
        if (opt.noise && kick_rand > 0.0) {
          accel += PolarNoise(&rng, km.NoiseMax(kick_rand, power, p.maxpower));
        }
        bax += accel.x;
        bay += accel.y;
        accelerated = true;
        kicks++;
        const double a2 = accel.R2();
        if (a2 > best_kick) {
          best_kick = a2;
          last_toucher = k;
        }
        break;
      }
      case CommandType::kDash:
        dash_mask |= 1u << k;
        dashes[k].left = ClampLeg(p, cm.left);
        dashes[k].right = ClampLeg(p, cm.right);
        break;
      case CommandType::kTurn: {
        const double m = Deg2Rad(Clamp(cm.dir, p.minmoment, p.maxmoment));
        const double r = opt.noise ? PlayerRand(p, b.left[j] != 0) : 0.0;
        const double noise = 1.0 + rng.Uniform(-r, r);
        const Vec2 vel{c.vx[j], c.vy[j]};
        x.body_pending[j] = NormalizeAngle(c.body[j] + noise * m / (1.0 + b.inertia[j] * vel.R()));
        break;
      }
      default:  // none (the fast path takes no other command)
        break;
    }
    if (cm.turn_neck) {
      const double m = Deg2Rad(Clamp(cm.neck_moment, p.minneckmoment, p.maxneckmoment));
      x.neck_pending[j] = Clamp(c.neck[j] + m, Deg2Rad(p.minneckang), Deg2Rad(p.maxneckang));
    }
  }
  for (int k = 0; k < np; ++k) {
    if (dash_mask & (1u << k)) ApplyDash(p, opt, b, c, x, w, k, dashes[k], &rng);
  }

  const uint64_t* r = rng.state();
  x.r0[w] = r[0];
  x.r1[w] = r[1];
  x.r2[w] = r[2];
  x.r3[w] = r[3];
  x.bax[w] = bax;
  x.bay[w] = bay;
  x.last_toucher[w] = last_toucher;
  b.kicks[w] = kicks;
  b.accelerated[w] = accelerated ? 1 : 0;
}

// ---- Phase B: motion, one object slot across worlds (vectorised) ----------------------------

// One object slot of every world: where it is, its velocity before the step, its acceleration
// after the intake (all bank-cur / bank-x arrays offset to the slot), and the generator words.
struct Slot {
  const double* px;
  const double* py;
  const double* vx;
  const double* vy;
  const double* ax;
  const double* ay;
  double* out_vx;  // velocity after accelerations and noise (before decay)
  double* out_vy;
  int64_t* rest;  // at rest: Step does not move it at all
  // Per-lane model (players) or nullptr (ball: the same in every lane).
  const int64_t* left;
  const double* speed_max;
  const double* size;
};

struct SlotModel {
  double accel_max;       // before slowness
  double speed_max;       // ball only
  double rand;            // ball only
  double rand_l, rand_r;  // players
  double slow_l, slow_r;  // players: slowness_on_top by side
  double radius;          // ball only
};

// The accelerations, speed clamp and the first attempt of the motion noise of MoveObject for
// one slot in every world. A lane whose first attempt is rejected is marked in retry; its
// velocity is then still the one before noise and noise_r holds the radius.
template <bool kNoise, bool kPlayer>
void MoveSlot(int n, const Slot& s, const SlotModel& m, uint64_t* __restrict r0,
              uint64_t* __restrict r1, uint64_t* __restrict r2, uint64_t* __restrict r3,
              int64_t* __restrict retry, double* __restrict noise_r, double* __restrict vaa_x,
              double* __restrict vaa_y) {
  const double* __restrict px = s.px;
  const double* __restrict py = s.py;
  const double* __restrict vx = s.vx;
  const double* __restrict vy = s.vy;
  const double* __restrict ax = s.ax;
  const double* __restrict ay = s.ay;
  double* __restrict out_vx = s.out_vx;
  double* __restrict out_vy = s.out_vy;
  int64_t* __restrict rest = s.rest;
  const int64_t* __restrict left = s.left;
  const double* __restrict speed_max = s.speed_max;
  const double* __restrict size = s.size;
  for (int w = 0; w < n; ++w) {
    double amax, smax, rand, radius;
    if constexpr (kPlayer) {
      const bool l = left[w] != 0;
      const double slow = py[w] < 0.0 ? (l ? m.slow_l : m.slow_r) : 1.0;
      amax = m.accel_max * slow;
      smax = speed_max[w] * slow;
      rand = l ? m.rand_l : m.rand_r;
      radius = size[w];
    } else {
      amax = m.accel_max;
      smax = m.speed_max;
      rand = m.rand;
      radius = m.radius;
    }
    // Branch-free: every candidate value is computed, booleans combine with & and |, and the
    // selects pick what Step's branches would have computed.
    const double x0 = vx[w];
    const double y0 = vy[w];
    const double a_x = ax[w];
    const double a_y = ay[w];
    const bool still = (x0 == 0.0) & (y0 == 0.0) & (a_x == 0.0) & (a_y == 0.0);
    rest[w] = (still & (std::fabs(px[w]) < kPostX - kGoalPostRadius - radius)) ? 1 : 0;
    // vel += accel (clamped to accel_max), then the speed clamp.
    const bool accel = (a_x != 0.0) | (a_y != 0.0);
    const double a2 = a_x * a_x + a_y * a_y;
    const double scale = amax / std::sqrt(a2);
    const bool clamp = a2 > amax * amax;
    const double cx = a_x * scale;
    const double cy = a_y * scale;
    const double dx = clamp ? cx : a_x;
    const double dy = clamp ? cy : a_y;
    const double ex = x0 + dx;
    const double ey = y0 + dy;
    const double x1 = accel ? ex : x0;
    const double y1 = accel ? ey : y0;
    const double speed1 = std::sqrt(x1 * x1 + y1 * y1);
    const bool over = accel & (speed1 > smax);
    const double f = smax / speed1;
    const double fx = x1 * f;
    const double fy = y1 * f;
    const double x2 = over ? fx : x1;
    const double y2 = over ? fy : y1;
    if constexpr (!kPlayer) {
      vaa_x[w] = x2;
      vaa_y[w] = y2;
    }
    double x3 = x2;
    double y3 = y2;
    if constexpr (kNoise) {
      const bool enter = (rand > 0.0) & ((x2 != 0.0) | (y2 != 0.0));
      const double speed2 = std::sqrt(x2 * x2 + y2 * y2);
      const double speed = (accel & !over) ? speed1 : speed2;
      const double radius_n = std::fabs(rand * speed);
      const bool draw = enter & !(radius_n < 1e-10);
      uint64_t s0 = r0[w], s1 = r1[w], s2 = r2[w], s3 = r3[w];
      const double u1 = Uniform01Of(NextU64(s0, s1, s2, s3));
      const double u2 = Uniform01Of(NextU64(s0, s1, s2, s3));
      const double qx = 2.0 * u1 - 1.0;
      const double qy = 2.0 * u2 - 1.0;
      const double q2 = qx * qx + qy * qy;
      const bool accept = !(q2 >= 1.0);
      const double kq = radius_n * std::sqrt(q2);
      // PolarNoise's {} for a radius below 1e-10 is still added (+0.0 turns -0.0 into +0.0).
      const bool add = enter & (!draw | accept);
      const double kx = kq * qx;
      const double ky = kq * qy;
      const double nx = draw ? kx : 0.0;
      const double ny = draw ? ky : 0.0;
      const double sx = x2 + nx;
      const double sy = y2 + ny;
      x3 = add ? sx : x2;
      y3 = add ? sy : y2;
      retry[w] = (draw & !accept) ? 1 : 0;
      noise_r[w] = radius_n;
      r0[w] = draw ? s0 : r0[w];
      r1[w] = draw ? s1 : r1[w];
      r2[w] = draw ? s2 : r2[w];
      r3[w] = draw ? s3 : r3[w];
    }
    out_vx[w] = x3;
    out_vy[w] = y3;
  }
}

// The rejected first noise attempts of one slot, redrawn per world as PolarNoise does.
void RetryNoise(int n, const int64_t* ok, const int64_t* retry, const double* noise_r, uint64_t* r0,
                uint64_t* r1, uint64_t* r2, uint64_t* r3, double* vx, double* vy) {
  for (int w = 0; w < n; ++w) {
    if (!retry[w] || !ok[w]) continue;
    Rng rng = RngOf(r0[w], r1[w], r2[w], r3[w]);
    double qx, qy, q2;
    do {
      qx = 2.0 * rng.Uniform01() - 1.0;
      qy = 2.0 * rng.Uniform01() - 1.0;
      q2 = qx * qx + qy * qy;
    } while (q2 >= 1.0);
    const double kq = noise_r[w] * std::sqrt(q2);
    vx[w] = vx[w] + kq * qx;
    vy[w] = vy[w] + kq * qy;
    const uint64_t* r = rng.state();
    r0[w] = r[0];
    r1[w] = r[1];
    r2[w] = r[2];
    r3[w] = r[3];
  }
}

// The end of MoveObject for one slot: positions and decay, for objects that keep clear of the
// goal posts. A moving object whose step box (Step's NearPosts, grown by the post radius) may
// touch a post fails the world. NaN anywhere fails it too.
template <bool kPlayer>
void FinishSlot(int n, const Slot& s, const SlotModel& m, double post_y, double ball_decay,
                const double* __restrict decay, double* __restrict out_px,
                double* __restrict out_py, double* __restrict out_ax, double* __restrict out_ay,
                int64_t* __restrict fail) {
  const double* __restrict px = s.px;
  const double* __restrict py = s.py;
  const double* __restrict vx = s.vx;
  const double* __restrict vy = s.vy;
  double* __restrict nvx = s.out_vx;
  double* __restrict nvy = s.out_vy;
  const int64_t* __restrict rest = s.rest;
  const double* __restrict size = s.size;
  for (int w = 0; w < n; ++w) {
    const double radius = kPlayer ? size[w] : m.radius;
    const double dec = kPlayer ? decay[w] : ball_decay;
    const bool r = rest[w] != 0;
    const double x = px[w];
    const double y = py[w];
    const double ux = nvx[w];
    const double uy = nvy[w];
    const double R = kGoalPostRadius + radius;
    const double tx = x + ux;
    const double ty = y + uy;
    const double x_lo = std::min(x, tx) - R;
    const double x_hi = std::max(x, tx) + R;
    const double y_lo = std::min(y, ty) - R;
    const double y_hi = std::max(y, ty) + R;
    const bool far_x = (x_hi < kPostX) & (x_lo > -kPostX);
    const bool far_y = ((y_hi < post_y) | (y_lo > post_y)) & ((y_hi < -post_y) | (y_lo > -post_y));
    fail[w] |= (!r & !(far_x | far_y)) ? 1 : 0;
    const double dx = ux * dec;
    const double dy = uy * dec;
    out_px[w] = r ? x : tx;
    out_py[w] = r ? y : ty;
    nvx[w] = r ? vx[w] : dx;
    nvy[w] = r ? vy[w] : dy;
    out_ax[w] = r ? out_ax[w] : 0.0;
    out_ay[w] = r ? out_ay[w] : 0.0;
  }
}

// Step's AnyOverlap on the positions after motion: any overlap fails the world.
void CheckOverlaps(const WorldBatch::Impl& b, const Params& p, const Bank& x, int64_t* fail) {
  const int n = b.n;
  const int np = b.np;
  const double* __restrict bpx = x.bpx.data();
  const double* __restrict bpy = x.bpy.data();
  const double ball_size = p.ball_size;
  int64_t* __restrict f = fail;
  for (int k = 0; k < np; ++k) {
    const double* __restrict px = x.px.data() + b.J(k, 0);
    const double* __restrict py = x.py.data() + b.J(k, 0);
    const double* __restrict sz = b.size.data() + b.J(k, 0);
    for (int w = 0; w < n; ++w) {
      const double rb = ball_size + sz[w];
      const double dx = bpx[w] - px[w];
      const double dy = bpy[w] - py[w];
      f[w] |= (dx * dx + dy * dy < rb * rb) ? 1 : 0;
    }
    for (int l = k + 1; l < np; ++l) {
      const double* __restrict qx = x.px.data() + b.J(l, 0);
      const double* __restrict qy = x.py.data() + b.J(l, 0);
      const double* __restrict sq = b.size.data() + b.J(l, 0);
      for (int w = 0; w < n; ++w) {
        const double r = sz[w] + sq[w];
        const double dx = px[w] - qx[w];
        const double dy = py[w] - qy[w];
        f[w] |= (dx * dx + dy * dy < r * r) ? 1 : 0;
      }
    }
  }
}

// The referees of a play_on cycle (ball stuck, touch) for worlds where they only remember: a
// drop ball or a ball over a line fails the world.
void RefereeMemory(int n, const Params& p, const Bank& c, Bank& x, int64_t* __restrict fail) {
  const double area2 = p.ball_stuck_area * p.ball_stuck_area;
  const double line_x = kPitchHalfLength + p.ball_size;
  const double line_y = kPitchHalfWidth + p.ball_size;
  const int64_t drop_time = p.drop_ball_time;
  const double* __restrict bpx = x.bpx.data();
  const double* __restrict bpy = x.bpy.data();
  const double* __restrict sx = c.stuck_x.data();
  const double* __restrict sy = c.stuck_y.data();
  const int64_t* __restrict sc = c.stuck_cycles.data();
  double* __restrict out_sx = x.stuck_x.data();
  double* __restrict out_sy = x.stuck_y.data();
  int64_t* __restrict out_sc = x.stuck_cycles.data();
  double* __restrict prev_x = x.prev_x.data();
  double* __restrict prev_y = x.prev_y.data();
  for (int w = 0; w < n; ++w) {
    const double bx = bpx[w];
    const double by = bpy[w];
    const double dx = bx - sx[w];
    const double dy = by - sy[w];
    const bool moved = dx * dx + dy * dy > area2;
    const int64_t cycles = sc[w] + 1;
    out_sx[w] = moved ? bx : sx[w];
    out_sy[w] = moved ? by : sy[w];
    out_sc[w] = moved ? 0 : cycles;
    const bool drop = !moved & (cycles >= drop_time);
    const bool inside = (std::fabs(bx) <= line_x) & (std::fabs(by) <= line_y);
    fail[w] |= (drop | !inside) ? 1 : 0;
    prev_x[w] = bx;
    prev_y[w] = by;
  }
}

// Step's phase B4 (UpdateStamina, catch ban) and the commit of the pending angles, for every
// player of every world.
void Stamina(size_t m, const Params& p, const WorldBatch::Impl& b, const Bank& c, Bank& x) {
  const double rec_thr = p.recover_dec_thr * p.stamina_max;
  const double dec_thr = p.effort_dec_thr * p.stamina_max;
  const double inc_thr = p.effort_inc_thr * p.stamina_max;
  const double recover_min = p.recover_min;
  const double recover_dec = p.recover_dec;
  const double effort_dec = p.effort_dec;
  const double effort_inc = p.effort_inc;
  const double stamina_max = p.stamina_max;
  const bool capacity_on = p.stamina_capacity >= 0.0;
  const double* __restrict eff_in = c.effort.data();
  const double* __restrict rec_in = c.recovery.data();
  const double* __restrict cap_in = c.capacity.data();
  const double* __restrict emin = b.effort_min.data();
  const double* __restrict emax = b.effort_max.data();
  const double* __restrict inc_max = b.stamina_inc_max.data();
  double* __restrict st_io = x.stamina.data();
  double* __restrict eff_out = x.effort.data();
  double* __restrict rec_out = x.recovery.data();
  double* __restrict cap_out = x.capacity.data();
  for (size_t j = 0; j < m; ++j) {
    // UpdateStamina with its branches as selects (each candidate computed unconditionally).
    const double st = st_io[j];
    const double rec0 = rec_in[j];
    const double eff0 = eff_in[j];
    const double cap = cap_in[j];
    const double lo = emin[j];
    const double hi = emax[j];
    const double rec_minus = rec0 - recover_dec;
    const double rec_dec = rec0 > recover_min ? rec_minus : rec0;
    const double rec_low = std::max(rec_dec, recover_min);
    const double rec = st <= rec_thr ? rec_low : rec0;
    const double eff_minus = eff0 - effort_dec;
    const double eff_dec = eff0 > lo ? eff_minus : eff0;
    const double eff_low = std::max(eff_dec, lo);
    const double eff1 = st <= dec_thr ? eff_low : eff0;
    const double eff_up = std::min(eff1 + effort_inc, hi);
    const double eff = ((st >= inc_thr) & (eff1 < hi)) ? eff_up : eff1;
    const double inc0 = std::min(rec * inc_max[j], stamina_max - st);
    const double inc = capacity_on ? std::min(inc0, cap) : inc0;
    const double st1 = std::min(st + inc, stamina_max);
    const double cap_left = std::max(0.0, cap - inc);
    const double cap1 = capacity_on ? cap_left : cap;
    st_io[j] = st1;
    rec_out[j] = rec;
    eff_out[j] = eff;
    cap_out[j] = cap1;
  }
  const double* __restrict bp = x.body_pending.data();
  const double* __restrict np_ = x.neck_pending.data();
  double* __restrict body = x.body.data();
  double* __restrict neck = x.neck.data();
  const int* __restrict ban_in = c.catch_ban.data();
  int* __restrict ban_out = x.catch_ban.data();
  for (size_t j = 0; j < m; ++j) {
    body[j] = bp[j];
    neck[j] = np_[j];
    ban_out[j] = ban_in[j] > 0 ? ban_in[j] - 1 : ban_in[j];
  }
}

template <bool kNoise>
void Motion(const Params& p, WorldBatch::Impl& b, const Bank& c, Bank& x) {
  const int n = b.n;
  const double post_y = 0.5 * p.goal_width + kGoalPostRadius;
  SlotModel ball_model{};
  ball_model.accel_max = p.ball_accel_max;
  ball_model.speed_max = p.ball_speed_max;
  ball_model.rand = p.ball_rand;
  ball_model.radius = p.ball_size;
  SlotModel player_model{};
  player_model.accel_max = p.player_accel_max;
  player_model.rand_l = PlayerRand(p, true);
  player_model.rand_r = PlayerRand(p, false);
  player_model.slow_l = SlownessOnTop(p, true);
  player_model.slow_r = SlownessOnTop(p, false);

  Slot ball{c.bpx.data(), c.bpy.data(), c.bvx.data(),  c.bvy.data(), x.bax.data(), x.bay.data(),
            x.bvx.data(), x.bvy.data(), b.rest.data(), nullptr,      nullptr,      nullptr};
  MoveSlot<kNoise, false>(n, ball, ball_model, x.r0.data(), x.r1.data(), x.r2.data(), x.r3.data(),
                          b.retry.data(), b.noise_r.data(), b.vaa_x.data(), b.vaa_y.data());
  if (kNoise) {
    RetryNoise(n, b.ok.data(), b.retry.data(), b.noise_r.data(), x.r0.data(), x.r1.data(),
               x.r2.data(), x.r3.data(), x.bvx.data(), x.bvy.data());
  }
  for (int k = 0; k < b.np; ++k) {
    const size_t o = b.J(k, 0);
    const Slot s{c.px.data() + o,   c.py.data() + o,        c.vx.data() + o,
                 c.vy.data() + o,   x.ax.data() + o,        x.ay.data() + o,
                 x.vx.data() + o,   x.vy.data() + o,        b.rest.data() + o + n,
                 b.left.data() + o, b.speed_max.data() + o, b.size.data() + o};
    MoveSlot<kNoise, true>(n, s, player_model, x.r0.data(), x.r1.data(), x.r2.data(), x.r3.data(),
                           b.retry.data(), b.noise_r.data(), nullptr, nullptr);
    if (kNoise) {
      RetryNoise(n, b.ok.data(), b.retry.data(), b.noise_r.data(), x.r0.data(), x.r1.data(),
                 x.r2.data(), x.r3.data(), x.vx.data() + o, x.vy.data() + o);
    }
  }
  FinishSlot<false>(n, ball, ball_model, post_y, p.ball_decay, nullptr, x.bpx.data(), x.bpy.data(),
                    x.bax.data(), x.bay.data(), b.fail.data());
  for (int k = 0; k < b.np; ++k) {
    const size_t o = b.J(k, 0);
    const Slot s{c.px.data() + o,   c.py.data() + o,        c.vx.data() + o,
                 c.vy.data() + o,   x.ax.data() + o,        x.ay.data() + o,
                 x.vx.data() + o,   x.vy.data() + o,        b.rest.data() + o + n,
                 b.left.data() + o, b.speed_max.data() + o, b.size.data() + o};
    FinishSlot<true>(n, s, player_model, post_y, 0.0, b.decay.data() + o, x.px.data() + o,
                     x.py.data() + o, x.ax.data() + o, x.ay.data() + o, b.fail.data());
  }
}

}  // namespace

BatchStepStats StepBatch(const Params& p, WorldBatch* batch, std::span<const Command> commands,
                         const StepOptions& opt, StepEvents* events) {
  WorldBatch::Impl& b = *batch->impl_;
  const int n = b.n;
  const int np = b.np;
  if (commands.size() != static_cast<size_t>(n) * np) {
    throw std::invalid_argument("StepBatch: " + std::to_string(commands.size()) + " commands for " +
                                std::to_string(n) + " worlds of " + std::to_string(np) +
                                " players");
  }
  const Bank& c = b.bank[b.cur];
  Bank& x = b.bank[1 - b.cur];
  BatchStepStats stats;

  // Which worlds can be common this cycle, and their intake.
  const bool windless = p.wind_none;
  for (int w = 0; w < n; ++w) {
    bool ok = b.steady[w] != 0 && (windless || !(b.wind_rand[w] >= 1e-10));
    const Command* cm = commands.data() + static_cast<size_t>(w) * np;
    for (int k = 0; k < np && ok; ++k) ok = FastCommand(cm[k]);
    b.ok[w] = ok ? 1 : 0;
    b.fail[w] = 0;
    if (ok) Intake(p, opt, b, c, x, w, cm);
  }

  // Motion, collisions, referees, stamina for all worlds at once (lanes of worlds that are not
  // on the fast path compute garbage that is overwritten below).
  if (opt.noise) {
    Motion<true>(p, b, c, x);
  } else {
    Motion<false>(p, b, c, x);
  }
  CheckOverlaps(b, p, x, b.fail.data());
  if (opt.referee) {
    RefereeMemory(n, p, c, x, b.fail.data());
  } else {
    std::copy(c.prev_x.begin(), c.prev_x.end(), x.prev_x.begin());
    std::copy(c.prev_y.begin(), c.prev_y.end(), x.prev_y.begin());
    std::copy(c.stuck_x.begin(), c.stuck_x.end(), x.stuck_x.begin());
    std::copy(c.stuck_y.begin(), c.stuck_y.end(), x.stuck_y.begin());
    std::copy(c.stuck_cycles.begin(), c.stuck_cycles.end(), x.stuck_cycles.begin());
  }
  Stamina(static_cast<size_t>(n) * np, p, b, c, x);

  // Commit the common cycles; step the others by Step from the untouched bank.
  for (int w = 0; w < n; ++w) {
    const Command* cm = commands.data() + static_cast<size_t>(w) * np;
    if (b.ok[w] && !b.fail[w]) {
      stats.fast++;
      x.time[w] = c.time[w] + 1;
      x.cycle[w] = c.cycle[w] + 1;
      WorldState& cold = b.cold[w];
      for (int k = 0; k < np; ++k) {
        CommandCounts& counts = cold.players[k].counts;
        switch (cm[k].type) {
          case CommandType::kKick:
            counts.kick++;
            break;
          case CommandType::kDash:
            counts.dash++;
            break;
          case CommandType::kTurn:
            counts.turn++;
            break;
          default:
            break;
        }
        if (cm[k].turn_neck) counts.turn_neck++;
      }
      if (events) {
        StepEvents& ev = events[w];
        ev = StepEvents{};
        ev.ball_vel_after_accel = {b.vaa_x[w], b.vaa_y[w]};
        ev.ball_accelerated = b.accelerated[w] != 0;
        ev.kicks = b.kicks[w];
      }
    } else {
      stats.scalar++;
      WorldState& s = b.cold[w];
      b.WriteHot(c, w, &s);
      const StepEvents ev = Step(p, &s, std::span<const Command>(cm, np), opt);
      b.ReadHot(&x, w, s);
      if (events) events[w] = ev;
    }
  }
  b.cur = 1 - b.cur;
  return stats;
}

}  // namespace stormer::sim
