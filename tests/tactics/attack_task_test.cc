// Tests of the attack task (tactics/attack_task.h): the start sampler, the defender policy, the
// episode rules, and the episode loop's decision points (tactics/attack_episode.h).
#include "tactics/attack_task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "libsim/step.h"
#include "tactics/attack_episode.h"
#include "tactics/attack_eval.h"
#include "tactics/attack_observation.h"
#include "tactics/attack_policy.h"
#include "tests/skills/common/sampler_corners.h"

namespace stormer::tactics {
namespace {

sim::Params V19() { return sim::LoadPreset("v19"); }

AttackSettings Settings(int defenders) {
  AttackSettings s;
  s.num_defenders = defenders;
  return s;
}

// A world with two attackers and `defenders` defenders at the given spots, ball at `ball`.
sim::WorldState Scene(const sim::Params& p, sim::Vec2 a1, sim::Vec2 a2, std::vector<sim::Vec2> defs,
                      sim::Vec2 ball, sim::Vec2 ball_vel = {}) {
  sim::WorldState w = sim::MakeWorld(p, 7);
  w.AddPlayer(p, sim::Side::kLeft, 1, a1, 0.0);
  w.AddPlayer(p, sim::Side::kLeft, 2, a2, 0.0);
  for (size_t k = 0; k < defs.size(); ++k) {
    w.AddPlayer(p, sim::Side::kRight, static_cast<int>(k) + 1, defs[k], sim::kPi);
  }
  w.ball.pos = ball;
  w.ball.vel = ball_vel;
  w.referee.prev_ball_pos = ball;
  w.referee.stuck_ref = ball;
  return w;
}

TEST(AttackStart, SatisfiesTheSamplerRulesAndIsDeterministic) {
  const sim::Params p = V19();
  for (int nd : {1, 2}) {
    const AttackSettings s = Settings(nd);
    for (uint64_t seed = 0; seed < 300; ++seed) {
      const sim::WorldState w = SampleAttackStart(p, s, seed, 99);
      ASSERT_EQ(w.num_players, 2 + nd);
      EXPECT_TRUE(w == SampleAttackStart(p, s, seed, 99));
      const double d1 = (w.players[0].pos - kAttackGoal).R();
      EXPECT_GE(d1, s.a1_goal_dist_min - 1e-9);
      EXPECT_LE(d1, s.a1_goal_dist_max + 1e-9);
      const sim::Vec2 rel = w.players[0].pos - kAttackGoal;
      EXPECT_LE(std::fabs(sim::Rad2Deg(std::atan2(rel.y, -rel.x))), s.a1_bearing_max_deg + 1e-9);
      EXPECT_TRUE(sim::Kickable(p, w, 0));
      EXPECT_EQ(BallHolder(p, w), 0);
      const double d12 = (w.players[1].pos - w.players[0].pos).R();
      EXPECT_GE(d12, s.a2_dist_min - 1e-9);
      EXPECT_LE(d12, s.a2_dist_max + 1e-9);
      EXPECT_GT(w.players[1].pos.x, 0.0);
      for (int i = 0; i < w.num_players; ++i) {
        EXPECT_EQ(w.players[i].vel, (sim::Vec2{}));
        EXPECT_EQ(w.players[i].side, i < 2 ? sim::Side::kLeft : sim::Side::kRight);
        for (int j = i + 1; j < w.num_players; ++j) {
          EXPECT_GE((w.players[i].pos - w.players[j].pos).R(), s.min_separation);
        }
        if (i >= s.num_attackers) {
          EXPECT_GE((w.players[i].pos - w.ball.pos).R(), s.def_ball_min_dist);
          // On the ball-goal segment's band: the projection is a fraction in range.
          const sim::Vec2 to_goal = kAttackGoal - w.ball.pos;
          const double f = (w.players[i].pos - w.ball.pos).Dot(to_goal) / to_goal.R2();
          EXPECT_GE(f, s.def_fraction_min - 1e-9);
          EXPECT_LE(f, s.def_fraction_max + 1e-9);
        }
      }
    }
  }
  EXPECT_FALSE(SampleAttackStart(p, Settings(1), 1, 99) ==
               SampleAttackStart(p, Settings(1), 2, 99));
}

// The larger tasks: every further attacker is placed by A2's rule, every further defender by
// D2's, and the 2-attacker draws are untouched (the 2v2 start of a seed is the same world as
// before: pinned by the golden benchmark rows).
TEST(AttackStart, LargerTasksPlaceFurtherAttackersLikeA2AndDefendersLikeD2) {
  const sim::Params p = V19();
  for (const char* name : {"3v2", "3v3", "4v3"}) {
    const AttackSettings s = FindAttackTask(name).Settings();
    for (uint64_t seed = 0; seed < 200; ++seed) {
      const sim::WorldState w = SampleAttackStart(p, s, seed, 5);
      ASSERT_EQ(w.num_players, s.num_attackers + s.num_defenders);
      EXPECT_EQ(BallHolder(p, w), 0);
      for (int i = 1; i < s.num_attackers; ++i) {
        EXPECT_EQ(w.players[i].side, sim::Side::kLeft);
        const double d = (w.players[i].pos - w.players[0].pos).R();
        EXPECT_GE(d, s.a2_dist_min - 1e-9);
        EXPECT_LE(d, s.a2_dist_max + 1e-9);
        EXPECT_GT(w.players[i].pos.x, 0.0);
      }
      for (int i = s.num_attackers; i < w.num_players; ++i) {
        EXPECT_EQ(w.players[i].side, sim::Side::kRight);
        EXPECT_GE((w.players[i].pos - w.ball.pos).R(), s.def_ball_min_dist);
        const sim::Vec2 to_goal = kAttackGoal - w.ball.pos;
        const double f = (w.players[i].pos - w.ball.pos).Dot(to_goal) / to_goal.R2();
        EXPECT_GE(f, s.def_fraction_min - 1e-9);
        EXPECT_LE(f, s.def_fraction_max + 1e-9);
      }
      for (int i = 0; i < w.num_players; ++i) {
        for (int j = i + 1; j < w.num_players; ++j) {
          EXPECT_GE((w.players[i].pos - w.players[j].pos).R(), s.min_separation);
        }
      }
    }
  }
}

TEST(AttackStart, BadSettingsAreRefused) {
  AttackSettings s;
  s.num_defenders = kMaxDefenders + 1;
  EXPECT_THROW(ValidateAttackSettings(s), std::invalid_argument);
  s = AttackSettings{};
  s.num_defenders = 0;
  EXPECT_THROW(ValidateAttackSettings(s), std::invalid_argument);
  s = AttackSettings{};
  s.num_attackers = 1;
  EXPECT_THROW(ValidateAttackSettings(s), std::invalid_argument);
  s.num_attackers = kMaxAttackers + 1;
  EXPECT_THROW(ValidateAttackSettings(s), std::invalid_argument);
  s = AttackSettings{};
  s.def_fraction_max = 1.5;
  EXPECT_THROW(ValidateAttackSettings(s), std::invalid_argument);
  EXPECT_NO_THROW(ValidateAttackSettings(AttackSettings{}));
}

// Steps `w` with every player idle until ClassifyCycle ends the episode; *cycles (if given)
// receives the steps taken.
AttackOutcome PlayIdle(const sim::Params& p, const AttackSettings& s, sim::WorldState w,
                       int* cycles = nullptr, sim::WorldState* end = nullptr) {
  sim::Command none[sim::WorldState::kMaxPlayers];
  AttackOutcome o = AttackOutcome::kRunning;
  int t = 0;
  while (o == AttackOutcome::kRunning) {
    o = ClassifyCycle(p, s, w,
                      sim::Step(p, &w, std::span<const sim::Command>(none, w.num_players)));
    ++t;
  }
  if (cycles != nullptr) *cycles = t;
  if (end != nullptr) *end = w;
  return o;
}

TEST(AttackRules, GoalLostOutAndTimeout) {
  const sim::Params p = V19();
  const AttackSettings s = Settings(1);
  // Balls that end the episode within a few cycles, every player idle.
  struct QuickEnd {
    const char* what;
    std::vector<sim::Vec2> defenders;
    sim::Vec2 ball, ball_vel;
    AttackOutcome want;
  };
  const QuickEnd quick[] = {
      {"rolling fast into the goal: a goal",
       {{20, 20}},
       {50.0, 0.0},
       {2.0, 0.0},
       AttackOutcome::kGoal},
      {"rolling to a defender: lost", {{40, 0}}, {38.0, 0.0}, {1.0, 0.0}, AttackOutcome::kLost},
      {"over the touch line: out", {{40, 0}}, {30.0, 33.0}, {0.0, 2.0}, AttackOutcome::kOut},
      {"wide of the post over the goal line: out, not a goal",
       {{20, 20}},
       {50.0, 12.0},
       {2.0, 0.0},
       AttackOutcome::kOut},
  };
  int t = 0;
  for (const QuickEnd& q : quick) {
    EXPECT_EQ(PlayIdle(p, s, Scene(p, {30, 10}, {30, -10}, q.defenders, q.ball, q.ball_vel), &t),
              q.want)
        << q.what;
    EXPECT_LE(t, 10) << q.what;
  }
  // The ball resting where nobody reaches it: the referee drops it after drop_ball_time cycles
  // (clearing every player from it), which ends the episode as out, not a restart played on.
  sim::WorldState end;
  EXPECT_EQ(PlayIdle(p, s, Scene(p, {30, 10}, {30, -10}, {{20, 20}}, {0.0, 0.0}), &t, &end),
            AttackOutcome::kOut);
  EXPECT_EQ(t, p.drop_ball_time);
  EXPECT_EQ(end.mode, sim::PlayMode::kPlayOn);
  // Nothing happening: a timeout exactly at max_cycles.
  AttackSettings short_run = s;
  short_run.max_cycles = 7;
  EXPECT_EQ(PlayIdle(p, short_run, Scene(p, {30, 10}, {30, -10}, {{20, 20}}, {0.0, 0.0}), &t),
            AttackOutcome::kTimeout);
  EXPECT_EQ(t, 7);
}

TEST(Defender, EarliestReachMatchesARealRun) {
  const sim::Params p = V19();
  // Ball at rest 10 m in front of a player facing it: the predicted cycle is when a real,
  // noise-free run of full dashes first has it kickable.
  for (double dist : {2.0, 5.0, 10.0, 17.0}) {
    sim::WorldState w = Scene(p, {0, 10}, {0, -10}, {{10.0, 0.0}}, {10.0 - dist, 0.0});
    const Reach r = EarliestReach(p, w, 2, 100.0, 10.0, 60);
    sim::Command c[3] = {sim::Command::None(), sim::Command::None(), sim::Command::Dash(100.0)};
    int t = 0;
    while (!sim::Kickable(p, w, 2) && t < 100) {
      sim::Step(p, &w, std::span<const sim::Command>(c, 3), {.noise = false, .referee = false});
      ++t;
    }
    EXPECT_EQ(r.cycles, t) << "distance " << dist;
  }
}

// At decays of 1 (the top of their ranges: no friction) the ball rolls on by its velocity every
// cycle; the predicted point is that roll, finite, where the closed-form sum was 0 / 0.
TEST(Defender, EarliestReachWithoutFriction) {
  sim::Params p = V19();
  p.ball_decay = 1.0;
  p.player_decay = 1.0;
  sim::WorldState w = Scene(p, {0, 10}, {0, -10}, {{10.0, 0.0}}, {0.0, 0.0}, {0.5, 0.0});
  const Reach r = EarliestReach(p, w, 2, 100.0, 10.0, 60);
  EXPECT_TRUE(std::isfinite(r.point.x) && std::isfinite(r.point.y));
  EXPECT_LE(r.cycles, 60);
  EXPECT_DOUBLE_EQ(r.point.x, 0.5 * r.cycles);
  EXPECT_DOUBLE_EQ(r.point.y, 0.0);
}

TEST(Defender, TurnsTowardsTheBallThenRuns) {
  const sim::Params p = V19();
  const AttackSettings s = Settings(1);
  // Body pi (facing -x): ball behind at +x -> turn; ball in front -> dash.
  sim::WorldState behind = Scene(p, {0, 10}, {0, -10}, {{10.0, 0.0}}, {20.0, 0.0});
  EXPECT_EQ(DefenderCommand(p, s, behind, 2).type, sim::CommandType::kTurn);
  sim::WorldState ahead = Scene(p, {0, 10}, {0, -10}, {{10.0, 0.0}}, {0.0, 0.5});
  const sim::Command c = DefenderCommand(p, s, ahead, 2);
  EXPECT_EQ(c.type, sim::CommandType::kDash);
  EXPECT_DOUBLE_EQ(c.left.power, p.maxpower);  // full power: no defender is slowed
  // The defender of a real episode gets to a ball nobody plays.
  sim::WorldState w = Scene(p, {0, 10}, {0, -10}, {{10.0, 0.0}}, {20.0, 3.0});
  sim::Command cmds[3];
  AttackOutcome o = AttackOutcome::kRunning;
  for (int t = 0; t < 200 && o == AttackOutcome::kRunning; ++t) {
    cmds[2] = DefenderCommand(p, s, w, 2);
    o = ClassifyCycle(p, s, w, sim::Step(p, &w, std::span<const sim::Command>(cmds, 3)));
  }
  EXPECT_EQ(o, AttackOutcome::kLost);
}

TEST(AttackDefender, GuardAndMarkTakeTheirSpotsAndChaseABallTheyReachFirst) {
  const sim::Params p = V19();
  const AttackSettings s = Settings(1);
  EXPECT_EQ(ParseDefenderStyle("guard"), DefenderStyle::kGuard);
  EXPECT_THROW(ParseDefenderStyle("zonal"), std::invalid_argument);
  // A1 (player 0) holds the ball 25 m out; A2 (player 1) is the attacker without it.
  auto run = [&](DefenderStyle style, sim::Vec2 def, int cycles) {
    sim::WorldState w = Scene(p, {27.5, 0}, {40, -10}, {def}, {28.1, 0});
    sim::Command cmds[3];
    for (int t = 0; t < cycles; ++t) {
      cmds[2] = DefenderCommand(p, s, w, 2, style);
      sim::Step(p, &w, std::span<const sim::Command>(cmds, 3));
    }
    return w;
  };
  // The guard goes to 5 m in front of the goal centre on the ball's line, and stays.
  const sim::WorldState g = run(DefenderStyle::kGuard, {45, 5}, 40);
  EXPECT_LT((g.players[2].pos - sim::Vec2{47.5, 0}).R(), 1.0);
  // The marker goes to 2 m from A2 towards the ball.
  const sim::Vec2 a2{40, -10};
  const sim::Vec2 mark = a2 + (sim::Vec2{28.1, 0} - a2) * (2.0 / (sim::Vec2{28.1, 0} - a2).R());
  const sim::WorldState m = run(DefenderStyle::kMark, {45, 5}, 40);
  EXPECT_LT((m.players[2].pos - mark).R(), 1.0);
  // A loose ball the defender reaches first: every style goes for it.
  for (DefenderStyle style : {DefenderStyle::kGuard, DefenderStyle::kMark}) {
    sim::WorldState w = Scene(p, {0, 10}, {0, -10}, {{10.0, 0.0}}, {20.0, 3.0});
    sim::Command cmds[3];
    AttackOutcome o = AttackOutcome::kRunning;
    for (int t = 0; t < 200 && o == AttackOutcome::kRunning; ++t) {
      cmds[2] = DefenderCommand(p, s, w, 2, style);
      o = ClassifyCycle(p, s, w, sim::Step(p, &w, std::span<const sim::Command>(cmds, 3)));
    }
    EXPECT_EQ(o, AttackOutcome::kLost) << DefenderStyleName(style);
  }
}

// A policy that plays a fixed script of moves (observation frame), then waits / holds.
class MovesScript : public AttackPolicy {
 public:
  explicit MovesScript(std::vector<int> script) : script_(std::move(script)) {}
  int Choose(const AttackDecision& d, rl::Rng*) override {
    decisions.push_back(d.world->cycle);
    if (next_ < script_.size() && MoveSet::IsBallMove(script_[next_]) == d.obs->has_ball) {
      return script_[next_++];
    }
    return d.obs->has_ball ? MoveSet(2).Id(MoveKind::kHold) : kWait;
  }
  std::vector<int> decisions;

