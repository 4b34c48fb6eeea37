// The tactical moves and their execution by the skills (moves.h).
#include "tactics/moves.h"

#include <cmath>

#include "skills/common/skill_nets.h"
#include "tactics/attack_task.h"

namespace stormer::tactics {

std::string MoveName(int m) {
  if (m == kIntercept) return "intercept";
  if (m >= kGo0 && m < kGo0 + kNumDirections) return "go-" + std::to_string(m - kGo0);
  if (m == kWait) return "wait";
  if (m == kPass) return "pass";
  if (m == kShootLeft) return "shoot-left";
  if (m == kShootMiddle) return "shoot-middle";
  if (m == kShootRight) return "shoot-right";
  if (m >= kDribble0 && m < kDribble0 + kNumDirections) {
    return "dribble-" + std::to_string(m - kDribble0);
  }
  if (m == kHold) return "hold";
  return "move-" + std::to_string(m);
}

int MirrorMove(int m) {
  if (m >= kGo0 && m < kGo0 + kNumDirections) return kGo0 + (kNumDirections - (m - kGo0)) % 8;
  if (m >= kDribble0 && m < kDribble0 + kNumDirections) {
    return kDribble0 + (kNumDirections - (m - kDribble0)) % 8;
  }
  if (m == kShootLeft) return kShootRight;
  if (m == kShootRight) return kShootLeft;
  return m;
}

double DirectionAngle(int k) { return sim::NormalizeAngle(k * (sim::kPi / 4.0)); }

sim::Vec2 ShotTarget(const sim::Params& params, const MoveRules& rules, int m) {
  const double y = 0.5 * params.goal_width - rules.shot_post_offset;
  if (m == kShootLeft) return {sim::kPitchHalfLength, y};
  if (m == kShootRight) return {sim::kPitchHalfLength, -y};
  return kAttackGoal;
}

std::unique_ptr<AttackSkills> AttackSkills::Load(const sim::Params& params,
                                                 const std::string& preset,
                                                 const std::string& nets_dir) {
  const std::string label = skills::PresetLabel(preset);
  std::unique_ptr<AttackSkills> s(
      new AttackSkills(skills::KickSkill::Load(params, label, nets_dir)));
  auto load = [&](const std::string& task, const auto& mdp) {
    const std::string path = skills::SkillNetPath(nets_dir, task, label);
    rl::NetFile file = skills::LoadSkillNetFile(path, params, task);
    skills::CheckSkillNets(file, mdp, path);
    return std::move(file.nets);
  };
  s->intercept = std::make_unique<skills::InterceptSkill>(
      params, load("intercept", skills::InterceptMdp(params)));
  s->go = std::make_unique<skills::GoToPositionSkill>(
      params, load("go-to-position", skills::GoToPositionMdp(params)));
  const skills::DribbleMdpSettings dribble;
  s->dribble = std::make_unique<skills::DribbleSkill>(
      params, dribble, load("dribble", skills::DribbleMdp(params, dribble)));
  const skills::HoldBallMdpSettings hold;
  s->hold = std::make_unique<skills::HoldBallSkill>(
      params, hold, load("hold-ball", skills::HoldBallMdp(params, hold)));
  return s;
}

int NearestDefender(const sim::WorldState& w, sim::Vec2 point) {
  int best = -1;
  double best_d = 0.0;
  for (int d = kFirstDefender; d < w.num_players; ++d) {
    const double dist = (w.players[d].pos - point).R();
    if (best < 0 || dist < best_d) {
      best = d;
      best_d = dist;
    }
  }
  return best;
}

RunningMove StartMove(const sim::Params& params, const MoveRules& rules, const sim::WorldState& w,
                      int attacker, int move) {
  RunningMove r;
  r.move = move;
  r.start_cycle = w.cycle;
  const sim::Player& p = w.players[attacker];
  if (move >= kGo0 && move < kGo0 + kNumDirections) {
    r.direction = DirectionAngle(move - kGo0);
    r.target = p.pos + sim::Vec2::Polar(rules.go_distance, r.direction);
  } else if (move >= kDribble0 && move < kDribble0 + kNumDirections) {
    r.direction = DirectionAngle(move - kDribble0);
    r.target = p.pos + sim::Vec2::Polar(rules.dribble_distance, r.direction);
  } else if (move == kPass) {
    const sim::Vec2 mate = w.players[attacker == 0 ? 1 : 0].pos;
    const double d = (mate - w.ball.pos).R();
    r.target = mate;
    r.direction = (mate - w.ball.pos).Th();
    r.speed =
        std::fmin(rules.kick_speed_max, rules.pass_arrival_speed + d * (1.0 - params.ball_decay));
  } else if (move >= kShootLeft && move <= kShootRight) {
    r.target = ShotTarget(params, rules, move);
    r.direction = (r.target - w.ball.pos).Th();
    r.speed = rules.kick_speed_max;
  }
  return r;
}

sim::Command MoveCommand(const sim::Params& params, const MoveRules& rules,
                         const sim::WorldState& w, int attacker, const RunningMove& r,
                         AttackSkills* skills) {
  (void)rules;
  const int m = r.move;
  if (m == kIntercept) return skills->intercept->Command(w, attacker);
  if (m >= kGo0 && m < kGo0 + kNumDirections) {
    return skills->go->Command(w, attacker, r.target, NearestDefender(w, w.players[attacker].pos));
  }
  if (m == kWait) {
    const sim::Player& p = w.players[attacker];
    const double error = sim::NormalizeAngle((w.ball.pos - p.pos).Th() - p.body);
    if (std::fabs(error) < sim::Deg2Rad(1.0)) return sim::Command::None();
    return sim::Command::Turn(sim::Rad2Deg(error) * (1.0 + p.type.inertia_moment * p.vel.R()));
  }
  if (m == kPass || (m >= kShootLeft && m <= kShootRight)) {
    if (!sim::Kickable(params, w, attacker)) return sim::Command::None();
    return skills->kick.Command(w, attacker, r.direction, r.speed);
  }
  if (m >= kDribble0 && m < kDribble0 + kNumDirections) {
    return skills->dribble->Command(w, attacker, r.direction);
  }
  if (m == kHold) {
    const int opponent = NearestDefender(w, w.players[attacker].pos);
    if (opponent < 0 || !sim::Kickable(params, w, attacker)) return sim::Command::None();
    return skills->hold->Command(w, attacker, opponent, w.cycle - r.start_cycle);
  }
  return sim::Command::None();
}

bool MoveEnded(const sim::Params& params, const MoveRules& rules, const sim::WorldState& w,
               int attacker, const RunningMove& r) {
  const int m = r.move;
  const int elapsed = w.cycle - r.start_cycle;
  const sim::Player& p = w.players[attacker];
  if (m == kIntercept) {
    return sim::Kickable(params, w, attacker) || elapsed >= rules.intercept_max_cycles;
  }
  if (m >= kGo0 && m < kGo0 + kNumDirections) {
    return (p.pos - r.target).R() <= rules.go_tolerance || elapsed >= rules.go_max_cycles;
  }
  if (m == kWait) return elapsed >= rules.wait_cycles;
  if (m == kPass || (m >= kShootLeft && m <= kShootRight)) {
    return !sim::Kickable(params, w, attacker) || elapsed >= rules.kick_max_cycles;
  }
  if (m >= kDribble0 && m < kDribble0 + kNumDirections) {
    return elapsed >= rules.dribble_max_cycles ||
           (w.ball.pos - p.pos).R() > rules.dribble_lost_distance ||
           (p.pos - r.target).R() <= rules.dribble_tolerance;
  }
  if (m == kHold) return elapsed >= rules.hold_cycles || !sim::Kickable(params, w, attacker);
  return true;
}

}  // namespace stormer::tactics
