// Tests of the task table (tactics/attack_task.h), the move table (tactics/moves.h) and the
// observation layout (tactics/attack_observation.h) for N attackers against M defenders.
#include "tactics/moves.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "tactics/attack_observation.h"
#include "tactics/attack_task.h"

namespace stormer::tactics {
namespace {

TEST(AttackTaskTable, ParsesItsNamesInOnePlaceAndRefusesOthers) {
  std::vector<std::string> names;
  for (const AttackTask& t : AttackTasks()) {
    names.push_back(t.name);
    EXPECT_EQ(&FindAttackTask(t.name), &t);
    EXPECT_EQ(AttackTaskName(t.Settings()), t.name);
    EXPECT_NO_THROW(ValidateAttackSettings(t.Settings()));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"2v1", "2v2", "3v2", "3v3", "4v3"}));
  EXPECT_EQ(AttackTaskNames(), "2v1, 2v2, 3v2, 3v3, 4v3");
  EXPECT_EQ(FindAttackTask("2v1").paper_learned_rate, 0.85);
  EXPECT_EQ(FindAttackTask("2v2").paper_greedy_rate, 0.10);
  EXPECT_LT(FindAttackTask("3v2").paper_learned_rate, 0.0);
  for (const char* bad : {"", "2v", "5v1", "2v1 ", "1v1"}) {
    try {
      FindAttackTask(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("one of 2v1, 2v2, 3v2, 3v3, 4v3"), std::string::npos);
    }
  }
  // The 2v1 / 2v2 settings text (stored in the shipped net files) does not mention the attackers.
  EXPECT_EQ(DescribeAttackSettings(FindAttackTask("2v2").Settings()).rfind("num_defenders=2 ", 0),
            0u);
  EXPECT_EQ(
      DescribeAttackSettings(FindAttackTask("3v2").Settings()).rfind("num_attackers=3 num_def", 0),
      0u);
}

// The 2-attacker ids and names are the paper reconstruction's, unchanged.
TEST(MoveSetTest, TwoAttackersKeepTheFirstVersionsIdsAndNames) {
  const MoveSet m(2);
  ASSERT_EQ(m.size(), 23);
  std::vector<std::string> names;
  for (int id = 0; id < m.size(); ++id) names.push_back(m.Name(id));
  EXPECT_EQ(names,
            (std::vector<std::string>{
                "intercept",    "go-0",        "go-1",      "go-2",      "go-3",      "go-4",
                "go-5",         "go-6",        "go-7",      "wait",      "pass",      "shoot-left",
                "shoot-middle", "shoot-right", "dribble-0", "dribble-1", "dribble-2", "dribble-3",
                "dribble-4",    "dribble-5",   "dribble-6", "dribble-7", "hold"}));
  EXPECT_EQ(m.Id(MoveKind::kShoot, 0), 11);
  EXPECT_EQ(m.Id(MoveKind::kDribble, 0), 14);
  EXPECT_EQ(m.Id(MoveKind::kHold), 22);
  EXPECT_EQ(m.Mirror(11), 13);
  EXPECT_EQ(m.Mirror(12), 12);
  EXPECT_EQ(m.Mirror(kGo0 + 1), kGo0 + 7);
  EXPECT_EQ(m.Mirror(14 + 2), 14 + 6);
  EXPECT_EQ(m.Mirror(kGo0), kGo0);
  EXPECT_EQ(m.Mirror(14 + 4), 14 + 4);
  EXPECT_EQ(m.num_ball_moves(), 13);
}

TEST(MoveSetTest, OnePassPerTeammateAndMirrorIsAnInvolution) {
  for (int na = 2; na <= kMaxAttackers; ++na) {
    const MoveSet m(na);
    EXPECT_EQ(m.size(), 22 + na - 1);
    EXPECT_LE(m.size(), kMaxMoves);
    std::set<std::string> names;
    int passes = 0;
    for (int id = 0; id < m.size(); ++id) {
      names.insert(m.Name(id));
      EXPECT_EQ(m.Mirror(m.Mirror(id)), id);
      EXPECT_EQ(m.Kind(m.Mirror(id)), m.Kind(id));
      EXPECT_EQ(MoveSet::IsBallMove(id), m.Kind(id) >= MoveKind::kPass);
      EXPECT_EQ(m.Id(m[id].kind, m[id].index), id);
      if (m.Kind(id) == MoveKind::kPass) ++passes;
    }
    EXPECT_EQ(static_cast<int>(names.size()), m.size());  // names are unique
    EXPECT_EQ(passes, na - 1);
  }
  EXPECT_EQ(MoveSet(3).Name(10), "pass-1");
  EXPECT_EQ(MoveSet(3).Name(11), "pass-2");
  EXPECT_EQ(MoveSet(3).Name(12), "shoot-left");
  EXPECT_THROW(MoveSet(1), std::invalid_argument);
  EXPECT_THROW(MoveSet(kMaxAttackers + 1), std::invalid_argument);
}

