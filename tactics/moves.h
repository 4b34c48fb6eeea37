// The moves of the tactical level (METHODS.md §3.2) and their execution by the learned skills.
//
// Move ids (one action space per task; which part is legal depends on ball possession). With N
// attackers there are 22 + N - 1 moves (23 in 2v1 / 2v2, where the ids are those of the paper's
// reconstruction since the first version):
//   without the ball (10): 0 intercept, 1..8 go in direction k = 0..7, 9 wait
//   with the ball:         10 .. 10+N-2 pass to teammate j = 0..N-2 (nearest first, as in the
//                          observation), then shoot left/middle/right, dribble k = 0..7, hold
// Direction k is k * 45 deg in the field frame (0 = towards the attacked goal, +y = left);
// shoot left/middle/right aim at (52.5, +6.01), (52.5, 0), (52.5, -6.01). The policies decide in
// the mirrored observation frame (attack_observation.h); MoveSet::Mirror maps a move between the
// two (direction k <-> -k, left <-> right).
//
// Each move is executed cycle by cycle by a runtime skill and ends by its own rule (one row per
// kind in moves.cc's table; every possession change ends all moves, which the episode checks):
//   intercept   InterceptSkill                 own ball kickable, or 30 cycles
//   go k        GoToPositionSkill to the point 5 m away in direction k (fixed at the start),
//               avoiding the nearest defender      point within 1 m, or 10 cycles
//   wait        turn to face the ball, no dash     5 cycles
//   pass j      KickSkill towards teammate j's position at the start, departure speed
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

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/dribble/dribble_skill.h"
#include "skills/go_to_position/go_to_position_skill.h"
#include "skills/hold_ball/hold_ball_skill.h"
#include "skills/intercept/intercept_skill.h"
#include "skills/kick/kick_skill.h"
#include "tactics/attack_task.h"

namespace stormer::tactics {

inline constexpr int kIntercept = 0;
inline constexpr int kGo0 = 1;  // go k = kGo0 + k
inline constexpr int kWait = 9;
inline constexpr int kPass = 10;  // the first with-ball move: pass to the nearest teammate
inline constexpr int kNumDirections = 8;
inline constexpr int kNumShots = 3;  // left, middle, right
inline constexpr int kMaxMoves = 22 + kMaxAttackers - 1;

/// The kinds of move; a move is a kind and an index (direction, teammate, shot variant).
enum class MoveKind : uint8_t { kIntercept, kGo, kWait, kPass, kShoot, kDribble, kHold };

/// One move of a task's action space.
struct MoveSpec {
  MoveKind kind = MoveKind::kIntercept;
  int index = 0;  // go / dribble: direction k; pass: teammate j; shoot: 0 left, 1 middle, 2 right
};

/// The moves of a task with `num_attackers` attackers: the id layout in the file comment.
class MoveSet {
 public:
  explicit MoveSet(int num_attackers = 2);
  int size() const { return static_cast<int>(specs_.size()); }
  int num_ball_moves() const { return size() - kPass; }
  const MoveSpec& operator[](int id) const { return specs_[static_cast<size_t>(id)]; }
  MoveKind Kind(int id) const { return specs_[static_cast<size_t>(id)].kind; }
  /// The id of a kind's index-th move.
  int Id(MoveKind kind, int index = 0) const;
  /// True for the moves that need the ball (pass .. hold).
  static constexpr bool IsBallMove(int id) { return id >= kPass; }
  /// "intercept", "go-0".."go-7", "wait", "pass" (2 attackers) or "pass-1".."pass-<N-1>",
  /// "shoot-left", "shoot-middle", "shoot-right", "dribble-0".."dribble-7", "hold".
  std::string Name(int id) const;
  /// The move with directions mirrored at the x axis.
  int Mirror(int id) const;

 private:
  std::vector<MoveSpec> specs_;
  std::array<int, 7> first_{};  // the first id of each kind (MoveKind order)
  int num_attackers_;
};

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

/// The y of shot variant `shot` (0 left, 1 middle, 2 right)'s aim on the goal line: 0, or
/// shot_post_offset inside a post (left = +y). The field frame's target is (52.5, y), the
/// observation frame's (0, y).
double ShotAimY(const sim::Params& params, const MoveRules& rules, int shot);

/// The pass move's departure speed over `distance` m: pass_arrival_speed + distance (1 -
/// ball_decay), capped at kick_speed_max.
double PassSpeed(const sim::Params& params, const MoveRules& rules, double distance);

/// The skills' value nets, read from disk once and shared read-only by every thread's skills.
struct AttackSkillNets {
  skills::KickSkill::Nets kick;
  std::vector<rl::Net> intercept, go, dribble, hold;
  /// Loads every skill's shipped nets <nets_dir>/<task>-<preset label>.net (nets_dir "" =
  /// DataDir()/nets), each checked against the physics and its MDP; throws skills::SkillError /
  /// rl::FileError naming the file.
  static std::shared_ptr<const AttackSkillNets> Load(const sim::Params& params,
                                                     const std::string& preset,
                                                     const std::string& nets_dir = "");
};

/// The runtime skills the moves run on (one set per thread: skills are not thread-safe).
class AttackSkills {
 public:
  /// Skills on copies of `nets` (no file is read).
  static std::unique_ptr<AttackSkills> Make(const sim::Params& params, const AttackSkillNets& nets);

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
  int move = -1;  // field-frame move id, -1 = none
  MoveKind kind = MoveKind::kIntercept;
  int start_cycle = 0;     // world.cycle when it started
  sim::Vec2 target;        // go / dribble: the point; pass / shoot: the aim point (m)
  double direction = 0.0;  // dribble / kick direction, rad
  double speed = 0.0;      // kick departure speed, m/cycle
};

/// What starting, running and ending a move reads.
struct MoveContext {
  const sim::Params* params = nullptr;
  const MoveRules* rules = nullptr;
  const MoveSet* moves = nullptr;
  int num_attackers = 2;
};

/// Starts field-frame move `move` for attacker `attacker` in `world`.
RunningMove StartMove(const MoveContext& context, const sim::WorldState& world, int attacker,
                      int move);

/// The command of a running move this cycle.
sim::Command MoveCommand(const MoveContext& context, const sim::WorldState& world, int attacker,
                         const RunningMove& running, AttackSkills* skills);

/// True iff the running move ended by its own rule in `world` (after a step).
bool MoveEnded(const MoveContext& context, const sim::WorldState& world, int attacker,
               const RunningMove& running);

}  // namespace stormer::tactics
