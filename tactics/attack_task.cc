// The attack task: settings, start sampler, defender policy, episode rules (attack_task.h).
#include "tactics/attack_task.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "libio/files.h"
#include "librl/text.h"
#include "libsim/rng.h"
#include "skills/common/start_sampler.h"

namespace stormer::tactics {

AttackSettings AttackTask::Settings() const {
  AttackSettings s;
  s.num_attackers = num_attackers;
  s.num_defenders = num_defenders;
  return s;
}

const std::vector<AttackTask>& AttackTasks() {
  static const std::vector<AttackTask> tasks = {
      {"2v1", 2, 1, 0.85, 0.35}, {"2v2", 2, 2, 0.55, 0.10}, {"3v2", 3, 2, -1.0, -1.0},
      {"3v3", 3, 3, -1.0, -1.0}, {"4v3", 4, 3, -1.0, -1.0},
  };
  return tasks;
}

std::string AttackTaskNames() {
  std::string names;
  for (const AttackTask& t : AttackTasks()) names += (names.empty() ? "" : ", ") + t.name;
  return names;
}

const AttackTask& FindAttackTask(const std::string& name) {
  for (const AttackTask& t : AttackTasks()) {
    if (t.name == name) return t;
  }
  throw std::invalid_argument("task '" + io::Clip(name) + "': one of " + AttackTaskNames());
}

std::string AttackTaskName(const AttackSettings& s) {
  return std::to_string(s.num_attackers) + "v" + std::to_string(s.num_defenders);
}

std::string DescribeAttackSettings(const AttackSettings& s) {
  using rl::ExactText;
  return (s.num_attackers == 2 ? "" : "num_attackers=" + std::to_string(s.num_attackers) + " ") +
         "num_defenders=" + std::to_string(s.num_defenders) +
         " step_cost=" + ExactText(s.step_cost) + " max_cycles=" + std::to_string(s.max_cycles) +
         " a1_goal_dist=[" + ExactText(s.a1_goal_dist_min) + "," + ExactText(s.a1_goal_dist_max) +
         "] a1_bearing_max_deg=" + ExactText(s.a1_bearing_max_deg) +
         " ball_offset=" + ExactText(s.ball_offset) +
         " body_spread_deg=" + ExactText(s.body_spread_deg) + " a2_dist=[" +
         ExactText(s.a2_dist_min) + "," + ExactText(s.a2_dist_max) + "] def_fraction=[" +
         ExactText(s.def_fraction_min) + "," + ExactText(s.def_fraction_max) +
         "] def_offset_max=" + ExactText(s.def_offset_max) +
         " min_separation=" + ExactText(s.min_separation) +
         " def_ball_min_dist=" + ExactText(s.def_ball_min_dist) +
         " turn_threshold_deg=" + ExactText(s.turn_threshold_deg) +
         " reach_horizon=" + std::to_string(s.reach_horizon);
}

void ValidateAttackSettings(const AttackSettings& s) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("attack settings: " + what);
  };
  if (s.num_attackers < 2 || s.num_attackers > kMaxAttackers) {
    fail("num_attackers must be in 2.." + std::to_string(kMaxAttackers));
  }
  if (s.num_defenders < 1 || s.num_defenders > kMaxDefenders) {
    fail("num_defenders must be in 1.." + std::to_string(kMaxDefenders));
  }
  if (!(s.step_cost >= 0.0 && s.step_cost < 1.0)) fail("step_cost must be in [0, 1)");
  if (s.max_cycles < 1 || s.max_cycles > 100000) fail("max_cycles must be in 1..100000");
  if (!(s.a1_goal_dist_min > 2.0 && s.a1_goal_dist_min <= s.a1_goal_dist_max &&
        s.a1_goal_dist_max < 50.0)) {
    fail("a1_goal_dist must satisfy 2 < min <= max < 50");
  }
  if (!(s.a1_bearing_max_deg >= 0.0 && s.a1_bearing_max_deg <= 80.0)) {
    fail("a1_bearing_max_deg must be in [0, 80]");
  }
  if (!(s.ball_offset >= 0.0 && s.ball_offset < 1.0)) fail("ball_offset must be in [0, 1)");
  if (!(s.a2_dist_min >= s.min_separation && s.a2_dist_min <= s.a2_dist_max &&
        s.a2_dist_max <= 40.0)) {
    fail("a2_dist must satisfy min_separation <= min <= max <= 40");
  }
  if (!(s.def_fraction_min > 0.0 && s.def_fraction_min <= s.def_fraction_max &&
        s.def_fraction_max < 1.0)) {
    fail("def_fraction must satisfy 0 < min <= max < 1");
  }
  if (!(s.def_offset_max >= 0.0 && s.def_offset_max <= 20.0)) {
    fail("def_offset_max must be in [0, 20]");
  }
  if (!(s.min_separation >= 0.0 && s.min_separation <= 5.0)) {
    fail("min_separation must be in [0, 5]");
  }
  if (!(s.def_ball_min_dist >= 1.2 && s.def_ball_min_dist <= 10.0)) {
    fail("def_ball_min_dist must be in [1.2, 10]");
  }
  if (!(s.turn_threshold_deg > 0.0 && s.turn_threshold_deg < 180.0)) {
    fail("turn_threshold_deg must be in (0, 180)");
  }
  if (s.reach_horizon < 1 || s.reach_horizon > 1000) fail("reach_horizon must be in 1..1000");
}

