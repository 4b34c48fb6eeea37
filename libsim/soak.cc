// The soak run and its invariant checker; see soak.h.
#include "libsim/soak.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <span>

#include "libsim/geometry.h"
#include "libsim/scenario.h"

namespace stormer::sim {
namespace {

constexpr double kMaxX = kPitchHalfLength + kPitchMargin;  // 57.5 m
constexpr double kMaxY = kPitchHalfWidth + kPitchMargin;   // 39 m
// Objects put on the margin (a clamped move, a clearing) may end a little beyond it, as in the
// server. A ball held by a goalie who moved there lies player_size + ball_size (0.385 m) in
// front of him: the ball's bound is 1 m wider than the margin. Players moved onto the same
// point of it (22 moves to (1e9, 1e9) all end at the corner) are separated by the collision
// resolver into a cluster around that point: 22 discs of 0.3 m, packed at the density 0.9 of
// discs, need a disc of 1.5 m radius, so the players' bound is 2 m wider.
constexpr double kBallSlack = 1.0;          // m
constexpr double kPlayerSlack = 2.0;        // m
constexpr double kAngleSlack = 1e-12;       // rad
constexpr double kSpeedSlack = 1.0 + 1e-9;  // rounding of a clamped length
constexpr int kKickOffCycle = 20;           // 11v11: cycles in before_kick_off before the whistle
constexpr int kMaxCommandSpan = WorldState::kMaxPlayers + 8;  // commands for absent players too
constexpr uint64_t kCommandStream = 0x50414B;                 // the generator's RNG stream

// ---- The invariants -----------------------------------------------------------------------

bool IsSide(PlayMode m, PlayMode base_l) { return m == base_l || m == Sided(base_l, Side::kRight); }

// The modes a restart or play_on can end in within a step: a goal, a ball over a line.
bool TouchOutcome(PlayMode to) {
  return IsSide(to, PlayMode::kAfterGoalL) || IsSide(to, PlayMode::kCornerKickL) ||
         IsSide(to, PlayMode::kGoalKickL) || IsSide(to, PlayMode::kKickInL);
}

std::string Text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string Text(Vec2 v) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "(%.17g, %.17g)", v.x, v.y);
  return buf;
}

// Collects the one-line descriptions of violated invariants. A check names what it looks at
// by a field name of the current subject (the world, or player `Of(i)`), and text is built
// only for a violation: the checks allocate nothing while everything holds.
class Checker {
 public:
  /// Checks from here on concern player i (-1: the world).
  void Of(int player) { player_ = player; }

  void Finite(const char* field, double v) {
    if (!std::isfinite(v)) Fail(field, Text(v) + " is not finite");
  }
  void Finite(const char* field, Vec2 v) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) Fail(field, Text(v) + " is not finite");
  }
  void InPitchMargin(const char* field, Vec2 v, double slack) {
    if (!(std::fabs(v.x) <= kMaxX + slack && std::fabs(v.y) <= kMaxY + slack)) {
      Fail(field, Text(v) + " is outside the pitch and its margin (|x| <= " + Text(kMaxX + slack) +
                      ", |y| <= " + Text(kMaxY + slack) + ")");
    }
  }
  void InRange(const char* field, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
      Fail(field, Text(v) + " is outside [" + Text(lo) + ", " + Text(hi) + "]");
    }
  }
  void AtMost(const char* field, double v, double hi) {
    if (!(v <= hi)) Fail(field, Text(v) + " exceeds " + Text(hi));
  }
  void Zero(const char* field, Vec2 v) {
    if (!(v.x == 0.0 && v.y == 0.0)) Fail(field, Text(v) + " is not zero after the step");
  }
  /// Records a violation of the current subject's `field`.
  void Fail(const char* field, const std::string& what) {
    problems_.push_back((player_ >= 0 ? "player " + std::to_string(player_) + " " : "") + field +
                        " = " + what);
  }
  /// Records a violation described in full.
  void Fail(const std::string& what) { problems_.push_back(what); }
  std::vector<std::string> Take() { return std::move(problems_); }

 private:
  int player_ = -1;
  std::vector<std::string> problems_;
};

