// Observations and Q-net features of the attack (attack_observation.h).
#include "tactics/attack_observation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stormer::tactics {
namespace {

constexpr double kPosScale = 1.0 / 50.0;
constexpr double kVelScale = 1.0 / 2.7;
constexpr double kReachScale = 1.0 / 60.0;
constexpr double kCap = 20.0;  // m, for the "/ 20" distances

sim::Vec2 At(const Eigen::VectorXd& v, int i) { return {v[i], v[i + 1]}; }

// Distance of an observation-frame point inside the pitch lines (negative outside).
double InsidePitch(sim::Vec2 c) {
  const double x = sim::kPitchHalfLength - c.x;  // field x
  return std::min(sim::kPitchHalfLength - std::fabs(x), sim::kPitchHalfWidth - std::fabs(c.y));
}

}  // namespace

double SegmentDistance(sim::Vec2 p, sim::Vec2 a, sim::Vec2 b) {
  const sim::Vec2 ab = b - a;
  const double len2 = ab.R2();
  const double t = len2 > 0.0 ? std::clamp((p - a).Dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * t)).R();
}

int DirectionTowardsGoal(sim::Vec2 from) {
  const sim::Vec2 bearing = -from;
  int best = 0;
  double best_dot = -2.0;
  for (int k = 0; k < kNumDirections; ++k) {
    const double th = DirectionAngle(k);
    const double dot = bearing.Dot({-std::cos(th), std::sin(th)}) / std::max(bearing.R(), 1e-9);
    if (dot > best_dot + 1e-12) {
      best_dot = dot;
      best = k;
    }
  }
  return best;
}

AttackObservation Observe(const sim::Params& params, const AttackSettings& settings,
                          const sim::WorldState& w, int self) {
  const int nd = settings.num_defenders;
  AttackObservation o;
  o.v.resize(ObservationSize(nd));
  o.mirrored = w.ball.pos.y < 0.0;
  const double s = o.mirrored ? -1.0 : 1.0;
  auto put_pos = [&](int i, sim::Vec2 p) {
    o.v[i] = sim::kPitchHalfLength - p.x;
    o.v[i + 1] = s * p.y;
  };
  auto put_vel = [&](int i, sim::Vec2 v) {
    o.v[i] = -v.x;
    o.v[i + 1] = s * v.y;
  };
  put_pos(kObsBall, w.ball.pos);
  put_vel(kObsBall + 2, w.ball.vel);
  const int mate = self == 0 ? 1 : 0;
  for (int k = 0; k < 2; ++k) {
    const sim::Player& p = w.players[k == 0 ? self : mate];
    const int base = k == 0 ? kObsSelf : kObsMate;
    put_pos(base, p.pos);
    put_vel(base + 2, p.vel);
    o.v[base + 4] = -std::cos(p.body);
    o.v[base + 5] = s * std::sin(p.body);
  }
  // Defenders by distance to the ball (ties: index order).
  int order[2] = {kFirstDefender, kFirstDefender + 1};
  if (nd == 2 &&
      (w.players[order[1]].pos - w.ball.pos).R() < (w.players[order[0]].pos - w.ball.pos).R()) {
    std::swap(order[0], order[1]);
  }
  for (int k = 0; k < nd; ++k) {
    put_pos(kObsDefenders + 4 * k, w.players[order[k]].pos);
    put_vel(kObsDefenders + 4 * k + 2, w.players[order[k]].vel);
  }
  const int tail = ObsTail(nd);
  o.has_ball = sim::Kickable(params, w, self);
  o.v[tail] = o.has_ball ? 1.0 : 0.0;
  o.v[tail + 1] = sim::Kickable(params, w, mate) ? 1.0 : 0.0;
  o.v[tail + 2] = static_cast<double>(w.cycle) / settings.max_cycles;
  const double thr = settings.turn_threshold_deg;
  const int hz = settings.reach_horizon;
  o.v[tail + 3] = EarliestReach(params, w, self, 100.0, thr, hz).cycles;
  o.v[tail + 4] = EarliestReach(params, w, mate, 100.0, thr, hz).cycles;
  int def_reach = hz + 1;
  for (int k = 0; k < nd; ++k) {
    def_reach = std::min(
        def_reach,
        EarliestReach(params, w, kFirstDefender + k, settings.defender_dash_power, thr, hz).cycles);
  }
  o.v[tail + 5] = def_reach;
  return o;
}

AttackFeatureMap::AttackFeatureMap(const sim::Params& params, const AttackSettings& settings,
                                   const MoveRules& rules)
    : num_defenders_(settings.num_defenders),
      obs_size_(tactics::ObservationSize(settings.num_defenders)),
      goal_half_width_(0.5 * params.goal_width),
      rules_(rules) {
  ValidateAttackSettings(settings);
}

int AttackFeatureMap::NumInputs(int) const { return obs_size_ + kMoveFeatures; }