namespace {

// 1 + d + ... + d^(t-1) for d_pow = d^t: the displacement, in units of the current velocity,
// of t cycles with decay d (t itself for d = 1, where the closed form divides by zero).
double DecaySum(double d_pow, double d, int t) {
  return d == 1.0 ? static_cast<double>(t) : (1.0 - d_pow) / (1.0 - d);
}

bool InsidePitch(sim::Vec2 p, double margin) {
  return std::fabs(p.x) < sim::kPitchHalfLength - margin &&
         std::fabs(p.y) < sim::kPitchHalfWidth - margin;
}

}  // namespace

sim::WorldState SampleAttackStart(const sim::Params& params, const AttackSettings& s,
                                  uint64_t draw_seed, uint64_t noise_seed) {
  ValidateAttackSettings(s);
  sim::Rng draw(draw_seed, 0xA77AC);
  for (int tries = 0;; ++tries) {
    if (tries == skills::kMaxStartDraws) {
      skills::ThrowNoStartState(
          "attack", "start state",
          "every player inside the pitch, every attacker but A1 in the attacking half, players at "
          "least "
          "min_separation = " +
              skills::StartNumber(s.min_separation) +
              " m apart and defenders at least def_ball_min_dist = " +
              skills::StartNumber(s.def_ball_min_dist) + " m from the ball");
    }
    sim::WorldState w = sim::MakeWorld(params, noise_seed);
    // Attacker 1 and the ball.
    const double d1 = draw.Uniform(s.a1_goal_dist_min, s.a1_goal_dist_max);
    const double bearing = sim::Deg2Rad(draw.Uniform(-s.a1_bearing_max_deg, s.a1_bearing_max_deg));
    const sim::Vec2 a1 = kAttackGoal + sim::Vec2{-d1 * std::cos(bearing), d1 * std::sin(bearing)};
    const double spread = sim::Deg2Rad(s.body_spread_deg);
    const double body1 =
        sim::NormalizeAngle((kAttackGoal - a1).Th() + draw.Uniform(-spread, spread));
    const sim::Vec2 ball = a1 + sim::Vec2::Polar(s.ball_offset, body1);
    // Attacker 2 (and every further one, drawn alike): 5-15 m from A1 in any direction, inside
    // the attacking half.
    sim::Vec2 pos[kMaxAttackers + kMaxDefenders];
    double body[kMaxAttackers];
    pos[0] = a1;
    body[0] = body1;
    for (int k = 1; k < s.num_attackers; ++k) {
      const double d2 = draw.Uniform(s.a2_dist_min, s.a2_dist_max);
      const double dir2 = draw.Uniform(-sim::kPi, sim::kPi);
      pos[k] = a1 + sim::Vec2::Polar(d2, dir2);
      body[k] = sim::NormalizeAngle((kAttackGoal - pos[k]).Th() + draw.Uniform(-spread, spread));
    }
    // Defenders between the ball and the goal centre, shifted sideways.
    const int na = s.num_attackers;
    const sim::Vec2 to_goal = kAttackGoal - ball;
    const sim::Vec2 normal = sim::Vec2{-to_goal.y, to_goal.x} / to_goal.R();
    for (int k = 0; k < s.num_defenders; ++k) {
      const double f = draw.Uniform(s.def_fraction_min, s.def_fraction_max);
      const double off = draw.Uniform(-s.def_offset_max, s.def_offset_max);
      pos[na + k] = ball + to_goal * f + normal * off;
    }
    // Rejection: inside the pitch, separations.
    bool ok = InsidePitch(a1, 1.0);
    for (int k = 1; k < na && ok; ++k) ok = pos[k].x > 0.0 && InsidePitch(pos[k], 1.0);
    const int n = na + s.num_defenders;
    for (int i = 0; i < n && ok; ++i) {
      if (!InsidePitch(pos[i], 0.5)) ok = false;
      for (int j = i + 1; j < n && ok; ++j) {
        if ((pos[i] - pos[j]).R() < s.min_separation) ok = false;
      }
      if (i >= na && (pos[i] - ball).R() < s.def_ball_min_dist) ok = false;
    }
    if (!ok) continue;
    for (int k = 0; k < na; ++k) w.AddPlayer(params, sim::Side::kLeft, k + 1, pos[k], body[k]);
    for (int k = 0; k < s.num_defenders; ++k) {
      const sim::Vec2 d = pos[na + k];
      w.AddPlayer(params, sim::Side::kRight, k + 1, d, (ball - d).Th());
    }
    w.ball.pos = ball;
    w.referee.prev_ball_pos = ball;
    w.referee.stuck_ref = ball;
    return w;
  }
}