// The largest motion-noise factor and speed factor any player can have under `p`.
double MaxPlayerRand(const Params& p) {
  return p.player_rand *
         (p.team_actuator_noise ? std::max(p.prand_factor_l, p.prand_factor_r) : 1.0);
}
double MaxSlowness(const Params& p) {
  return std::max({1.0, p.slowness_on_top_for_left_team, p.slowness_on_top_for_right_team});
}

// ---- The command generator -----------------------------------------------------------------

// Seeded commands for every player, from purposeful to garbage.
class CommandGenerator {
 public:
  CommandGenerator(uint64_t seed) : rng_(seed, kCommandStream) {}

  // Fills commands[0, span) for the world `s` (homes: each player's formation spot) and returns
  // the span handed to Step: sometimes shorter than num_players (players without a command),
  // often longer (commands for players that do not exist).
  int Fill(const Params& p, const WorldState& s, const Vec2* homes, Command* commands,
           SoakResult* r) {
    const int n = s.num_players;
    int span = n;
    const double u = rng_.Uniform01();
    if (u < 0.05) {
      span = static_cast<int>(rng_.NextU64() % static_cast<uint64_t>(n + 1));
    } else if (u < 0.35) {
      span = n + 1 + static_cast<int>(rng_.NextU64() % static_cast<uint64_t>(kMaxCommandSpan - n));
    }
    for (int i = 0; i < span; ++i) {
      bool garbage = false;
      commands[i] = i < n ? ForPlayer(p, s, i, homes[i], &garbage) : Random(&garbage);
      if (i < n) {
        r->commands++;
        r->garbage_commands += garbage ? 1 : 0;
        r->tackles += commands[i].type == CommandType::kTackle ? 1 : 0;
      } else {
        r->absent_commands++;
      }
    }
    return span;
  }

 private:
  // One of the values no client should send: NaN, infinities, huge, tiny, just outside a range.
  double Garbage() {
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    static constexpr std::array<double, 20> kValues = {std::numeric_limits<double>::quiet_NaN(),
                                                       kInf,
                                                       -kInf,
                                                       std::numeric_limits<double>::max(),
                                                       std::numeric_limits<double>::lowest(),
                                                       1e308,
                                                       -1e300,
                                                       1e9,
                                                       -1e9,
                                                       7200.0,
                                                       -7200.0,
                                                       360.000001,
                                                       180.0000001,
                                                       -180.0000001,
                                                       100.0000001,
                                                       -100.0000001,
                                                       std::numeric_limits<double>::denorm_min(),
                                                       -0.0,
                                                       1e-320,
                                                       -std::numeric_limits<double>::quiet_NaN()};
    const uint64_t k = rng_.NextU64() % (kValues.size() + 1);
    return k < kValues.size() ? kValues[k] : rng_.Uniform(-1e6, 1e6);
  }

  // A number: legal (uniform in [lo, hi]) or, when `garbage`, from Garbage().
  double Arg(double lo, double hi, bool garbage) {
    return garbage && rng_.Bernoulli(0.6) ? Garbage() : rng_.Uniform(lo, hi);
  }