std::vector<std::string> AttackFeatureMap::FeatureNames(int action) const {
  std::vector<std::string> n = {"ball_x", "ball_y", "ball_vx", "ball_vy"};
  for (const char* who : {"self", "mate"}) {
    for (const char* f : {"_x", "_y", "_vx", "_vy", "_cos", "_sin"})
      n.push_back(who + std::string(f));
  }
  for (int k = 0; k < num_defenders_; ++k) {
    const std::string d = "def" + std::to_string(k + 1);
    for (const char* f : {"_x", "_y", "_vx", "_vy"}) n.push_back(d + f);
  }
  for (const char* f :
       {"self_ball", "mate_ball", "time", "reach_self", "reach_mate", "reach_def"}) {
    n.push_back(f);
  }
  const size_t common = n.size();
  if (action < 0) {
    for (int k = 1; k <= kMoveFeatures; ++k) n.push_back("move_feature_" + std::to_string(k));
  } else if (action == kPass) {
    n.push_back("pass_dist");
    n.push_back("pass_clear");
  } else if (action >= kShootLeft && action <= kShootRight) {
    n.push_back("shot_dist");
    n.push_back("shot_angle");
    n.push_back("shot_clear");
  } else if (action >= kDribble0 && action < kDribble0 + kNumDirections) {
    n.push_back("cone_def");
    n.push_back("target_goal_dist");
    n.push_back("target_inside");
  } else if (action >= kGo0 && action < kGo0 + kNumDirections) {
    n.push_back("target_goal_dist");
    n.push_back("target_def");
  }
  while (n.size() < common + kMoveFeatures) n.push_back("unused");
  return n;
}

bool AttackFeatureMap::Legal(const Eigen::VectorXd& obs, int action) const {
  if (action < 0 || action >= kNumMoves) return false;
  const bool has_ball = obs[ObsTail(num_defenders_)] > 0.5;
  return IsBallMove(action) == has_ball;
}

void AttackFeatureMap::Features(const Eigen::VectorXd& obs, int action,
                                Eigen::Ref<Eigen::VectorXd> out) const {
  const int nd = num_defenders_;
  // The scaled observation.
  auto scale_group = [&](int base, int n_pos_vel) {
    for (int j = 0; j < n_pos_vel; ++j) {
      out[base + 2 * j] = obs[base + 2 * j] * (j == 0 ? kPosScale : kVelScale);
      out[base + 2 * j + 1] = obs[base + 2 * j + 1] * (j == 0 ? kPosScale : kVelScale);
    }
  };
  scale_group(kObsBall, 2);
  for (int base : {kObsSelf, kObsMate}) {
    scale_group(base, 2);
    out[base + 4] = obs[base + 4];
    out[base + 5] = obs[base + 5];
  }
  for (int k = 0; k < nd; ++k) scale_group(kObsDefenders + 4 * k, 2);
  const int tail = ObsTail(nd);
  out[tail] = obs[tail];
  out[tail + 1] = obs[tail + 1];
  out[tail + 2] = obs[tail + 2];
  for (int j = 3; j < 6; ++j) out[tail + j] = obs[tail + j] * kReachScale;
  int i = obs_size_;
  const sim::Vec2 ball = At(obs, kObsBall);
  const sim::Vec2 self = At(obs, kObsSelf);
  auto least_defender_distance = [&](auto dist) {
    double best = kCap;
    for (int k = 0; k < nd; ++k) best = std::min(best, dist(At(obs, kObsDefenders + 4 * k)));
    return best;
  };
  if (action == kPass) {
    const sim::Vec2 mate = At(obs, kObsMate);
    out[i++] = (mate - ball).R() * kPosScale;
    out[i++] =
        least_defender_distance([&](sim::Vec2 d) { return SegmentDistance(d, ball, mate); }) / kCap;
  } else if (action >= kShootLeft && action <= kShootRight) {
    // Observation frame: the goal centre at the origin, left = +y.
    const double y = goal_half_width_ - rules_.shot_post_offset;
    const sim::Vec2 target{0.0, action == kShootLeft ? y : (action == kShootRight ? -y : 0.0)};
    const sim::Vec2 to = target - ball;
    out[i++] = to.R() * kPosScale;
    out[i++] = sim::NormalizeAngle((-to).Th()) / sim::kPi;
    out[i++] =
        least_defender_distance([&](sim::Vec2 d) { return SegmentDistance(d, ball, target); }) /
        kCap;
  } else if (action >= kDribble0 && action < kDribble0 + kNumDirections) {
    const double th = DirectionAngle(action - kDribble0);
    const sim::Vec2 dir{-std::cos(th), std::sin(th)};
    out[i++] = least_defender_distance([&](sim::Vec2 d) {
                 const sim::Vec2 rel = d - self;
                 const double r = rel.R();
                 if (r <= 0.0) return 0.0;
                 return rel.Dot(dir) >= r * std::cos(sim::Deg2Rad(15.0)) ? r : kCap;
               }) /
               kCap;
    const sim::Vec2 target = self + dir * rules_.dribble_distance;
    out[i++] = target.R() * kPosScale;
    out[i++] = InsidePitch(target) / 10.0;
  } else if (action >= kGo0 && action < kGo0 + kNumDirections) {
    const double th = DirectionAngle(action - kGo0);
    const sim::Vec2 target = self + sim::Vec2{-std::cos(th), std::sin(th)} * rules_.go_distance;
    out[i++] = target.R() * kPosScale;
    out[i++] = least_defender_distance([&](sim::Vec2 d) { return (d - target).R(); }) / kCap;
  }
  while (i < NumInputs(action)) out[i++] = 0.0;
}

}  // namespace stormer::tactics