Runner MakeRunner(const sim::Params& params, const sim::WorldState& w, int player,
                  double dash_power) {
  const sim::Player& p = w.players[player];
  Runner r;
  r.pos = p.pos;
  r.vel = p.vel;
  r.body = p.body;
  r.radius = p.type.player_size + params.ball_size + p.type.kickable_margin;
  r.accel = dash_power * p.type.dash_power_rate * p.effort;
  r.speed_max = p.type.player_speed_max;
  r.decay = p.type.player_decay;
  return r;
}

Runner DefaultRunner(const sim::Params& params, sim::Vec2 pos, sim::Vec2 vel) {
  const sim::PlayerType type = sim::DefaultPlayerType(params);
  Runner r;
  r.pos = pos;
  r.vel = vel;
  r.facing = true;
  r.radius = type.player_size + params.ball_size + type.kickable_margin;
  r.accel = params.maxpower * type.dash_power_rate * type.effort_max;
  r.speed_max = type.player_speed_max;
  r.decay = type.player_decay;
  return r;
}

Chase ChaseBall(const sim::Params& params, sim::Vec2 ball_pos, sim::Vec2 ball_vel, const Runner& r,
                double turn_threshold_deg, int delay, int horizon) {
  const double turn_threshold = sim::Deg2Rad(turn_threshold_deg);
  // run: distance covered after t cycles of dashing from rest (server order: accelerate, clamp
  // the speed, move, decay); drift: the displacement of the current velocity.
  double run_prev = 0.0, run = 0.0, speed = 0.0;
  double ball_decay_pow = 1.0, player_decay_pow = 1.0;
  auto advance_runner = [&]() {
    player_decay_pow *= r.decay;
    run_prev = run;
    speed = std::fmin(speed + r.accel, r.speed_max);
    run += speed;
    speed *= r.decay;
  };
  for (int k = 0; k < delay; ++k) advance_runner();
  Chase c;
  c.slack = 1e9;
  sim::Vec2 ball = ball_pos;
  for (int t = 0; t <= horizon; ++t) {
    const double ball_shift = DecaySum(ball_decay_pow, params.ball_decay, t);
    ball = ball_pos + ball_vel * ball_shift;
    const double drift_shift = DecaySum(player_decay_pow, r.decay, t + delay);
    const sim::Vec2 from = r.pos + r.vel * drift_shift;
    const sim::Vec2 to_ball = ball - r.pos;
    const bool needs_turn = !r.facing && to_ball.R() > r.radius &&
                            std::fabs(sim::NormalizeAngle(to_ball.Th() - r.body)) > turn_threshold;
    const double covered = needs_turn ? run_prev : run;
    const double beyond = (ball - from).R() - r.radius - covered;
    c.slack = std::fmin(c.slack, beyond);
    if (beyond <= 0.0) {
      c.cycles = t;
      c.point = ball;
      return c;
    }
    ball_decay_pow *= params.ball_decay;
    advance_runner();
  }
  c.cycles = horizon + 1;
  c.point = ball;
  return c;
}