  // A command of a random type with random (legal or garbage) arguments.
  Command Random(bool* garbage) {
    *garbage = rng_.Bernoulli(0.35);
    const bool g = *garbage;
    Command c;
    const double t = rng_.Uniform01();
    if (t < 0.2) {
      c = Command::Kick(Arg(-100, 100, g), Arg(-180, 180, g));
    } else if (t < 0.45) {
      const double form = rng_.Uniform01();
      if (form < 0.5) {
        c = Command::Dash(Arg(-100, 100, g), Arg(-180, 180, g));
      } else {
        DashLeg l{rng_.Bernoulli(0.7), Arg(-100, 100, g), Arg(-180, 180, g)};
        DashLeg r{rng_.Bernoulli(0.7), Arg(-100, 100, g), Arg(-180, 180, g)};
        c = Command::DashLegs(l, r);
      }
    } else if (t < 0.65) {
      c = Command::Turn(Arg(-180, 180, g));
    } else if (t < 0.73) {
      c = Command::Catch(Arg(-180, 180, g));
    } else if (t < 0.76) {
      c = Command::Tackle(Arg(-180, 180, g), rng_.Bernoulli(0.5));
    } else if (t < 0.9) {
      c = Command::Move(Arg(-kPitchHalfLength, kPitchHalfLength, g),
                        Arg(-kPitchHalfWidth, kPitchHalfWidth, g));
    } else {
      c = Command::None();
    }
    if (rng_.Bernoulli(0.2)) c.WithTurnNeck(Arg(-180, 180, g));
    return c;
  }

  // Turn towards `target` or dash there (nothing once within 1 m).
  static Command GoTo(const Player& pl, Vec2 target) {
    const Vec2 d = target - pl.pos;
    if (d.R2() < 1.0) return Command::None();
    const double off = NormalizeAngle(d.Th() - pl.body);
    if (std::fabs(off) > Deg2Rad(10.0)) return Command::Turn(Rad2Deg(off));
    return Command::Dash(100.0);
  }

  // What a simple team would do: the goalie guards his goal (catching a ball close to him), the
  // two players of each team nearest to the ball chase and kick it at the opponent goal, the
  // others keep their spots shifted towards the ball; moves to their spots when moves count.
  Command Purposeful(const Params& p, const WorldState& s, int i, Vec2 home) {
    const Player& pl = s.players[i];
    const bool can_move = s.mode == PlayMode::kBeforeKickOff || s.mode == PlayMode::kAfterGoalL ||
                          s.mode == PlayMode::kAfterGoalR;
    if (can_move && rng_.Bernoulli(0.3)) {
      const Vec2 spot = home + Vec2{rng_.Uniform(-3, 3), rng_.Uniform(-3, 3)};
      return pl.side == Side::kLeft ? Command::Move(spot.x, spot.y)
                                    : Command::Move(-spot.x, -spot.y);
    }
    const Vec2 to_ball = s.ball.pos - pl.pos;
    if (pl.goalie) {
      const double sx = pl.side == Side::kLeft ? -1.0 : 1.0;  // his goal's side
      const bool in_area = s.ball.pos.x * sx >= kPitchHalfLength - kPenaltyAreaLength &&
                           std::fabs(s.ball.pos.y) <= kPenaltyAreaHalfWidth;
      if (in_area && to_ball.R() < 1.5 && pl.catch_ban_left == 0 && s.mode == PlayMode::kPlayOn) {
        return Command::Catch(Rad2Deg(NormalizeAngle(to_ball.Th() - pl.body)));
      }
      if ((s.ball.pos - home).R() < 20.0) return ChaseBallCommand(p, s, i);
      return GoTo(pl, home);
    }
    int closer = 0;
    for (int j = 0; j < s.num_players; ++j) {
      if (j != i && s.players[j].side == pl.side && !s.players[j].goalie &&
          (s.ball.pos - s.players[j].pos).R2() < to_ball.R2()) {
        ++closer;
      }
    }
    if (closer < 2) return ChaseBallCommand(p, s, i);
    return GoTo(pl, home + (s.ball.pos - home) * 0.3);
  }

  Command ForPlayer(const Params& p, const WorldState& s, int i, Vec2 home, bool* garbage) {
    const Player& pl = s.players[i];
    *garbage = false;
    // Beyond a pitch line: back towards his spot, nothing else (see soak.h).
    if (std::fabs(pl.pos.x) > kPitchHalfLength || std::fabs(pl.pos.y) > kPitchHalfWidth) {
      return GoTo(pl, home);
    }
    if (rng_.Bernoulli(0.6)) return Purposeful(p, s, i, home);
    return Random(garbage);
  }

