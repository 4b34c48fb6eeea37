// Observations and Q-net features of the attack (attack_observation.h).
#include "tactics/attack_observation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tactics/attack_estimates.h"

namespace stormer::tactics {
namespace {

constexpr double kPosScale = 1.0 / 50.0;
constexpr double kVelScale = 1.0 / 2.7;
constexpr double kReachScale = 1.0 / 60.0;
constexpr double kCap = 20.0;  // m, for the "/ 20" distances

sim::Vec2 At(const Eigen::VectorXd& v, int i) { return {v[i], v[i + 1]}; }

}  // namespace

double SegmentDistance(sim::Vec2 p, sim::Vec2 a, sim::Vec2 b) {
  const sim::Vec2 ab = b - a;
  const double len2 = ab.R2();
  const double t = len2 > 0.0 ? std::clamp((p - a).Dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * t)).R();
}

sim::Vec2 ObsDirection(int k) {
  const double th = DirectionAngle(k);
  return {-std::cos(th), std::sin(th)};
}

int DirectionTowards(sim::Vec2 from, sim::Vec2 to) {
  const sim::Vec2 bearing = to - from;
  int best = 0;
  double best_dot = -2.0;
  for (int k = 0; k < kNumDirections; ++k) {
    const double dot = bearing.Dot(ObsDirection(k)) / std::max(bearing.R(), 1e-9);
    if (dot > best_dot + 1e-12) {
      best_dot = dot;
      best = k;
    }
  }
  return best;
}

double ObsInsidePitch(sim::Vec2 c) {
  const double x = sim::kPitchHalfLength - c.x;  // field x
  return std::min(sim::kPitchHalfLength - std::fabs(x), sim::kPitchHalfWidth - std::fabs(c.y));
}

AttackObservation Observe(const sim::Params& params, const AttackSettings& settings,
                          const sim::WorldState& w, int self) {
  const ObsLayout L(settings);
  const int na = settings.num_attackers, nd = settings.num_defenders;
  AttackObservation o;
  o.v.resize(L.Size());
  o.mirrored = w.ball.pos.y < 0.0;
  o.self = self;
  const double s = o.mirrored ? -1.0 : 1.0;
  auto put_pos = [&](int i, sim::Vec2 p) {
    o.v[i] = sim::kPitchHalfLength - p.x;
    o.v[i + 1] = s * p.y;
  };
  auto put_vel = [&](int i, sim::Vec2 v) {
    o.v[i] = -v.x;
    o.v[i + 1] = s * v.y;
  };
  auto put_player = [&](int base, const sim::Player& p) {
    put_pos(base, p.pos);
    put_vel(base + 2, p.vel);
    o.v[base + 4] = -std::cos(p.body);
    o.v[base + 5] = s * std::sin(p.body);
  };
  put_pos(ObsLayout::Ball(), w.ball.pos);
  put_vel(ObsLayout::Ball() + 2, w.ball.vel);
  put_player(ObsLayout::Self(), w.players[self]);
  SortedTeammates(w, na, self, o.mates.data());
  for (int j = 0; j < L.num_mates(); ++j) put_player(L.Mate(j), w.players[o.mates[j]]);
  // Defenders by distance to the ball (ties: index order; insertion sort is stable).
  int order[kMaxDefenders];
  for (int k = 0; k < nd; ++k) {
    const int d = na + k;
    const double dist = (w.players[d].pos - w.ball.pos).R();
    int j = k;
    for (; j > 0 && (w.players[order[j - 1]].pos - w.ball.pos).R() > dist; --j) {
      order[j] = order[j - 1];
    }
    order[j] = d;
  }
  for (int k = 0; k < nd; ++k) {
    put_pos(L.Defender(k), w.players[order[k]].pos);
    put_vel(L.Defender(k) + 2, w.players[order[k]].vel);
  }
  o.has_ball = sim::Kickable(params, w, self);
  o.v[L.SelfBall()] = o.has_ball ? 1.0 : 0.0;
  for (int j = 0; j < L.num_mates(); ++j) {
    o.v[L.MateBall(j)] = sim::Kickable(params, w, o.mates[j]) ? 1.0 : 0.0;
  }
  o.v[L.Time()] = static_cast<double>(w.cycle) / settings.max_cycles;
  const double thr = settings.turn_threshold_deg;
  const int hz = settings.reach_horizon;
  const double power = params.maxpower;
  o.v[L.ReachSelf()] = EarliestReach(params, w, self, power, thr, hz).cycles;
  for (int j = 0; j < L.num_mates(); ++j) {
    o.v[L.ReachMate(j)] = EarliestReach(params, w, o.mates[j], power, thr, hz).cycles;
  }
  int def_reach = hz + 1;
  for (int k = 0; k < nd; ++k) {
    def_reach = std::min(def_reach, EarliestReach(params, w, na + k, power, thr, hz).cycles);
  }
  o.v[L.ReachDefender()] = def_reach;
  return o;
}

