// Batched noise-free model successors; see model_batch.h.
#include "libsim/model_batch.h"

#include <stdexcept>
#include <string>

#include "libsim/step_kernels.h"

namespace stormer::sim {

using namespace kernels;  // NOLINT: the cycle's pieces, shared with Step

namespace {

constexpr StepOptions kModel{.noise = false, .referee = false};

// True iff the fast path can step a player other than the actor under `c`: a command that
// touches neither the ball nor anyone else.
bool OtherCommandIsFast(const Player& pl, const Command& c) {
  if (c.turn_neck) return false;
  if (pl.tackle_cycles_left > 0) return c.type == CommandType::kNone;
  return c.type == CommandType::kNone || c.type == CommandType::kDash ||
         c.type == CommandType::kTurn;
}

// One player's cycle under a none, dash or turn command, as Step runs it (intake, the dash at
// B1 and the lock tick, motion, B4; PHYSICS.md §3).
void PlayerCycle(const Params& p, Vec2 wind, double wind_rand, Rng* rng, const Command& c,
                 Player* pl) {
  BeginCycle(pl);
  const bool locked = pl->tackle_cycles_left > 0;
  if (!locked && c.type == CommandType::kTurn) {
    pl->counts.turn++;
    pl->body_pending = TurnedBody(p, kModel, rng, *pl, c.dir);
  }
  if (!locked && c.type == CommandType::kDash) {
    pl->counts.dash++;
    ApplyDash(p, kModel, rng, pl, PendingDash{ClampLeg(p, c.left), ClampLeg(p, c.right)});
  }
  if (pl->tackle_cycles_left > 0) pl->tackle_cycles_left--;
  MovePlayer(p, kModel, wind, wind_rand, rng, pl);
  UpdateStamina(p, pl);
  if (pl->catch_ban_left > 0) pl->catch_ban_left--;
}

bool Overlap(Vec2 a, Vec2 b, double r) { return (a - b).R2() < r * r; }

}  // namespace

void ModelBatch::Resize(int n) {
  if (static_cast<int>(px_.size()) < n) {
    for (std::vector<double>* v : {&px_, &py_, &vx_, &vy_, &body_, &stamina_, &effort_, &recovery_,
                                   &capacity_, &bx_, &by_, &bvx_, &bvy_, &ux_, &uy_}) {
      v->resize(n);
    }
    bits_.resize(n);
    kind_.resize(n);
    kicked_.resize(n);
    fallback_.resize(n);
  }
  n_ = n;
}

void ModelBatch::Fallback(const Params& params, const WorldState& state, int c,
                          const Command& command) {
  const int f = num_fallbacks_++;
  if (static_cast<int>(fallback_worlds_.size()) < num_fallbacks_) {
    fallback_worlds_.resize(num_fallbacks_);
    fallback_events_.resize(num_fallbacks_);
  }
  WorldState& w = fallback_worlds_[f];
  w = state;
  commands_[actor_] = command;
  fallback_events_[f] = Step(params, &w, commands_, kModel);
  fallback_[c] = f;
}

void ModelBatch::Compute(const Params& p, const WorldState& s, int actor,
                         std::span<const Command> candidates, std::span<const Command> others) {
  if (actor < 0 || actor >= s.num_players) {
    throw std::out_of_range("ModelBatch: actor " + std::to_string(actor) + " is not one of the " +
                            std::to_string(s.num_players) + " players");
  }
  actor_ = actor;
  num_fallbacks_ = 0;
  const int n = static_cast<int>(candidates.size());
  Resize(n);

  // Step moves only in play_on here (other modes have their own motion rules, referee or not),
  // with nobody holding the ball and the actor free to act.
  all_fallback_ = s.mode != PlayMode::kPlayOn || s.referee.holder >= 0 ||
                  s.players[actor].tackle_cycles_left > 0;
  commands_.assign(s.num_players, Command{});
  for (int i = 0; i < s.num_players && i < static_cast<int>(others.size()); ++i) {
    if (i == actor) continue;
    commands_[i] = others[i];
    if (!OtherCommandIsFast(s.players[i], others[i])) all_fallback_ = true;
  }
  const double wind_rand = p.wind_none ? 0.0 : s.wind_rand;
  const Vec2 wind = p.wind_none ? Vec2{} : s.wind;
  Rng rng = s.rng;  // the fast path draws nothing with noise off; a copy guards the state

  if (!all_fallback_) {
    // Everything the candidates share: the idle world (the actor without command).
    idle_ = s;
    idle_.cycle++;
    idle_.time++;
    for (int i = 0; i < s.num_players; ++i) {
      PlayerCycle(p, wind, wind_rand, &rng, i == actor ? Command{} : commands_[i],
                  &idle_.players[i]);
    }
    idle_ball_ = s.ball;
    idle_ball_post_ = MoveBall(p, kModel, wind, wind_rand, &rng, &idle_ball_, &idle_ball_u_);
    // Two other players overlapping after the motion: the resolver acts whatever the actor
    // does; another player's post collision may have drawn from the RNG.
    for (int i = 0; i < s.num_players && !all_fallback_; ++i) {
      if (i != actor && (idle_.players[i].state_bits & kPostCollide)) all_fallback_ = true;
      for (int j = i + 1; j < s.num_players; ++j) {
        if (i == actor || j == actor) continue;
        const double r = idle_.players[i].type.player_size + idle_.players[j].type.player_size;
        if (Overlap(idle_.players[i].pos, idle_.players[j].pos, r)) {
          all_fallback_ = true;
          break;
        }
      }
    }
  }
  if (all_fallback_) {
    for (int c = 0; c < n; ++c) Fallback(p, s, c, candidates[c]);
    return;
  }

  // The actor at the start of the cycle, and idle at its end.
  Player start = s.players[actor];
  BeginCycle(&start);
  start.BodyUnit();  // fills the cache the dash reads, once for all candidates
  const Player& idle = idle_.players[actor];
  const KickModel kick_model = KickModelOf(p, start, s.ball);  // play_on: kicks are allowed
  double kick_theta = 0.0, kick_cos = 1.0, kick_sin = 0.0;
  bool kick_trig = false;

  for (int c = 0; c < n; ++c) {
    const Command& cmd = candidates[c];
    fallback_[c] = -1;
    if (cmd.turn_neck) {
      Fallback(p, s, c, cmd);
      continue;
    }
    Ball ball = idle_ball_;
    Vec2 u = idle_ball_u_;
    bool post = idle_ball_post_;
    bool kicked = false;
    uint32_t bits = idle.state_bits;
    double px = idle.pos.x, py = idle.pos.y, vx = idle.vel.x, vy = idle.vel.y;
    double body = idle.body, stamina = idle.stamina, effort = idle.effort;
    double recovery = idle.recovery, capacity = idle.capacity;
    switch (cmd.type) {
      case CommandType::kNone:
        break;
      case CommandType::kKick: {
        bits |= kKick;
        if (!kick_model.kickable) {
          bits |= kKickFault;
          break;
        }
        // KickAccelOf, with the sin/cos of the direction shared by equal directions.
        const double power = Clamp(cmd.power, p.minpower, p.maxpower);
        const double theta = Deg2Rad(Clamp(cmd.dir, p.minmoment, p.maxmoment)) + start.body;
        if (!kick_trig || !(theta == kick_theta)) {
          kick_theta = theta;
          kick_cos = std::cos(theta);
          kick_sin = std::sin(theta);
          kick_trig = true;
        }
        const double r = kick_model.Accel(start.type, power);
        ball = s.ball;
        ball.accel += Vec2{r * kick_cos, r * kick_sin};
        post = MoveBall(p, kModel, wind, wind_rand, &rng, &ball, &u);
        kicked = true;
        break;
      }
      case CommandType::kTurn:
        // A turn changes only the committed body angle (the motion does not depend on it).
        body = TurnedBody(p, kModel, &rng, start, cmd.dir);
        break;
      case CommandType::kDash: {
        Player pl = start;
        PendingDash d{ClampLeg(p, cmd.left), ClampLeg(p, cmd.right)};
        ApplyDash(p, kModel, &rng, &pl, d);
        if (pl.tackle_cycles_left > 0) pl.tackle_cycles_left--;
        MovePlayer(p, kModel, wind, wind_rand, &rng, &pl);
        UpdateStamina(p, &pl);
        bits = pl.state_bits;
        px = pl.pos.x;
        py = pl.pos.y;
        vx = pl.vel.x;
        vy = pl.vel.y;
        body = pl.body;
        stamina = pl.stamina;
        effort = pl.effort;
        recovery = pl.recovery;
        capacity = pl.capacity;
        break;
      }
      default:
        Fallback(p, s, c, cmd);
        continue;
    }
    // The resolver acts iff two objects overlap (the ball with any player, the actor with any
    // other player); a post collision may have drawn from the RNG. Either way: Step.
    bool overlap = post || (bits & kPostCollide);
    const Vec2 actor_pos{px, py};
    for (int i = 0; i < s.num_players && !overlap; ++i) {
      const Player& other = idle_.players[i];
      const Vec2 pos = i == actor ? actor_pos : other.pos;
      if (Overlap(ball.pos, pos, p.ball_size + other.type.player_size)) overlap = true;
      if (i != actor && Overlap(actor_pos, pos, idle.type.player_size + other.type.player_size)) {
        overlap = true;
      }
    }
    if (overlap) {
      Fallback(p, s, c, cmd);
      continue;
    }
    px_[c] = px;
    py_[c] = py;
    vx_[c] = vx;
    vy_[c] = vy;
    body_[c] = body;
    stamina_[c] = stamina;
    effort_[c] = effort;
    recovery_[c] = recovery;
    capacity_[c] = capacity;
    bits_[c] = bits;
    kind_[c] = static_cast<uint8_t>(cmd.type);
    kicked_[c] = kicked ? 1 : 0;
    bx_[c] = ball.pos.x;
    by_[c] = ball.pos.y;
    bvx_[c] = ball.vel.x;
    bvy_[c] = ball.vel.y;
    ux_[c] = u.x;
    uy_[c] = u.y;
  }
}

void ModelBatch::Actor(int c, Player* out) const { PlayerOf(c, actor_, out); }

void ModelBatch::PlayerOf(int c, int i, Player* out) const {
  if (fallback_[c] >= 0) {
    *out = fallback_worlds_[fallback_[c]].players[i];
    return;
  }
  *out = idle_.players[i];
  if (i != actor_) return;
  out->pos = {px_[c], py_[c]};
  out->vel = {vx_[c], vy_[c]};
  out->body = body_[c];
  out->body_pending = body_[c];
  out->stamina = stamina_[c];
  out->effort = effort_[c];
  out->recovery = recovery_[c];
  out->capacity = capacity_[c];
  out->state_bits = bits_[c];
  switch (static_cast<CommandType>(kind_[c])) {
    case CommandType::kKick:
      out->counts.kick++;
      break;
    case CommandType::kDash:
      out->counts.dash++;
      break;
    case CommandType::kTurn:
      out->counts.turn++;
      break;
    default:
      break;
  }
}

Ball ModelBatch::BallOf(int c) const {
  if (fallback_[c] >= 0) return fallback_worlds_[fallback_[c]].ball;
  Ball b;
  b.pos = {bx_[c], by_[c]};
  b.vel = {bvx_[c], bvy_[c]};
  return b;
}

StepEvents ModelBatch::Events(int c) const {
  if (fallback_[c] >= 0) return fallback_events_[fallback_[c]];
  StepEvents ev;
  ev.ball_vel_after_accel = {ux_[c], uy_[c]};
  ev.ball_accelerated = kicked_[c] != 0;
  ev.kicks = kicked_[c];
  return ev;
}

void ModelBatch::World(int c, WorldState* out) const {
  if (fallback_[c] >= 0) {
    *out = fallback_worlds_[fallback_[c]];
    return;
  }
  *out = idle_;
  Actor(c, &out->players[actor_]);
  out->ball = BallOf(c);
  if (kicked_[c]) out->referee.last_toucher = actor_;
}

}  // namespace stormer::sim
