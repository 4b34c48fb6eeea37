// Greedy and learned tactical policies (attack_policy.h).
#include "tactics/attack_policy.h"

#include <algorithm>
#include <cmath>

namespace stormer::tactics {

namespace {
sim::Vec2 At(const Eigen::VectorXd& v, int i) { return {v[i], v[i + 1]}; }
}  // namespace

int SupportAnchor(sim::Vec2 self, sim::Vec2 ball) {
  const sim::Vec2 spot = SupportSpot(ball);
  if ((spot - self).R() <= 2.0) return kWait;
  return kGo0 + DirectionTowards(self, spot);
}

GreedyPolicy::GreedyPolicy(const AttackEnv& env, const GreedyOptions& options)
    : f_(env), options_(options) {}

int GreedyPolicy::Choose(const AttackDecision& d, rl::Rng*) {
  const Eigen::VectorXd& v = d.obs->v;
  const sim::Vec2 ball = At(v, ObsLayout::Ball());
  const sim::Vec2 self = At(v, ObsLayout::Self());
  if (!d.obs->has_ball) {
    return ReachesBallFirst(*d.obs, f_.layout) ? kIntercept : SupportAnchor(self, ball);
  }
  const AttackEstimates est(f_.params, f_.rules, f_.layout, v, options_.model);
  double clearance = 0.0;
  const int shot = est.BestShot(ball, &clearance);
  if (clearance > options_.shot_margin) return f_.moves.Id(MoveKind::kShoot, shot);
  return f_.moves.Id(MoveKind::kDribble, DirectionTowardsGoal(self));
}

RulesPolicy::RulesPolicy(const AttackEnv& env, const RulesOptions& options)
    : f_(env), options_(options) {}

int RulesPolicy::Choose(const AttackDecision& d, rl::Rng*) {
  const Eigen::VectorXd& v = d.obs->v;
  const AttackEstimates est(f_.params, f_.rules, f_.layout, v, options_.model);
  const sim::Vec2 ball = est.ball();
  const sim::Vec2 self = est.self();
  const double w = options_.lane_weight;
  if (!d.obs->has_ball) {
    if (ReachesBallFirst(*d.obs, f_.layout)) return kIntercept;
    int best = kWait;
    double best_score = -1e18;
    for (int k = -1; k < kNumDirections; ++k) {
      const sim::Vec2 q = k < 0 ? self : self + ObsDirection(k) * f_.rules.go_distance;
      double score = est.Placement(q) + w * std::min(est.LaneClearance(ball, q), 8.0);
      if ((q - ball).R() < 6.0 || ObsInsidePitch(q) < 2.0) score -= 10.0;
      if (score > best_score) {
        best_score = score;
        best = k < 0 ? kWait : kGo0 + k;
      }
    }
    return best;
  }
  double clearance = 0.0;
  const int shot = est.BestShot(ball, &clearance);
  if (clearance > options_.shot_margin) return f_.moves.Id(MoveKind::kShoot, shot);
  const double own = est.Placement(ball);
  int best_mate = -1;
  double best_mate_placement = own + options_.pass_gain;
  for (int j = 0; j < est.num_mates(); ++j) {
    const double placement = est.Placement(est.mate(j));
    if (placement < best_mate_placement) continue;
    if (est.EstimatePass(j).margin() < options_.pass_margin) continue;
    best_mate = j;
    best_mate_placement = placement;
  }
  if (best_mate >= 0) return f_.moves.Id(MoveKind::kPass, best_mate);
  int best = DirectionTowardsGoal(self);
  double best_score = -1e18;
  for (int k = 0; k < kNumDirections; ++k) {
    const sim::Vec2 target = self + ObsDirection(k) * f_.rules.dribble_distance;
    if (ObsInsidePitch(target) < 1.0) continue;
    const double score = est.Placement(target) + w * std::min(est.LaneClearance(self, target), 8.0);
    if (score > best_score) {
      best_score = score;
      best = k;
    }
  }
  return f_.moves.Id(MoveKind::kDribble, best);
}

ScriptPolicy::ScriptPolicy(const AttackEnv& env) : moves_(env.moves), layout_(env.settings) {}

int ScriptPolicy::Choose(const AttackDecision& d, rl::Rng*) {
  if (!d.obs->has_ball) return ReachesBallFirst(*d.obs, layout_) ? kIntercept : kWait;
  if (d.previous_move < 0) return moves_.Id(MoveKind::kPass, 0);
  return moves_.Id(MoveKind::kShoot, 1);
}

const std::vector<AttackBaselineDef>& AttackBaselines() {
  static const std::vector<AttackBaselineDef> baselines = {
      {"greedy",
       "METHODS §3.6: intercept if first, else support; shoot when the shot is open, else "
       "dribble at the goal",
       [](const AttackEnv& env) { return std::make_unique<GreedyPolicy>(env); }},
      {"script", "pass at once, then whoever has the ball shoots at the goal centre",
       [](const AttackEnv& env) { return std::make_unique<ScriptPolicy>(env); }},
      {"rules",
       "action-chain rules: shoot if open, pass if safe and better placed, else dribble into "
       "space; off the ball open a pass",
       [](const AttackEnv& env) { return std::make_unique<RulesPolicy>(env); }},
  };
  return baselines;
}

const AttackBaselineDef* FindAttackBaseline(const std::string& name) {
  for (const AttackBaselineDef& b : AttackBaselines()) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

}  // namespace stormer::tactics