  Rng rng_;
};

}  // namespace

bool LegalModeTransition(PlayMode from, PlayMode to) {
  if (from == to) return true;
  // The after-goal pause ends in the conceding team's kick-off, nothing else.
  if (from == PlayMode::kAfterGoalL) return to == PlayMode::kKickOffR;
  if (from == PlayMode::kAfterGoalR) return to == PlayMode::kKickOffL;
  // Step never leaves these: no referee runs before the kick-off or after the final whistle,
  // and libsim's referees end no other stopped mode (catch fault, offside, fouls, ...).
  if (from == PlayMode::kBeforeKickOff || from == PlayMode::kTimeOver || ClockStopped(from)) {
    return false;
  }
  // play_on: a catch (free kick or catch fault) in the intake, then the touch referee.
  if (from == PlayMode::kPlayOn) {
    return TouchOutcome(to) || IsSide(to, PlayMode::kFreeKickL) ||
           IsSide(to, PlayMode::kCatchFaultL);
  }
  // A restart (or a drop ball): the free-kick referee ends it in play_on (the ball moved, or a
  // drop ball after drop_ball_time), then the touch referee may see a goal or an out.
  const bool restart = IsSide(from, PlayMode::kKickOffL) || IsSide(from, PlayMode::kKickInL) ||
                       IsSide(from, PlayMode::kFreeKickL) ||
                       IsSide(from, PlayMode::kIndirectFreeKickL) ||
                       IsSide(from, PlayMode::kCornerKickL) || IsSide(from, PlayMode::kGoalKickL) ||
                       from == PlayMode::kDropBall;
  return restart && (to == PlayMode::kPlayOn || TouchOutcome(to));
}