Reach EarliestReach(const sim::Params& params, const sim::WorldState& w, int player,
                    double dash_power, double turn_threshold_deg, int horizon) {
  const Chase c =
      ChaseBall(params, w.ball.pos, w.ball.vel, MakeRunner(params, w, player, dash_power),
                turn_threshold_deg, 0, horizon);
  return {c.cycles, c.point};
}

namespace {

// A turn towards `direction` (the moment that turns by the error at the current speed: the
// server divides by 1 + inertia_moment * speed; Step clamps it to the legal range).
sim::Command TurnTowards(const sim::Player& p, double direction) {
  const double error = sim::NormalizeAngle(direction - p.body);
  return sim::Command::Turn(sim::Rad2Deg(error) * (1.0 + p.type.inertia_moment * p.vel.R()));
}

// Turn when the direction to `to` is more than the threshold off the body, else dash at full
// power.
sim::Command RunTo(const sim::Params& params, const AttackSettings& s, const sim::Player& p,
                   sim::Vec2 to) {
  const double error = sim::NormalizeAngle(to.Th() - p.body);
  if (std::fabs(error) > sim::Deg2Rad(s.turn_threshold_deg)) return TurnTowards(p, to.Th());
  return sim::Command::Dash(params.maxpower);
}

sim::Command ChaseCommand(const sim::Params& params, const AttackSettings& s,
                          const sim::WorldState& w, int defender) {
  const sim::Player& p = w.players[defender];
  const Reach reach =
      EarliestReach(params, w, defender, params.maxpower, s.turn_threshold_deg, s.reach_horizon);
  sim::Vec2 to = reach.point - p.pos;
  if (to.R() < 1e-6) to = w.ball.pos - p.pos;
  return RunTo(params, s, p, to);
}

}  // namespace

const char* DefenderStyleName(DefenderStyle style) {
  switch (style) {
    case DefenderStyle::kChase:
      return "chase";
    case DefenderStyle::kGuard:
      return "guard";
    case DefenderStyle::kMark:
      return "mark";
  }
  return "?";
}

DefenderStyle ParseDefenderStyle(const std::string& name) {
  for (DefenderStyle d : {DefenderStyle::kChase, DefenderStyle::kGuard, DefenderStyle::kMark}) {
    if (name == DefenderStyleName(d)) return d;
  }
  throw std::invalid_argument("defenders '" + io::Clip(name) + "': one of chase, guard, mark");
}

