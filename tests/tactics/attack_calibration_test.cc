// The frozen attack task and baselines (README "Calibration"; issue: the attack as a real
// benchmark): the task's numbers, and the baselines' goals on calibration set 2, where the start
// sampler was tuned with greedy alone to bring it within 5 points of the paper's 35 % (2v1) and
// 10 % (2v2) before any learned training. A change to the sampler, the defenders, the moves, the
// skills or a baseline changes these counts: that is a new task, and every shipped tactic net
// must be trained again (their files record the settings and are refused otherwise).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tactics/attack_env.h"
#include "tactics/attack_estimates.h"
#include "tactics/attack_eval.h"
#include "tactics/attack_policy.h"

namespace stormer::tactics {
namespace {

TEST(AttackCalibration, TheTaskNumbersAreFrozen) {
  const std::string common =
      " step_cost=0.002 max_cycles=300 a1_goal_dist=[27,37] a1_bearing_max_deg=40 "
      "ball_offset=0.7 body_spread_deg=45 a2_dist=[5,15] def_fraction=[0.25,0.6] "
      "def_offset_max=5 min_separation=2 def_ball_min_dist=3 turn_threshold_deg=10 "
      "reach_horizon=60";
  EXPECT_EQ(DescribeAttackSettings(FindAttackTask("2v1").Settings()), "num_defenders=1" + common);
  EXPECT_EQ(DescribeAttackSettings(FindAttackTask("2v2").Settings()), "num_defenders=2" + common);
  EXPECT_EQ(DescribeAttackSettings(FindAttackTask("3v2").Settings()),
            "num_attackers=3 num_defenders=2" + common);
  // The baselines' frozen knobs.
  EXPECT_EQ(GreedyOptions{}.shot_margin, 0.0);
  EXPECT_EQ(EstimateModel{}.kick_delay, 0);
  const RulesOptions r;
  EXPECT_EQ(r.shot_margin, 0.0);
  EXPECT_EQ(r.pass_margin, 5);
  EXPECT_EQ(r.pass_gain, 5.0);
  EXPECT_EQ(r.lane_weight, 2.0);
}

// Episodes 0..episodes-1 of held-out set `set` with every attacker playing `baseline`.
AttackEvalResult PlayBaseline(const AttackEnv& env, const std::string& baseline, uint64_t set,
                              int episodes) {
  const AttackBaselineDef* def = FindAttackBaseline(baseline);
  EXPECT_NE(def, nullptr) << baseline;
  AttackEvalSettings e;
  e.set = set;
  e.episodes = episodes;
  return EvaluateAttack(
      env, EachAttacker(env.num_attackers(), [&env, def](int) { return def->make(env); }), e);
}

// Goals on the calibration set 2: neither the benchmark set (1) nor the progress set (0).
int Goals(const AttackEnv& env, const std::string& baseline, int episodes) {
  return static_cast<int>(PlayBaseline(env, baseline, 2, episodes).summary.successes);
}

TEST(AttackCalibration, GreedyIsWithinFivePointsOfThePaperOnTheCalibrationSet) {
  const AttackEnv a = MakeAttackEnv("2v1", "v19", "");
  const AttackEnv b = MakeAttackEnv("2v2", "v19", "");
  const int g1 = Goals(a, "greedy", 2000);
  const int g2 = Goals(b, "greedy", 2000);
  EXPECT_EQ(g1, 748);  // 37.4 %
  EXPECT_EQ(g2, 184);  // 9.2 %
  EXPECT_LE(std::fabs(g1 / 2000.0 - 0.35), 0.05);
  EXPECT_LE(std::fabs(g2 / 2000.0 - 0.10), 0.05);
}

TEST(AttackCalibration, TheOtherBaselinesAreFrozen) {
  const AttackEnv a = MakeAttackEnv("2v1", "v19", "");
  const AttackEnv b = MakeAttackEnv("2v2", "v19", "");
  const AttackEnv c = MakeAttackEnv("3v2", "v19", "");
  EXPECT_EQ(Goals(a, "script", 2000), 584);
  EXPECT_EQ(Goals(b, "script", 2000), 270);
  EXPECT_EQ(Goals(a, "rules", 2000), 1066);
  EXPECT_EQ(Goals(b, "rules", 2000), 577);
  EXPECT_EQ(Goals(c, "greedy", 2000), 200);
}

// Episodes of held-out set 1 (of 300) whose noise-free run separated coincident objects at a
// random angle, with every attacker playing `baseline`.
int RandomSeparations(AttackEnv env, const std::string& baseline) {
  env.params.ball_rand = 0.0;
  env.params.player_rand = 0.0;
  env.params.kick_rand = 0.0;
  int random = 0;
  for (const AttackEpisodeRecord& episode : PlayBaseline(env, baseline, 1, 300).episodes) {
    random += episode.random_separation;
  }
  return random;
}

// The second freeze's reason: with the ball 0.6 m in front of A1 at rest, exactly one
// full-power dash from rest, a first-cycle dribble put A1's centre on the ball's, which the
// server separates at a random angle of its own: a noise-free episode could then not be
// reproduced on rcssserver (issue: play on the real rcssserver). No baseline's noise-free
// episode separates coincident objects at a random angle now.
TEST(AttackCalibration, NoNoiseFreeEpisodeSeparatesCoincidentObjectsAtRandom) {
  for (const char* task : {"2v1", "2v2", "3v2"}) {
    const AttackEnv env = MakeAttackEnv(task, "v19", "");
    for (const AttackBaselineDef& b : AttackBaselines()) {
      EXPECT_EQ(RandomSeparations(env, b.name), 0) << task << " " << b.name;
    }
  }
  // The same starts with the ball at 0.6 m, for contrast: greedy's first dribble lands on it.
  AttackSettings old = FindAttackTask("2v1").Settings();
  old.ball_offset = 0.6;
  EXPECT_GT(RandomSeparations(MakeAttackEnv(old, sim::LoadPreset("v19")), "greedy"), 30);
}

// The estimates on scenes whose answer is plain (observation frame: goal centre at the origin).
Eigen::VectorXd Scene(const ObsLayout& L, sim::Vec2 ball, sim::Vec2 self, sim::Vec2 mate,
                      std::initializer_list<sim::Vec2> defenders) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(L.Size());
  v[0] = ball.x;
  v[1] = ball.y;
  v[ObsLayout::Self()] = self.x;
  v[ObsLayout::Self() + 1] = self.y;
  v[ObsLayout::Self() + 4] = -1.0;  // facing the goal
  v[L.Mate(0)] = mate.x;
  v[L.Mate(0) + 1] = mate.y;
  v[L.Mate(0) + 4] = -1.0;
  int k = 0;
  for (sim::Vec2 d : defenders) {
    v[L.Defender(k)] = d.x;
    v[L.Defender(k) + 1] = d.y;
    ++k;
  }
  return v;
}

TEST(AttackEstimatesTest, AShotPastNobodyIsOpenAndOneThroughADefenderIsNot) {
  const sim::Params p = sim::LoadPreset("v19");
  const MoveRules rules;
  const ObsLayout L(2, 1);
  // The defender far off to the side: every shot from 15 m is open.
  const Eigen::VectorXd open = Scene(L, {15, 0}, {15.6, 0}, {20, -10}, {{15, 30}});
  const AttackEstimates e1(p, rules, L, open);
  for (int shot = 0; shot < kNumShots; ++shot) EXPECT_GT(e1.ShotClearance({15, 0}, shot), 0.0);
  // The defender on the goal line in front of the middle: the middle shot is blocked, and the
  // best shot is one at a post.
  const Eigen::VectorXd blocked = Scene(L, {15, 0}, {15.6, 0}, {20, -10}, {{2, 0}});
  const AttackEstimates e2(p, rules, L, blocked);
  EXPECT_LT(e2.ShotClearance({15, 0}, 1), 0.0);
  double c = 0.0;
  EXPECT_NE(e2.BestShot({15, 0}, &c), 1);
  // From 45 m a shot stops before the line.
  EXPECT_EQ(e1.ShotClearance({45, 0}, 1), -AttackEstimates::kNoShot);
}

TEST(AttackEstimatesTest, APassArrivesFirstUnlessADefenderStandsInItsLane) {
  const sim::Params p = sim::LoadPreset("v19");
  const MoveRules rules;
  const ObsLayout L(2, 1);
  const Eigen::VectorXd clear = Scene(L, {20, 0}, {20.6, 0}, {20, -12}, {{5, 20}});
  EXPECT_GT(AttackEstimates(p, rules, L, clear).EstimatePass(0).margin(), 5);
  const Eigen::VectorXd cut = Scene(L, {20, 0}, {20.6, 0}, {20, -12}, {{20, -5}});
  EXPECT_LT(AttackEstimates(p, rules, L, cut).EstimatePass(0).margin(), 0);
}

TEST(AttackEstimatesTest, TheSupportSpotIsAheadAndAcross) {
  EXPECT_EQ(SupportSpot({25, 5}).x, 17.0);
  EXPECT_EQ(SupportSpot({25, 5}).y, -7.0);
  EXPECT_EQ(SupportSpot({10, 30}).x, 8.0);
  EXPECT_EQ(SupportSpot({10, 30}).y, 18.0);
  EXPECT_EQ(SupportAnchor({17, -7}, {25, 5}), kWait);
  EXPECT_NE(SupportAnchor({25, 10}, {25, 5}), kWait);
}

}  // namespace
}  // namespace stormer::tactics