 private:
  std::vector<int> script_;
  size_t next_ = 0;
};

TEST(AttackEpisode, APassReceptionEndsBothMovesAtOnce) {
  const AttackEnv env = MakeAttackEnv("2v1", "v19", "");
  const sim::Params& p = env.params;
  std::unique_ptr<AttackSkills> skills = env.MakeSkills();
  // A1 at (30, 5) with the ball, A2 at (30, -5), the defender far away behind them.
  sim::WorldState w = Scene(p, {30, 5}, {30, -5}, {{0.0, 30.0}}, {30.6, 5.0});
  w.players[0].body = -sim::kPi / 2;  // facing the teammate
  MovesScript passer({kPass});
  MovesScript receiver({kIntercept});
  int reception = -1;
  EpisodeHooks hooks;
  hooks.on_cycle = [&](const sim::WorldState& s) {
    if (reception < 0 && BallHolder(p, s) == 1) reception = s.cycle;
  };
  EpisodeOptions options;
  options.record = true;
  options.hooks = &hooks;
  AttackPolicy* const policies[] = {&passer, &receiver};
  const AttackEpisodeResult r = RunAttackEpisode(env, skills.get(), w, policies, options);
  ASSERT_GT(reception, 0) << "the pass never arrived";
  EXPECT_EQ(r.passes, 1);
  // Both decide in the reception cycle.
  auto decided_at = [](const MovesScript& s, int cycle) {
    for (int c : s.decisions) {
      if (c == cycle) return true;
    }
    return false;
  };
  EXPECT_TRUE(decided_at(passer, reception));
  EXPECT_TRUE(decided_at(receiver, reception));
  // The recorded transitions chain: each one's next observation is the next one's start.
  for (int i = 0; i < env.num_attackers(); ++i) {
    const auto& ts = r.transitions[i];
    ASSERT_FALSE(ts.empty());
    for (size_t k = 0; k + 1 < ts.size(); ++k) {
      EXPECT_EQ(ts[k].outcome, rl::SmdpOutcome::kContinue);
      EXPECT_TRUE(ts[k].next_obs == ts[k + 1].obs);
      EXPECT_GT(ts[k].cost, 0.0);
    }
    EXPECT_NE(ts.back().outcome, rl::SmdpOutcome::kContinue);
    double cost = 0.0;
    for (const rl::SmdpTransition& t : ts) cost += t.cost;
    EXPECT_NEAR(cost, env.settings.step_cost * r.cycles, 1e-12);
  }
}

// Chooses uniformly among the legal moves (the episode's exploration stream).
class RandomPolicy : public AttackPolicy {
 public:
  explicit RandomPolicy(int num_moves) : num_moves_(num_moves) {}
  int Choose(const AttackDecision& d, rl::Rng* rng) override {
    const int first = d.obs->has_ball ? kPass : 0;
    const int count = d.obs->has_ball ? num_moves_ - kPass : kPass;
    return first + rng->UniformInt(count);
  }

