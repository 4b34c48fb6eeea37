// Earliest-reach estimates from an observation (attack_estimates.h).
#include "tactics/attack_estimates.h"

#include <algorithm>
#include <cmath>

namespace stormer::tactics {
namespace {

sim::Vec2 At(const Eigen::VectorXd& v, int i) { return {v[i], v[i + 1]}; }

// The runner after `cycles` cycles of dashing straight at `target` (the ball at the kicker's
// feet): it does not know where the kick will go until the ball leaves.
Runner RunTowards(const Runner& r, sim::Vec2 target, int cycles) {
  Runner out = r;
  const sim::Vec2 to = target - r.pos;
  const double dist = to.R();
  if (cycles <= 0 || dist <= r.radius) return out;
  const sim::Vec2 dir = to / dist;
  sim::Vec2 vel = r.vel;
  sim::Vec2 pos = r.pos;
  for (int t = 0; t < cycles; ++t) {
    vel = vel + dir * r.accel;
    if (vel.R() > r.speed_max) vel = vel * (r.speed_max / vel.R());
    pos = pos + vel;
    vel = vel * r.decay;
    if ((target - pos).R() <= r.radius) break;
  }
  out.pos = pos;
  out.vel = vel;
  out.body = dir.Th();
  out.facing = false;
  return out;
}

}  // namespace

AttackEstimates::AttackEstimates(const sim::Params& params, const MoveRules& rules,
                                 const ObsLayout& layout, const Eigen::VectorXd& v,
                                 const EstimateModel& model)
    : params_(&params),
      rules_(&rules),
      model_(model),
      ball_(At(v, ObsLayout::Ball())),
      self_(At(v, ObsLayout::Self())),
      num_mates_(layout.num_mates()),
      num_defenders_(layout.num_defenders()) {
  for (int j = 0; j < num_mates_; ++j) {
    const int m = layout.Mate(j);
    mates_[j] = DefaultRunner(params, At(v, m), At(v, m + 2));
    mates_[j].facing = false;
    mates_[j].body = std::atan2(v[m + 5], v[m + 4]);
  }
  for (int k = 0; k < num_defenders_; ++k) {
    const int d = layout.Defender(k);
    defenders_[k] = DefaultRunner(params, At(v, d), At(v, d + 2));
    defenders_[k].facing = false;  // the defenders chase the ball: take their bodies to face it
    defenders_[k].body = (ball_ - defenders_[k].pos).Th();
  }
}

double AttackEstimates::ShotClearance(sim::Vec2 from, int shot) const {
  const sim::Vec2 target = ObsShotTarget(*params_, *rules_, shot);
  const sim::Vec2 dir = (target - from) / std::max((target - from).R(), 1e-9);
  const sim::Vec2 vel = dir * rules_->kick_speed_max;
  // The cycle the ball is behind the goal line (x <= 0 in this frame).
  int cross = -1;
  sim::Vec2 b = from, u = vel;
  for (int t = 1; t <= model_.horizon; ++t) {
    b = b + u;
    u = u * params_->ball_decay;
    if (b.x <= 0.0) {
      cross = t;
      break;
    }
  }
  if (cross < 0) return -kNoShot;
  double clearance = kNoShot;
  for (int k = 0; k < num_defenders_; ++k) {
    const Chase c =
        ChaseBall(*params_, from, vel, RunTowards(defenders_[k], from, model_.kick_delay),
                  model_.turn_threshold_deg, 0, cross - 1);
    clearance = std::min(clearance, c.slack);
  }
  return clearance;
}

int AttackEstimates::BestShot(sim::Vec2 from, double* clearance) const {
  int best = 1;
  double best_c = ShotClearance(from, 1);
  for (int shot : {0, 2}) {
    const double c = ShotClearance(from, shot);
    if (c > best_c) {
      best_c = c;
      best = shot;
    }
  }
  if (clearance != nullptr) *clearance = best_c;
  return best;
}

double AttackEstimates::Placement(sim::Vec2 from) const {
  double c = 0.0;
  BestShot(from, &c);
  return std::clamp(c, -10.0, 10.0);
}

AttackEstimates::Pass AttackEstimates::EstimatePass(int j) const {
  const sim::Vec2 to = mates_[j].pos;
  const double d = (to - ball_).R();
  const double v0 = PassSpeed(*params_, *rules_, d);
  const sim::Vec2 vel = (to - ball_) / std::max(d, 1e-9) * v0;
  Pass p;
  p.receiver =
      ChaseBall(*params_, ball_, vel, mates_[j], model_.turn_threshold_deg, 0, model_.horizon)
          .cycles;
  p.defender = model_.horizon + 1;
  for (int k = 0; k < num_defenders_; ++k) {
    p.defender = std::min(p.defender, ChaseBall(*params_, ball_, vel,
                                                RunTowards(defenders_[k], ball_, model_.kick_delay),
                                                model_.turn_threshold_deg, 0, model_.horizon)
                                          .cycles);
  }
  return p;
}

double AttackEstimates::LaneClearance(sim::Vec2 a, sim::Vec2 b) const {
  double c = 1e9;
  for (int k = 0; k < num_defenders_; ++k) {
    c = std::min(c, SegmentDistance(defenders_[k].pos, a, b));
  }
  return c;
}

double AttackEstimates::NearestDefenderDistance(sim::Vec2 p) const {
  double c = 1e9;
  for (int k = 0; k < num_defenders_; ++k) c = std::min(c, (defenders_[k].pos - p).R());
  return c;
}

sim::Vec2 SupportSpot(sim::Vec2 ball) {
  return {std::max(8.0, ball.x - 8.0), std::clamp(ball.y - 12.0, -20.0, 20.0)};
}

}  // namespace stormer::tactics
