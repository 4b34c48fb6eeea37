// Play modes and sides (PHYSICS.md §11, RCG.md §7).
//
// The enumerators carry the numeric ids librcsc and rcssmonitor use, and the names are the
// server's printed names (after_goal_l prints as "goal_l").
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace stormer::sim {

/// The team a player belongs to; the left team attacks +x.
enum class Side : uint8_t { kLeft = 0, kRight = 1 };

/// Play modes with their .rcg ids.
enum class PlayMode : uint8_t {
  kUnknown = 0,
  kBeforeKickOff = 1,
  kTimeOver = 2,
  kPlayOn = 3,
  kKickOffL = 4,
  kKickOffR = 5,
  kKickInL = 6,
  kKickInR = 7,
  kFreeKickL = 8,
  kFreeKickR = 9,
  kCornerKickL = 10,
  kCornerKickR = 11,
  kGoalKickL = 12,
  kGoalKickR = 13,
  kAfterGoalL = 14,  // printed "goal_l": the left team scored
  kAfterGoalR = 15,
  kDropBall = 16,
  kOffsideL = 17,
  kOffsideR = 18,
  kPenaltyKickL = 19,
  kPenaltyKickR = 20,
  kFirstHalfOver = 21,
  kPause = 22,
  kHumanJudge = 23,
  kFoulChargeL = 24,
  kFoulChargeR = 25,
  kFoulPushL = 26,
  kFoulPushR = 27,
  kFoulMultipleAttackL = 28,
  kFoulMultipleAttackR = 29,
  kFoulBallOutL = 30,
  kFoulBallOutR = 31,
  kBackPassL = 32,
  kBackPassR = 33,
  kFreeKickFaultL = 34,
  kFreeKickFaultR = 35,
  kCatchFaultL = 36,
  kCatchFaultR = 37,
  kIndirectFreeKickL = 38,
  kIndirectFreeKickR = 39,
  kPenaltySetupL = 40,
  kPenaltySetupR = 41,
  kPenaltyReadyL = 42,
  kPenaltyReadyR = 43,
  kPenaltyTakenL = 44,
  kPenaltyTakenR = 45,
  kPenaltyMissL = 46,
  kPenaltyMissR = 47,
  kPenaltyScoreL = 48,
  kPenaltyScoreR = 49,
  kIllegalDefenseL = 50,
  kIllegalDefenseR = 51,
};

/// The printed name ("play_on", "goal_l", "kick_off_r", ...).
std::string_view PlayModeName(PlayMode mode);

/// Parses a printed name; nullopt if unknown.
std::optional<PlayMode> ParsePlayMode(std::string_view name);

/// The "_l" / "_r" variant of a sided mode for a side (`base` is the _l variant).
inline PlayMode Sided(PlayMode base_l, Side side) {
  return static_cast<PlayMode>(static_cast<uint8_t>(base_l) + (side == Side::kRight ? 1 : 0));
}

/// Modes in which a kick (and a tackle, except catch_fault) has no effect (PHYSICS.md §5.1).
bool KickForbidden(PlayMode mode);

/// Stopped modes: objects move but the clock stands (PHYSICS.md §3 B2, RCG.md §8).
bool ClockStopped(PlayMode mode);

}  // namespace stormer::sim