sim::Command DefenderCommand(const sim::Params& params, const AttackSettings& s,
                             const sim::WorldState& w, int defender, DefenderStyle style) {
  if (style == DefenderStyle::kChase) return ChaseCommand(params, s, w, defender);
  // With two or more defenders the one nearest the ball chases.
  if (s.num_defenders >= 2 && NearestDefender(w, w.ball.pos) == defender) {
    return ChaseCommand(params, s, w, defender);
  }
  // Chase whenever it reaches the ball before every attacker.
  const int own =
      EarliestReach(params, w, defender, params.maxpower, s.turn_threshold_deg, s.reach_horizon)
          .cycles;
  bool first = own <= s.reach_horizon;
  for (int a = 0; a < s.num_attackers && first; ++a) {
    const int theirs =
        EarliestReach(params, w, a, params.maxpower, s.turn_threshold_deg, s.reach_horizon).cycles;
    if (theirs <= own) first = false;
  }
  if (first) return ChaseCommand(params, s, w, defender);
  sim::Vec2 spot;
  if (style == DefenderStyle::kGuard) {
    const sim::Vec2 from_goal = w.ball.pos - kAttackGoal;
    const double dist = from_goal.R();
    const double r = dist < 10.0 ? 0.5 * dist : 5.0;
    spot = kAttackGoal + from_goal * (r / std::max(dist, 1e-9));
  } else {
    // The attacker without the ball nearest the goal.
    const int holder = BallHolder(params, w);
    int marked = -1;
    for (int a = 0; a < s.num_attackers; ++a) {
      if (a == holder) continue;
      if (marked < 0 ||
          (w.players[a].pos - kAttackGoal).R() < (w.players[marked].pos - kAttackGoal).R()) {
        marked = a;
      }
    }
    const sim::Vec2 m = w.players[marked].pos;
    const sim::Vec2 to_ball = w.ball.pos - m;
    spot = m + to_ball * (2.0 / std::max(to_ball.R(), 1e-9));
  }
  const sim::Player& p = w.players[defender];
  const sim::Vec2 to = spot - p.pos;
  if (to.R() <= 0.5) {
    const double face = (w.ball.pos - p.pos).Th();
    if (std::fabs(sim::NormalizeAngle(face - p.body)) > sim::Deg2Rad(s.turn_threshold_deg)) {
      return TurnTowards(p, face);
    }
    return sim::Command::None();
  }
  return RunTo(params, s, p, to);
}

const char* AttackOutcomeName(AttackOutcome o) {
  switch (o) {
    case AttackOutcome::kRunning:
      return "running";
    case AttackOutcome::kGoal:
      return "goal";
    case AttackOutcome::kLost:
      return "lost";
    case AttackOutcome::kOut:
      return "out";
    case AttackOutcome::kTimeout:
      return "timeout";
  }
  return "?";
}

AttackOutcome ClassifyCycle(const sim::Params& params, const AttackSettings& s,
                            const sim::WorldState& w, const sim::StepEvents& events) {
  if (events.goal_l) return AttackOutcome::kGoal;
  if (events.goal_r || events.ball_out || events.drop_ball || w.mode != sim::PlayMode::kPlayOn) {
    return AttackOutcome::kOut;
  }
  for (int d = s.num_attackers; d < w.num_players; ++d) {
    if (sim::Kickable(params, w, d)) return AttackOutcome::kLost;
  }
  if (w.cycle >= s.max_cycles) return AttackOutcome::kTimeout;
  return AttackOutcome::kRunning;
}

int BallHolder(const sim::Params& params, const sim::WorldState& w) {
  int best = -1;
  double best_d = 0.0;
  for (int i = 0; i < w.num_players; ++i) {
    if (!sim::Kickable(params, w, i)) continue;
    const double d = (w.players[i].pos - w.ball.pos).R();
    if (best < 0 || d < best_d) {
      best = i;
      best_d = d;
    }
  }
  return best;
}

int NearestDefender(const sim::WorldState& w, sim::Vec2 point) {
  int best = -1;
  double best_d = 0.0;
  for (int d = 0; d < w.num_players; ++d) {
    if (!IsDefender(w, d)) continue;
    const double dist = (w.players[d].pos - point).R();
    if (best < 0 || dist < best_d) {
      best = d;
      best_d = dist;
    }
  }
  return best;
}

void SortedTeammates(const sim::WorldState& w, int num_attackers, int self, int* out) {
  int n = 0;
  for (int i = 0; i < num_attackers; ++i) {
    if (i != self) out[n++] = i;
  }
  const sim::Vec2 from = w.players[self].pos;
  // Insertion sort, stable: ties keep the lower index first.
  for (int i = 1; i < n; ++i) {
    const int m = out[i];
    const double d = (w.players[m].pos - from).R();
    int j = i;
    for (; j > 0 && (w.players[out[j - 1]].pos - from).R() > d; --j) out[j] = out[j - 1];
    out[j] = m;
  }
}

}  // namespace stormer::tactics
