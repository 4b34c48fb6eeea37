// Tests of the rollout planner (tactics/planner_policy.h) and of the rollouts it shares with the
// rollout learner (tactics/rollout.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include "tactics/attack_eval.h"
#include "tactics/attack_observation.h"
#include "tactics/planner_policy.h"
#include "tactics/rollout.h"

namespace stormer::tactics {
namespace {

TEST(PlannerPolicy, IsIdenticalForAnyThreadCountAndRefusesBadArguments) {
  const AttackEnv env = MakeAttackEnv("2v1", "v19", "");
  EXPECT_THROW(PlannerPolicy(env, "oracle", 2), std::invalid_argument);
  EXPECT_THROW(PlannerPolicy(env, "rules", 0), std::invalid_argument);
  const PolicyFactory planner = EachAttacker(env.num_attackers(), [&env](int) {
    return std::make_unique<PlannerPolicy>(env, "rules", 1);
  });
  AttackEvalSettings e;
  e.set = 2;
  e.episodes = 8;
  e.threads = 1;
  const AttackEvalResult one = EvaluateAttack(env, planner, e);
  e.threads = 2;
  const AttackEvalResult two = EvaluateAttack(env, planner, e);
  ASSERT_EQ(one.episodes.size(), two.episodes.size());
  for (size_t i = 0; i < one.episodes.size(); ++i) {
    EXPECT_EQ(one.episodes[i].outcome, two.episodes[i].outcome) << i;
    EXPECT_EQ(one.episodes[i].cycles, two.episodes[i].cycles) << i;
  }
}

// With rollouts, the planner improves on its base: on the same 40 episodes of the calibration
// set it scores at least as often as rules (one step of policy iteration; measured 2v2, 4
// rollouts: 57.5 % against 31.5 % on 200 episodes of set 1).
TEST(PlannerPolicy, ScoresAtLeastAsOftenAsItsBase) {
  const AttackEnv env = MakeAttackEnv("2v2", "v19", "");
  AttackEvalSettings e;
  e.set = 2;
  e.episodes = 40;
  const AttackEvalResult base = EvaluateAttack(
      env,
      EachAttacker(env.num_attackers(), [&env](int) { return std::make_unique<RulesPolicy>(env); }),
      e);
  const AttackEvalResult planner = EvaluateAttack(
      env,
      EachAttacker(env.num_attackers(),
                   [&env](int) { return std::make_unique<PlannerPolicy>(env, "rules", 2); }),
      e);
  EXPECT_GE(planner.summary.successes, base.summary.successes);
}

// A recorded episode keeps, beside each transition, the world where its attacker decided: the
// world's observation is the transition's, and a rollout from it that forces the move played
// there, with the episode's own noise stream, replays the rest of the episode exactly.
TEST(Rollout, ReplaysAnEpisodeFromItsRecordedDecisionWorlds) {
  const AttackEnv env = MakeAttackEnv("2v2", "v19", "");
  std::unique_ptr<AttackSkills> skills = env.MakeSkills();
  const AttackBaselineDef& rules = *FindAttackBaseline("rules");
  const AttackPolicies policies =
      EachAttacker(env.num_attackers(), [&](int) { return rules.make(env); })();
  int checked = 0;
  for (int i = 0; i < 10; ++i) {
    sim::WorldState start = HeldOutAttackStart(env, 2, i);
    const uint64_t seed = 1000 + static_cast<uint64_t>(i);
    start.rng.Seed(seed);
    EpisodeOptions options;
    options.record = true;
    const AttackEpisodeResult played =
        RunAttackEpisode(env, skills.get(), start, PolicyPointers(policies), options);
    for (int a = 0; a < env.num_attackers(); ++a) {
      const auto& transitions = played.transitions[static_cast<size_t>(a)];
      const auto& worlds = played.decision_worlds[static_cast<size_t>(a)];
      ASSERT_EQ(worlds.size(), transitions.size()) << i << " " << a;
      for (size_t k = 0; k < worlds.size(); ++k) {
        const AttackObservation obs = Observe(env.params, env.settings, worlds[k], a);
        ASSERT_EQ(obs.v, transitions[k].obs) << i << " " << a << " " << k;
      }
    }
    // From the start, forcing A1's own first move with the same noise is the same episode.
    ASSERT_FALSE(played.transitions[0].empty());
    const AttackEpisodeResult again =
        Rollout(env, skills.get(), start, 0, played.transitions[0][0].action, rules, seed);
    EXPECT_EQ(again.outcome, played.outcome) << i;
    EXPECT_EQ(again.cycles, played.cycles) << i;
    EXPECT_EQ(again.decisions, played.decisions) << i;
    ++checked;
  }
  EXPECT_EQ(checked, 10);
}

// The rollout depends on the forced move and the seed, and on nothing else.
TEST(Rollout, IsAFunctionOfTheWorldTheMoveAndTheSeed) {
  const AttackEnv env = MakeAttackEnv("2v1", "v19", "");
  std::unique_ptr<AttackSkills> skills = env.MakeSkills();
  const AttackBaselineDef& rules = *FindAttackBaseline("rules");
  int differ_by_move = 0;
  for (int i = 0; i < 20; ++i) {
    const sim::WorldState start = HeldOutAttackStart(env, 2, i);
    const AttackObservation obs = Observe(env.params, env.settings, start, 0);
    ASSERT_TRUE(obs.has_ball);
    std::vector<int> cycles;
    for (int m = 0; m < env.moves.size(); ++m) {
      if (!MoveSet::IsBallMove(m)) continue;
      const AttackEpisodeResult r1 = Rollout(env, skills.get(), start, 0, m, rules, 7);
      const AttackEpisodeResult r2 = Rollout(env, skills.get(), start, 0, m, rules, 7);
      EXPECT_EQ(r1.outcome, r2.outcome);
      EXPECT_EQ(r1.cycles, r2.cycles);
      EXPECT_EQ(r1.cost, r2.cost);
      cycles.push_back(r1.cycles);
    }
    if (std::count(cycles.begin(), cycles.end(), cycles.front()) !=
        static_cast<std::ptrdiff_t>(cycles.size())) {
      ++differ_by_move;
    }
  }
  EXPECT_GT(differ_by_move, 10);
  const sim::WorldState start = HeldOutAttackStart(env, 2, 0);
  EXPECT_NE(DecisionKey(start, 0), DecisionKey(start, 1));
  sim::WorldState moved = start;
  moved.ball.pos.x += 1e-9;
  EXPECT_NE(DecisionKey(start, 0), DecisionKey(moved, 0));
}

}  // namespace
}  // namespace stormer::tactics