TEST(ObsLayoutTest, TwoAttackersKeepThePapersIndicesAndLargerTasksAppend) {
  for (int nd : {1, 2}) {
    const ObsLayout l(2, nd);
    EXPECT_EQ(l.Mate(0), 10);
    EXPECT_EQ(l.Defender(0), 16);
    EXPECT_EQ(l.SelfBall(), 16 + 4 * nd);
    EXPECT_EQ(l.MateBall(0), 17 + 4 * nd);
    EXPECT_EQ(l.Time(), 18 + 4 * nd);
    EXPECT_EQ(l.ReachSelf(), 19 + 4 * nd);
    EXPECT_EQ(l.ReachMate(0), 20 + 4 * nd);
    EXPECT_EQ(l.ReachDefender(), 21 + 4 * nd);
    EXPECT_EQ(l.Size(), 22 + 4 * nd);
  }
  const ObsLayout l(3, 2);
  EXPECT_EQ(l.Mate(1), 16);
  EXPECT_EQ(l.Defender(0), 22);
  EXPECT_EQ(l.Defender(1), 26);
  EXPECT_EQ(l.SelfBall(), 30);
  EXPECT_EQ(l.MateBall(1), 32);
  EXPECT_EQ(l.Time(), 33);
  EXPECT_EQ(l.ReachMate(1), 36);
  EXPECT_EQ(l.ReachDefender(), 37);
  EXPECT_EQ(l.Size(), 38);
  const AttackFeatureMap map(sim::LoadPreset("v19"), FindAttackTask("3v2").Settings());
  const std::vector<std::string> n = map.FeatureNames(-1);
  ASSERT_EQ(static_cast<int>(n.size()), 38 + kMoveFeatures);
  EXPECT_EQ(n[l.Mate(1)], "mate2_x");
  EXPECT_EQ(n[l.MateBall(0)], "mate1_ball");
  EXPECT_EQ(n[l.ReachMate(1)], "reach_mate2");
  EXPECT_EQ(n[l.ReachDefender()], "reach_def");
}

sim::WorldState ThreeAttackers(const sim::Params& p) {
  sim::WorldState w = sim::MakeWorld(p, 3);
  w.AddPlayer(p, sim::Side::kLeft, 1, {30.0, 0.0}, 0.0);
  w.AddPlayer(p, sim::Side::kLeft, 2, {30.0, 9.0}, 0.0);
  w.AddPlayer(p, sim::Side::kLeft, 3, {30.0, -4.0}, 0.0);
  w.AddPlayer(p, sim::Side::kRight, 1, {40.0, 0.0}, sim::kPi);
  w.AddPlayer(p, sim::Side::kRight, 2, {45.0, 3.0}, sim::kPi);
  w.ball.pos = {30.6, 0.0};
  return w;
}

TEST(ObserveTest, TeammatesNearestFirstAndTheFastestRuleBreaksTiesByIndex) {
  const sim::Params p = sim::LoadPreset("v19");
  const AttackSettings s = FindAttackTask("3v2").Settings();
  const sim::WorldState w = ThreeAttackers(p);
  int mates[kMaxAttackers];
  SortedTeammates(w, 3, 0, mates);
  EXPECT_EQ(mates[0], 2);  // 4 m away
  EXPECT_EQ(mates[1], 1);  // 9 m away
  const AttackObservation o = Observe(p, s, w, 0);
  const ObsLayout l(s);
  EXPECT_EQ(o.mates[0], 2);
  EXPECT_FALSE(o.mirrored);             // the ball's y is 0
  EXPECT_EQ(o.v[l.Mate(0) + 1], -4.0);  // player 2, at the field's y = -4
  EXPECT_EQ(o.v[l.SelfBall()], 1.0);
  EXPECT_EQ(o.v[l.MateBall(0)], 0.0);
  EXPECT_TRUE(ReachesBallFirst(o, l));
  // Equal reach with the nearest teammate: the lower player index goes.
  AttackObservation tie = o;
  tie.v[l.ReachMate(0)] = tie.v[l.ReachSelf()];
  tie.v[l.ReachMate(1)] = tie.v[l.ReachSelf()] + 5.0;
  EXPECT_TRUE(ReachesBallFirst(tie, l));  // self 0, tied with player 2
  tie.self = 1;
  tie.mates = {2, 0};
  EXPECT_TRUE(ReachesBallFirst(tie, l));  // self 1, tied with player 2
  tie.mates = {0, 2};
  EXPECT_FALSE(ReachesBallFirst(tie, l));  // self 1, tied with player 0
  tie.v[l.ReachMate(0)] = tie.v[l.ReachSelf()] - 1.0;
  tie.mates = {2, 0};
  EXPECT_FALSE(ReachesBallFirst(tie, l));  // a teammate is faster
}

}  // namespace
}  // namespace stormer::tactics
