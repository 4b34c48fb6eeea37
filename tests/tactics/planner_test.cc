// Tests of the rollout planner (tactics/planner_policy.h).
#include <gtest/gtest.h>

#include <stdexcept>

#include "tactics/attack_eval.h"
#include "tactics/planner_policy.h"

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

}  // namespace
}  // namespace stormer::tactics
