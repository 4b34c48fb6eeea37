// Tests of libsim/play_mode.h/.cc: printed names and their round trip, the .rcg ids of RCG.md §7,
// Sided(), and the KickForbidden (PHYSICS.md §5.1) and ClockStopped (§3 B2, RCG.md §8) sets.
#include "libsim/play_mode.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <string_view>

namespace stormer::sim {
namespace {

constexpr int kNumModes = 52;  // ids 0..51

PlayMode Mode(int id) { return static_cast<PlayMode>(id); }

TEST(PlayModeTest, EveryNameRoundTripsAndNamesAreUnique) {
  std::set<std::string_view> seen;
  for (int id = 0; id < kNumModes; ++id) {
    SCOPED_TRACE(id);
    const std::string_view name = PlayModeName(Mode(id));
    EXPECT_FALSE(name.empty());
    EXPECT_TRUE(seen.insert(name).second) << "duplicate name " << name;
    const std::optional<PlayMode> back = ParsePlayMode(name);
    ASSERT_TRUE(back.has_value()) << name;
    EXPECT_EQ(static_cast<int>(*back), id) << name;
  }
  EXPECT_EQ(seen.size(), static_cast<size_t>(kNumModes));
}

TEST(PlayModeTest, UnknownNamesAreRejected) {
  for (std::string_view bad :
       {"", "Play_On", "play_on ", " play_on", "playon", "after_goal_l", "goal_x", "kick_off",
        "illegal_defense_c", "penalty_score", "foul_ball_out_l"}) {
    EXPECT_FALSE(ParsePlayMode(bad).has_value()) << "'" << bad << "'";
  }
  // A string_view that is a prefix of a longer buffer compares by its own length only.
  const std::string buffer = "play_on_and_more";
  EXPECT_EQ(ParsePlayMode(std::string_view(buffer).substr(0, 7)), PlayMode::kPlayOn);
}

TEST(PlayModeTest, OutOfRangeIdPrintsUnknown) {
  EXPECT_EQ(PlayModeName(Mode(52)), "unknown");
  EXPECT_EQ(PlayModeName(Mode(255)), "unknown");
}

struct IdCase {
  std::string_view name;
  int id;
  PlayMode mode;
};

TEST(PlayModeTest, NumericIdsMatchRcgSection7) {
  const IdCase cases[] = {
      {"unknown", 0, PlayMode::kUnknown},
      {"before_kick_off", 1, PlayMode::kBeforeKickOff},
      {"time_over", 2, PlayMode::kTimeOver},
      {"play_on", 3, PlayMode::kPlayOn},
      {"kick_off_l", 4, PlayMode::kKickOffL},
      {"kick_off_r", 5, PlayMode::kKickOffR},
      {"kick_in_l", 6, PlayMode::kKickInL},
      {"kick_in_r", 7, PlayMode::kKickInR},
      {"free_kick_l", 8, PlayMode::kFreeKickL},
      {"free_kick_r", 9, PlayMode::kFreeKickR},
      {"corner_kick_l", 10, PlayMode::kCornerKickL},
      {"corner_kick_r", 11, PlayMode::kCornerKickR},
      {"goal_kick_l", 12, PlayMode::kGoalKickL},
      {"goal_kick_r", 13, PlayMode::kGoalKickR},
      {"goal_l", 14, PlayMode::kAfterGoalL},
      {"goal_r", 15, PlayMode::kAfterGoalR},
      {"drop_ball", 16, PlayMode::kDropBall},
      {"offside_l", 17, PlayMode::kOffsideL},
      {"offside_r", 18, PlayMode::kOffsideR},
      {"penalty_kick_l", 19, PlayMode::kPenaltyKickL},
      {"penalty_kick_r", 20, PlayMode::kPenaltyKickR},
      {"first_half_over", 21, PlayMode::kFirstHalfOver},
      {"pause", 22, PlayMode::kPause},
      {"human_judge", 23, PlayMode::kHumanJudge},
      {"foul_charge_l", 24, PlayMode::kFoulChargeL},
      {"foul_charge_r", 25, PlayMode::kFoulChargeR},
      {"foul_push_l", 26, PlayMode::kFoulPushL},
      {"foul_push_r", 27, PlayMode::kFoulPushR},
      {"foul_multiple_attack_l", 28, PlayMode::kFoulMultipleAttackL},
      {"foul_multiple_attack_r", 29, PlayMode::kFoulMultipleAttackR},
      {"foul_ballout_l", 30, PlayMode::kFoulBallOutL},
      {"foul_ballout_r", 31, PlayMode::kFoulBallOutR},
      {"back_pass_l", 32, PlayMode::kBackPassL},
      {"back_pass_r", 33, PlayMode::kBackPassR},
      {"free_kick_fault_l", 34, PlayMode::kFreeKickFaultL},
      {"free_kick_fault_r", 35, PlayMode::kFreeKickFaultR},
      {"catch_fault_l", 36, PlayMode::kCatchFaultL},
      {"catch_fault_r", 37, PlayMode::kCatchFaultR},
      {"indirect_free_kick_l", 38, PlayMode::kIndirectFreeKickL},
      {"indirect_free_kick_r", 39, PlayMode::kIndirectFreeKickR},
      {"penalty_setup_l", 40, PlayMode::kPenaltySetupL},
      {"penalty_setup_r", 41, PlayMode::kPenaltySetupR},
      {"penalty_ready_l", 42, PlayMode::kPenaltyReadyL},
      {"penalty_ready_r", 43, PlayMode::kPenaltyReadyR},
      {"penalty_taken_l", 44, PlayMode::kPenaltyTakenL},
      {"penalty_taken_r", 45, PlayMode::kPenaltyTakenR},
      {"penalty_miss_l", 46, PlayMode::kPenaltyMissL},
      {"penalty_miss_r", 47, PlayMode::kPenaltyMissR},
      {"penalty_score_l", 48, PlayMode::kPenaltyScoreL},
      {"penalty_score_r", 49, PlayMode::kPenaltyScoreR},
      {"illegal_defense_l", 50, PlayMode::kIllegalDefenseL},
      {"illegal_defense_r", 51, PlayMode::kIllegalDefenseR},
  };
  for (const IdCase& c : cases) {
    SCOPED_TRACE(std::string(c.name));
    EXPECT_EQ(static_cast<int>(c.mode), c.id);
    EXPECT_EQ(PlayModeName(c.mode), c.name);
    EXPECT_EQ(ParsePlayMode(c.name), c.mode);
  }
}

TEST(PlayModeTest, SidedPicksTheRightVariant) {
  const PlayMode bases[] = {
      PlayMode::kKickOffL,    PlayMode::kKickInL,           PlayMode::kFreeKickL,
      PlayMode::kCornerKickL, PlayMode::kGoalKickL,         PlayMode::kAfterGoalL,
      PlayMode::kOffsideL,    PlayMode::kIndirectFreeKickL, PlayMode::kCatchFaultL,
      PlayMode::kBackPassL,   PlayMode::kIllegalDefenseL};
  for (PlayMode base : bases) {
    const std::string name(PlayModeName(base));
    SCOPED_TRACE(name);
    ASSERT_EQ(name.substr(name.size() - 2), "_l");
    EXPECT_EQ(Sided(base, Side::kLeft), base);
    const PlayMode r = Sided(base, Side::kRight);
    EXPECT_EQ(PlayModeName(r), name.substr(0, name.size() - 2) + "_r");
  }
}

TEST(PlayModeTest, KickForbiddenSetIsPhysicsSection5) {
  // PHYSICS.md §5.1: before_kick_off, after_goal, offside, illegal_defense, foul_charge,
  // foul_push, back_pass, free_kick_fault, catch_fault, time_over.
  const std::set<PlayMode> forbidden = {
      PlayMode::kBeforeKickOff,   PlayMode::kTimeOver,        PlayMode::kAfterGoalL,
      PlayMode::kAfterGoalR,      PlayMode::kOffsideL,        PlayMode::kOffsideR,
      PlayMode::kIllegalDefenseL, PlayMode::kIllegalDefenseR, PlayMode::kFoulChargeL,
      PlayMode::kFoulChargeR,     PlayMode::kFoulPushL,       PlayMode::kFoulPushR,
      PlayMode::kBackPassL,       PlayMode::kBackPassR,       PlayMode::kFreeKickFaultL,
      PlayMode::kFreeKickFaultR,  PlayMode::kCatchFaultL,     PlayMode::kCatchFaultR,
  };
  for (int id = 0; id < kNumModes; ++id) {
    SCOPED_TRACE(std::string(PlayModeName(Mode(id))));
    EXPECT_EQ(KickForbidden(Mode(id)), forbidden.count(Mode(id)) == 1);
  }
  // The ordinary restarts allow kicks (that is how they are taken).
  for (PlayMode m : {PlayMode::kPlayOn, PlayMode::kKickOffL, PlayMode::kKickInR,
                     PlayMode::kFreeKickL, PlayMode::kCornerKickR, PlayMode::kGoalKickL,
                     PlayMode::kDropBall, PlayMode::kIndirectFreeKickR}) {
    EXPECT_FALSE(KickForbidden(m)) << PlayModeName(m);
  }
}

TEST(PlayModeTest, ClockStoppedSetIsPhysicsSection3) {
  // PHYSICS.md §3 B2 / RCG.md §8: after_goal, offside, foul_charge, foul_push, back_pass,
  // free_kick_fault, catch_fault, illegal_defense. Not before_kick_off or time_over (nothing
  // moves there at all), not the restarts.
  const std::set<PlayMode> stopped = {
      PlayMode::kAfterGoalL,      PlayMode::kAfterGoalR,     PlayMode::kOffsideL,
      PlayMode::kOffsideR,        PlayMode::kFoulChargeL,    PlayMode::kFoulChargeR,
      PlayMode::kFoulPushL,       PlayMode::kFoulPushR,      PlayMode::kBackPassL,
      PlayMode::kBackPassR,       PlayMode::kFreeKickFaultL, PlayMode::kFreeKickFaultR,
      PlayMode::kCatchFaultL,     PlayMode::kCatchFaultR,    PlayMode::kIllegalDefenseL,
      PlayMode::kIllegalDefenseR,
  };
  for (int id = 0; id < kNumModes; ++id) {
    SCOPED_TRACE(std::string(PlayModeName(Mode(id))));
    EXPECT_EQ(ClockStopped(Mode(id)), stopped.count(Mode(id)) == 1);
  }
}

TEST(PlayModeTest, StoppedModesAreKickForbiddenToo) {
  // Every stopped mode is a dead-ball mode (the converse fails only for before_kick_off and
  // time_over).
  for (int id = 0; id < kNumModes; ++id) {
    if (ClockStopped(Mode(id))) {
      EXPECT_TRUE(KickForbidden(Mode(id))) << PlayModeName(Mode(id));
    }
  }
}

}  // namespace
}  // namespace stormer::sim