std::vector<std::string> CheckStepInvariants(const Params& p, const WorldState& before,
                                             const WorldState& after, const StepEvents& ev) {
  Checker c;
  // Finite values, everywhere.
  c.Finite("ball pos", after.ball.pos);
  c.Finite("ball vel", after.ball.vel);
  c.Finite("ball accel", after.ball.accel);
  c.Finite("ball vel after accel", ev.ball_vel_after_accel);
  c.Finite("referee prev_ball_pos", after.referee.prev_ball_pos);
  c.Finite("referee stuck_ref", after.referee.stuck_ref);
  c.Finite("wind", after.wind);
  c.InPitchMargin("ball pos", after.ball.pos, kBallSlack);
  if (after.referee.holder < 0) c.Zero("ball accel", after.ball.accel);

  // Speeds after the step (§4); a wind may push beyond them, so only without wind.
  const bool wind = !p.wind_none && after.wind_rand >= 1e-10;
  if (!wind) {
    const double ball_max = p.ball_decay * p.ball_speed_max * (1.0 + p.ball_rand) * kSpeedSlack;
    c.AtMost("ball speed", after.ball.vel.R(), ball_max);
    if (ev.ball_accelerated) {
      c.AtMost("ball speed after accel", ev.ball_vel_after_accel.R(),
               p.ball_speed_max * kSpeedSlack);
    }
  }
  const double player_rand = MaxPlayerRand(p);
  const double slowness = MaxSlowness(p);
  if (after.num_players != before.num_players) c.Fail("the number of players changed");
  for (int i = 0; i < after.num_players; ++i) {
    const Player& pl = after.players[i];
    c.Of(i);
    c.Finite("pos", pl.pos);
    c.Finite("vel", pl.vel);
    c.Finite("accel", pl.accel);
    c.Finite("body", pl.body);
    c.Finite("neck", pl.neck);
    c.Finite("stamina", pl.stamina);
    c.Finite("effort", pl.effort);
    c.Finite("recovery", pl.recovery);
    c.Finite("capacity", pl.capacity);
    c.InPitchMargin("pos", pl.pos, kPlayerSlack);
    c.Zero("accel", pl.accel);
    if (!wind) {
      c.AtMost("speed", pl.vel.R(),
               pl.type.player_decay * pl.type.player_speed_max * slowness * (1.0 + player_rand) *
                   kSpeedSlack);
    }
    c.InRange("body", pl.body, -kPi - kAngleSlack, kPi + kAngleSlack);
    c.InRange("neck", pl.neck, Deg2Rad(p.minneckang) - kAngleSlack,
              Deg2Rad(p.maxneckang) + kAngleSlack);
    // The stamina model's ranges (§8).
    c.InRange("stamina", pl.stamina, 0.0, p.stamina_max);
    c.InRange("effort", pl.effort, pl.type.effort_min, pl.type.effort_max);
    c.InRange("recovery", pl.recovery, std::min(p.recover_min, p.recover_init),
              std::max(p.recover_min, p.recover_init));
    if (p.stamina_capacity >= 0.0) {
      c.InRange("capacity", pl.capacity, 0.0, p.stamina_capacity);
    }
    c.InRange("tackle lock", pl.tackle_cycles_left, 0, p.tackle_cycles);
    c.InRange("catch ban", pl.catch_ban_left, 0, p.catch_ban_cycle);
  }
  c.Of(-1);
  c.InRange("referee holder", after.referee.holder, -1, after.num_players - 1);
  c.InRange("referee last toucher", after.referee.last_toucher, -1, after.num_players - 1);

  // Mode, clock and score (§3 B2, §11).
  if (!LegalModeTransition(before.mode, after.mode)) {
    c.Fail("play mode " + std::string(PlayModeName(before.mode)) + " -> " +
           std::string(PlayModeName(after.mode)) + " is not a transition of one step");
  }
  if (after.cycle != before.cycle + 1) {
    c.Fail("cycle " + std::to_string(before.cycle) + " -> " + std::to_string(after.cycle));
  }
  int dt = 1;  // the clock advances in every mode the step moves objects in
  if (before.mode == PlayMode::kBeforeKickOff || before.mode == PlayMode::kTimeOver) {
    dt = 0;
  } else if (ClockStopped(before.mode)) {
    dt = after.mode != before.mode ? 1 : 0;  // only when the referee changed the mode
  } else if (IsSide(after.mode, PlayMode::kCatchFaultL)) {
    dt = 0;  // the intake's catch stopped the clock before the motion
  }
  if (after.time != before.time + dt) {
    c.Fail("time " + std::to_string(before.time) + " -> " + std::to_string(after.time) + " in " +
           std::string(PlayModeName(before.mode)) + " -> " + std::string(PlayModeName(after.mode)) +
           " (expected +" + std::to_string(dt) + ")");
  }
  const struct {
    int before, after;
    bool event;
    PlayMode after_goal;
    const char* name;
  } scores[] = {{before.score_l, after.score_l, ev.goal_l, PlayMode::kAfterGoalL, "left"},
                {before.score_r, after.score_r, ev.goal_r, PlayMode::kAfterGoalR, "right"}};
  for (const auto& s : scores) {
    const int goals = s.after - s.before;
    const bool scored = after.mode == s.after_goal && before.mode != s.after_goal;
    if (goals < 0 || goals > 1 || (goals == 1) != scored || (goals == 1) != s.event) {
      c.Fail(std::string(s.name) + " score " + std::to_string(s.before) + " -> " +
             std::to_string(s.after) + " with mode " + std::string(PlayModeName(after.mode)) +
             (s.event ? " and a goal event" : " and no goal event"));
    }
  }
  return c.Take();
}

int64_t ResidentMemoryKb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::strtoll(line.c_str() + 6, nullptr, 10);
  }
  return 0;
}