bool ReachesBallFirst(const AttackObservation& o, const ObsLayout& L) {
  const double self = o.v[L.ReachSelf()];
  for (int j = 0; j < L.num_mates(); ++j) {
    const double mate = o.v[L.ReachMate(j)];
    if (mate < self || (mate == self && o.mates[j] < o.self)) return false;
  }
  return true;
}

sim::Vec2 ObsShotTarget(const sim::Params& params, const MoveRules& rules, int shot) {
  return {0.0, ShotAimY(params, rules, shot)};
}

AttackFeatureMap::AttackFeatureMap(const sim::Params& params, const AttackSettings& settings,
                                   const MoveRules& rules)
    : layout_((ValidateAttackSettings(settings), settings)),
      moves_(settings.num_attackers),
      params_(params),
      rules_(rules) {}

int AttackFeatureMap::NumInputs(int) const { return layout_.Size() + kMoveFeatures; }

std::vector<std::string> AttackFeatureMap::FeatureNames(int action) const {
  const int nm = layout_.num_mates();
  auto mate_name = [nm](int j) {
    return nm == 1 ? std::string("mate") : "mate" + std::to_string(j + 1);
  };
  std::vector<std::string> n = {"ball_x", "ball_y", "ball_vx", "ball_vy"};
  std::vector<std::string> players = {"self"};
  for (int j = 0; j < nm; ++j) players.push_back(mate_name(j));
  for (const std::string& who : players) {
    for (const char* f : {"_x", "_y", "_vx", "_vy", "_cos", "_sin"}) n.push_back(who + f);
  }
  for (int k = 0; k < layout_.num_defenders(); ++k) {
    const std::string d = "def" + std::to_string(k + 1);
    for (const char* f : {"_x", "_y", "_vx", "_vy"}) n.push_back(d + f);
  }
  n.push_back("self_ball");
  for (int j = 0; j < nm; ++j) n.push_back(mate_name(j) + "_ball");
  n.push_back("time");
  n.push_back("reach_self");
  for (int j = 0; j < nm; ++j) n.push_back("reach_" + mate_name(j));
  n.push_back("reach_def");
  const size_t common = n.size();
  const MoveKind kind =
      action >= 0 && action < moves_.size() ? moves_.Kind(action) : MoveKind::kWait;
  if (action < 0) {
    for (int k = 1; k <= kMoveFeatures; ++k) n.push_back("move_feature_" + std::to_string(k));
  } else if (kind == MoveKind::kPass) {
    n.push_back("pass_dist");
    n.push_back("pass_clear");
    n.push_back("pass_reach_margin");
  } else if (kind == MoveKind::kShoot) {
    n.push_back("shot_dist");
    n.push_back("shot_angle");
    n.push_back("shot_clear");
    n.push_back("shot_reach_clear");
  } else if (kind == MoveKind::kDribble) {
    n.push_back("cone_def");
    n.push_back("target_goal_dist");
    n.push_back("target_inside");
    n.push_back("target_placement");
  } else if (kind == MoveKind::kGo) {
    n.push_back("target_goal_dist");
    n.push_back("target_def");
    n.push_back("target_placement");
  }
  while (n.size() < common + kMoveFeatures) n.push_back("unused");
  return n;
}

