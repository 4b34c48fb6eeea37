// The moves of the tactical level (METHODS.md §3.2) and their execution by the learned skills.
//
// Move ids (one action space; which part is legal depends on ball possession):
//   without the ball (10): 0 intercept, 1..8 go in direction k = 0..7, 9 wait
//   with the ball (13):    10 pass, 11..13 shoot left/middle/right, 14..21 dribble k = 0..7, 22
//   hold
// Direction k is k * 45 deg in the field frame (0 = towards the attacked goal, +y = left);
// shoot left/middle/right aim at (52.5, +6.01), (52.5, 0), (52.5, -6.01). The policies decide in
// the mirrored observation frame (attack_observation.h); MirrorMove maps a move between the two
// (direction k <-> -k, left <-> right).
//
// Each move is executed cycle by cycle by a runtime skill and ends by its own rule
// (MoveEnded; every possession change ends all moves, which the episode checks):
//   intercept   InterceptSkill                 own ball kickable, or 30 cycles
//   go k        GoToPositionSkill to the point 5 m away in direction k (fixed at the start),
//               avoiding the nearest defender      point within 1 m, or 10 cycles
//   wait        turn to face the ball, no dash     5 cycles
//   pass        KickSkill towards the teammate's position at the start, departure speed
//               v0 = 1.0 + d (1 - ball_decay) so that the ball arrives with about 1.0 m/cycle
//               (d the ball-teammate distance), capped at 2.5       ball left the kickable area,
//                                                                    or 10 cycles
//   shoot       KickSkill with v0 = 2.5 to the target point        as pass
//   dribble k   DribbleSkill in direction k      8 cycles, ball farther than 2.5 m, or within
//                                                1 m of the point 8 m away (fixed at the start)
//   hold        HoldBallSkill against the nearest defender          5 cycles, or ball not
//                                                                    kickable
// A move costs step_cost per cycle it runs.
#pragma once

#include <memory>
#include <string>

#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/dribble/dribble_skill.h"
#include "skills/go_to_position/go_to_position_skill.h"
#include "skills/hold_ball/hold_ball_skill.h"
#include "skills/intercept/intercept_skill.h"
#include "skills/kick/kick_skill.h"

namespace stormer::tactics {

inline constexpr int kIntercept = 0;
inline constexpr int kGo0 = 1;  // go k = kGo0 + k
inline constexpr int kWait = 9;
inline constexpr int kPass = 10;
inline constexpr int kShootLeft = 11;
inline constexpr int kShootMiddle = 12;
inline constexpr int kShootRight = 13;
inline constexpr int kDribble0 = 14;  // dribble k = kDribble0 + k
inline constexpr int kHold = 22;
inline constexpr int kNumMoves = 23;
inline constexpr int kNumDirections = 8;

/// True for the moves that need the ball (pass .. hold).
constexpr bool IsBallMove(int move) { return move >= kPass; }
/// "intercept", "go-0".."go-7", "wait", "pass", "shoot-left", "shoot-middle", "shoot-right",
/// "dribble-0".."dribble-7", "hold".
std::string MoveName(int move);
/// The move with directions mirrored at the x axis.
int MirrorMove(int move);
/// Direction k's angle, rad (field frame).
double DirectionAngle(int k);

/// How the moves are executed (the table in the file comment).
struct MoveRules {
  int intercept_max_cycles = 30;
  double go_distance = 5.0;   // m
  double go_tolerance = 1.0;  // m
  int go_max_cycles = 10;
  int wait_cycles = 5;
  double pass_arrival_speed = 1.0;  // m/cycle
  double kick_speed_max = 2.5;      // pass cap and shot speed, m/cycle
  int kick_max_cycles = 10;
  double shot_post_offset = 1.0;       // shots aim this far inside a post, m
  double dribble_distance = 8.0;       // m
  double dribble_tolerance = 1.0;      // m
  double dribble_lost_distance = 2.5;  // m
  int dribble_max_cycles = 8;
  int hold_cycles = 5;
};

/// A shot's target point (field frame): the goal centre, or shot_post_offset inside a post.
sim::Vec2 ShotTarget(const sim::Params& params, const MoveRules& rules, int move);

/// The runtime skills the moves run on, built once (per thread: skills are not thread-safe).
class AttackSkills {
 public:
  /// Loads every skill's shipped nets <nets_dir>/<task>-<preset label>.net (nets_dir "" =
  /// DataDir()/nets); throws skills::SkillError / rl::FileError naming the file.
  static std::unique_ptr<AttackSkills> Load(const sim::Params& params, const std::string& preset,
                                            const std::string& nets_dir = "");

  skills::KickSkill kick;
  std::unique_ptr<skills::InterceptSkill> intercept;
  std::unique_ptr<skills::GoToPositionSkill> go;
  std::unique_ptr<skills::DribbleSkill> dribble;
  std::unique_ptr<skills::HoldBallSkill> hold;

 private:
  explicit AttackSkills(skills::KickSkill k) : kick(std::move(k)) {}
};

/// A move in progress: what was fixed when it started.
struct RunningMove {
  int move = -1;           // field-frame move id, -1 = none
  int start_cycle = 0;     // world.cycle when it started
  sim::Vec2 target;        // go / dribble: the point; pass / shoot: the aim point (m)
  double direction = 0.0;  // dribble / kick direction, rad
  double speed = 0.0;      // kick departure speed, m/cycle
};

/// Starts field-frame move `move` for attacker `attacker` in `world`.
RunningMove StartMove(const sim::Params& params, const MoveRules& rules,
                      const sim::WorldState& world, int attacker, int move);

/// The command of a running move this cycle.
sim::Command MoveCommand(const sim::Params& params, const MoveRules& rules,
                         const sim::WorldState& world, int attacker, const RunningMove& running,
                         AttackSkills* skills);

/// True iff the running move ended by its own rule in `world` (after a step).
bool MoveEnded(const sim::Params& params, const MoveRules& rules, const sim::WorldState& world,
               int attacker, const RunningMove& running);

/// The defender nearest to `point` (-1 if there is none).
int NearestDefender(const sim::WorldState& world, sim::Vec2 point);

}  // namespace stormer::tactics