 private:
  int num_moves_;
};

// Every task of the table: greedy and random moves play every episode to an end, with every
// attacker deciding and the transitions of each attacker recorded.
TEST(AttackEpisode, EveryPolicyPlaysEveryEpisodeToAnEndInEveryTask) {
  for (const AttackTask& task : AttackTasks()) {
    const AttackEnv env = MakeAttackEnv(task.name, "v19", "");
    const int na = env.num_attackers();
    std::unique_ptr<AttackSkills> skills = env.MakeSkills();
    const AttackPolicies greedy =
        EachAttacker(na, [&env](int) { return std::make_unique<GreedyPolicy>(env); })();
    const AttackPolicies random = EachAttacker(
        na, [&env](int) { return std::make_unique<RandomPolicy>(env.moves.size()); })();
    for (int i = 0; i < 40; ++i) {
      const sim::WorldState start = HeldOutAttackStart(env, 3, i);
      ASSERT_EQ(start.num_players, task.num_attackers + task.num_defenders);
      rl::Rng rng(i, 5);
      for (const AttackPolicies* pol : {&greedy, &random}) {
        EpisodeOptions options;
        options.record = true;
        options.explore = &rng;
        const AttackEpisodeResult r =
            RunAttackEpisode(env, skills.get(), start, PolicyPointers(*pol), options);
        EXPECT_NE(r.outcome, AttackOutcome::kRunning) << task.name;
        EXPECT_GE(r.cycles, 1);
        EXPECT_LE(r.cycles, env.settings.max_cycles);
        EXPECT_GE(r.decisions, na);
        ASSERT_EQ(static_cast<int>(r.transitions.size()), na);
        for (const auto& ts : r.transitions) EXPECT_FALSE(ts.empty()) << task.name;
        const bool goal = r.outcome == AttackOutcome::kGoal;
        EXPECT_DOUBLE_EQ(r.cost, env.settings.step_cost * r.cycles + (goal ? 0.0 : 1.0));
      }
    }
  }
}

TEST(AttackEval, IsIdenticalForAnyThreadCount) {
  const AttackEnv env = MakeAttackEnv("3v2", "v19", "");
  const PolicyFactory greedy = EachAttacker(
      env.num_attackers(), [&env](int) { return std::make_unique<GreedyPolicy>(env); });
  AttackEvalSettings e;
  e.episodes = 60;
  e.threads = 1;
  const AttackEvalResult one = EvaluateAttack(env, greedy, e);
  e.threads = 2;
  const AttackEvalResult two = EvaluateAttack(env, greedy, e);
  ASSERT_EQ(one.episodes.size(), two.episodes.size());
  for (size_t i = 0; i < one.episodes.size(); ++i) {
    EXPECT_EQ(one.episodes[i].outcome, two.episodes[i].outcome) << i;
    EXPECT_EQ(one.episodes[i].cycles, two.episodes[i].cycles) << i;
  }
  EXPECT_EQ(one.summary, two.summary);
}

// The start sampler finishes at every corner of the parameter ranges, 2v1 and 2v2, with finite
// starts (its draws do not depend on the parameters).
TEST(AttackTaskTest, StartSamplerFinishesAtEveryParameterCorner) {
  for (int defenders : {1, 2}) {
    const AttackSettings s = Settings(defenders);
    const std::vector<std::string> threw = skills::testing::SampleAtEveryCorner(
        "attack", [](const sim::Params& p) { return p; },
        [&](const sim::Params& p, uint64_t seed) { return SampleAttackStart(p, s, seed, seed); },
        [](const sim::WorldState& w) {
          bool ok = skills::testing::Finite(w.ball);
          for (int i = 0; i < w.num_players; ++i) ok = ok && skills::testing::Finite(w.players[i]);
          return ok;
        },
        /*starts=*/50);
    EXPECT_TRUE(threw.empty()) << threw.front();
  }
}

// Valid settings that no placement can meet (defenders a few metres from the ball on the line to
// the goal, but at least 10 m from it) end the sampler with its one-line error instead of an
// endless loop.
TEST(AttackTaskTest, StartSamplerGivesUpOnSettingsNoPlacementMeets) {
  AttackSettings s = Settings(2);
  s.def_fraction_min = 0.05;
  s.def_fraction_max = 0.05;
  s.def_offset_max = 0.0;
  s.def_ball_min_dist = 10.0;
  ASSERT_NO_THROW(ValidateAttackSettings(s));
  try {
    SampleAttackStart(V19(), s, 1, 1);
    ADD_FAILURE() << "no StartStateError";
  } catch (const skills::StartStateError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "attack start sampler: no start state in 100000 draws (every player inside the "
        "pitch, every attacker but A1 in the attacking half, players at least min_separation = 2 m "
        "apart and defenders at least def_ball_min_dist = 10 m from the ball)");
  }
}

// The script baseline: the first with-ball decision (A1's, at the start) is the pass to the
// nearest teammate, every later with-ball decision the shot at the goal centre, in every task.
TEST(ScriptBaseline, PassesAtOnceThenShootsAtTheCentre) {
  for (const char* name : {"2v1", "3v2"}) {
    const AttackEnv env = MakeAttackEnv(name, "v19", "");
    std::unique_ptr<AttackSkills> skills = env.MakeSkills();
    const AttackPolicies script = EachAttacker(
        env.num_attackers(), [&env](int) { return std::make_unique<ScriptPolicy>(env); })();
    int with_ball = 0;
    for (int i = 0; i < 20; ++i) {
      std::vector<std::string> moves;
      EpisodeHooks hooks;
      hooks.on_decision = [&](const sim::WorldState& w, int attacker, int move) {
        if (MoveSet::IsBallMove(move))
          moves.push_back(std::to_string(w.cycle) + ":" + std::to_string(attacker) + ":" +
                          env.moves.Name(move));
      };
      EpisodeOptions options;
      options.hooks = &hooks;
      RunAttackEpisode(env, skills.get(), HeldOutAttackStart(env, 3, i), PolicyPointers(script),
                       options);
      ASSERT_FALSE(moves.empty());
      EXPECT_EQ(moves[0], std::string("0:0:") + env.moves.Name(kPass)) << name << " " << i;
      for (size_t k = 1; k < moves.size(); ++k) {
        EXPECT_NE(moves[k].find(":shoot-middle"), std::string::npos) << moves[k];
      }
      with_ball += static_cast<int>(moves.size());
    }
    EXPECT_GT(with_ball, 20) << name;  // receivers got the ball and shot
  }
}

}  // namespace
}  // namespace stormer::tactics