SoakResult RunSoak(const Params& p, const SoakSettings& settings) {
  SoakResult r;
  r.rss_start_kb = ResidentMemoryKb();
  const auto start = std::chrono::steady_clock::now();
  CommandGenerator generator(settings.seed);
  Command commands[kMaxCommandSpan];
  Vec2 homes[WorldState::kMaxPlayers];
  WorldState before;
  const int game_cycles = std::max(1, settings.game_cycles);
  for (int64_t game = 0; r.cycles < settings.cycles; ++game) {
    if (game == 2) r.rss_warm_kb = ResidentMemoryKb();  // one game of each kind played
    const bool big = game % 2 == 1;
    const uint64_t world_seed = settings.seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(game);
    WorldState s = big ? Make11v11World(p, world_seed) : Make2v2World(p, world_seed);
    for (int i = 0; i < s.num_players; ++i) homes[i] = s.players[i].pos;
    if (!big) {  // the right team's unum 1 keeps goal
      s.players[2].goalie = true;
      homes[2] = {kPitchHalfLength - 2.0, 0.0};
    }
    r.games++;
    const char* kind = big ? "11v11" : "2v2";
    for (int t = 0; t < game_cycles && r.cycles < settings.cycles; ++t) {
      if (big && t == kKickOffCycle) s.mode = PlayMode::kKickOffL;  // the referee's whistle
      const int span = generator.Fill(p, s, homes, commands, &r);
      before = s;
      const StepEvents ev = Step(p, &s, std::span<const Command>(commands, span));
      r.cycles++;
      (big ? r.cycles_11v11 : r.cycles_2v2)++;
      r.kicks += ev.kicks;
      r.goals += (ev.goal_l ? 1 : 0) + (ev.goal_r ? 1 : 0);
      r.mode_changes += s.mode != before.mode ? 1 : 0;
      r.ball_out += ev.ball_out ? 1 : 0;
      r.post_collisions += ev.post_collision ? 1 : 0;
      r.max_ball_beyond_pitch =
          std::max({r.max_ball_beyond_pitch, std::fabs(s.ball.pos.x) - kPitchHalfLength,
                    std::fabs(s.ball.pos.y) - kPitchHalfWidth});
      for (int i = 0; i < s.num_players; ++i) {
        const Vec2 q = s.players[i].pos;
        r.max_player_beyond_margin =
            std::max({r.max_player_beyond_margin, std::fabs(q.x) - kMaxX, std::fabs(q.y) - kMaxY});
        r.catches += (s.players[i].state_bits & kCatch) ? 1 : 0;
        r.moves += s.players[i].counts.move - before.players[i].counts.move;
      }
      const std::vector<std::string> problems = CheckStepInvariants(p, before, s, ev);
      if (!problems.empty()) {
        r.violations += static_cast<int64_t>(problems.size());
        for (const std::string& what : problems) {
          if (static_cast<int>(r.first_violations.size()) >= settings.max_reports) break;
          r.first_violations.push_back("game " + std::to_string(game) + " (" + kind +
                                       "), game cycle " + std::to_string(t) + ", " +
                                       std::string(PlayModeName(before.mode)) + " -> " +
                                       std::string(PlayModeName(s.mode)) + ": " + what);
        }
      }
      if (IsSide(s.mode, PlayMode::kCatchFaultL)) {  // libsim never ends it (see soak.h)
        r.catch_fault_games++;
        break;
      }
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.cycles_per_s = r.seconds > 0.0 ? static_cast<double>(r.cycles) / r.seconds : 0.0;
  r.rss_end_kb = ResidentMemoryKb();
  if (r.rss_warm_kb == 0) r.rss_warm_kb = r.rss_start_kb;  // fewer than two games
  r.rss_growth_kb = r.rss_end_kb - r.rss_warm_kb;
  return r;
}

}  // namespace stormer::sim