bool AttackFeatureMap::Legal(const Eigen::VectorXd& obs, int action) const {
  if (action < 0 || action >= moves_.size()) return false;
  const bool has_ball = obs[layout_.SelfBall()] > 0.5;
  return MoveSet::IsBallMove(action) == has_ball;
}

void AttackFeatureMap::Features(const Eigen::VectorXd& obs, int action,
                                Eigen::Ref<Eigen::VectorXd> out) const {
  const ObsLayout& L = layout_;
  const int nd = L.num_defenders();
  // The scaled observation.
  auto scale_group = [&](int base, int n_pos_vel) {
    for (int j = 0; j < n_pos_vel; ++j) {
      out[base + 2 * j] = obs[base + 2 * j] * (j == 0 ? kPosScale : kVelScale);
      out[base + 2 * j + 1] = obs[base + 2 * j + 1] * (j == 0 ? kPosScale : kVelScale);
    }
  };
  scale_group(ObsLayout::Ball(), 2);
  for (int p = -1; p < L.num_mates(); ++p) {
    const int base = p < 0 ? ObsLayout::Self() : L.Mate(p);
    scale_group(base, 2);
    out[base + 4] = obs[base + 4];
    out[base + 5] = obs[base + 5];
  }
  for (int k = 0; k < nd; ++k) scale_group(L.Defender(k), 2);
  for (int j = L.SelfBall(); j <= L.Time(); ++j) out[j] = obs[j];
  for (int j = L.ReachSelf(); j <= L.ReachDefender(); ++j) out[j] = obs[j] * kReachScale;
  int i = L.Size();
  const sim::Vec2 ball = At(obs, ObsLayout::Ball());
  const sim::Vec2 self = At(obs, ObsLayout::Self());
  auto least_defender_distance = [&](auto dist) {
    double best = kCap;
    for (int k = 0; k < nd; ++k) best = std::min(best, dist(At(obs, L.Defender(k))));
    return best;
  };
  const MoveSpec& move = moves_[action];
  const AttackEstimates est(params_, rules_, L, obs);
  if (move.kind == MoveKind::kPass) {
    const sim::Vec2 mate = At(obs, L.Mate(move.index));
    out[i++] = (mate - ball).R() * kPosScale;
    out[i++] =
        least_defender_distance([&](sim::Vec2 d) { return SegmentDistance(d, ball, mate); }) / kCap;
    out[i++] = std::clamp(est.EstimatePass(move.index).margin(), -20, 20) / 10.0;
  } else if (move.kind == MoveKind::kShoot) {
    // Observation frame: the goal centre at the origin, left = +y.
    const sim::Vec2 target = ObsShotTarget(params_, rules_, move.index);
    const sim::Vec2 to = target - ball;
    out[i++] = to.R() * kPosScale;
    out[i++] = sim::NormalizeAngle((-to).Th()) / sim::kPi;
    out[i++] =
        least_defender_distance([&](sim::Vec2 d) { return SegmentDistance(d, ball, target); }) /
        kCap;
    out[i++] = est.ShotClearance(ball, move.index) / 10.0;
  } else if (move.kind == MoveKind::kDribble) {
    const sim::Vec2 dir = ObsDirection(move.index);
    out[i++] = least_defender_distance([&](sim::Vec2 d) {
                 const sim::Vec2 rel = d - self;
                 const double r = rel.R();
                 if (r <= 0.0) return 0.0;
                 return rel.Dot(dir) >= r * std::cos(sim::Deg2Rad(15.0)) ? r : kCap;
               }) /
               kCap;
    const sim::Vec2 target = self + dir * rules_.dribble_distance;
    out[i++] = target.R() * kPosScale;
    out[i++] = ObsInsidePitch(target) / 10.0;
    out[i++] = est.Placement(target) / 10.0;
  } else if (move.kind == MoveKind::kGo) {
    const sim::Vec2 target = self + ObsDirection(move.index) * rules_.go_distance;
    out[i++] = target.R() * kPosScale;
    out[i++] = least_defender_distance([&](sim::Vec2 d) { return (d - target).R(); }) / kCap;
    out[i++] = est.Placement(target) / 10.0;
  }
  while (i < NumInputs(action)) out[i++] = 0.0;
}

}  // namespace stormer::tactics
