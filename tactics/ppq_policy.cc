// The PPQ policy and its net files (ppq_policy.h).
#include "tactics/ppq_policy.h"

#include <algorithm>

#include "libio/files.h"
#include "librl/net_file.h"
#include "librl/settings_table.h"
#include "librl/text.h"

namespace stormer::tactics {

PpqPolicy::PpqPolicy(const AttackEnv& env, const PpqNets* nets, double go_goal_distance)
    : map_(env.params, env.settings, env.rules),
      nets_(nets),
      go_goal_distance_(go_goal_distance),
      features_(map_.NumInputs(kPass)) {}

double PpqPolicy::Probability(const Eigen::VectorXd& obs, int move) {
  map_.Features(obs, move, features_);
  return nets_->nets[static_cast<size_t>(move - kPass)].Value(features_, &ws_);
}

int PpqPolicy::Choose(const AttackDecision& d, rl::Rng*) {
  const Eigen::VectorXd& v = d.obs->v;
  const ObsLayout& layout = map_.layout();
  const MoveSet& moves = map_.moves();
  const sim::Vec2 self{v[ObsLayout::Self()], v[ObsLayout::Self() + 1]};
  if (!d.obs->has_ball) {
    if (ReachesBallFirst(*d.obs, layout)) return kIntercept;
    if (self.R() > go_goal_distance_) return kGo0 + DirectionTowardsGoal(self);
    return kWait;
  }
  const int n = moves.num_ball_moves();
  double p[kMaxMoves];
  for (int m = 0; m < n; ++m) p[m] = Probability(v, kPass + m);
  auto prob = [&](int move) { return p[move - kPass]; };
  auto by_probability = [&](std::vector<int>* list) {
    std::stable_sort(list->begin(), list->end(), [&](int a, int b) { return prob(a) > prob(b); });
  };
  std::vector<int> order;
  int best_shot = moves.Id(MoveKind::kShoot, 0);
  for (int shot = 1; shot < kNumShots; ++shot) {
    if (prob(moves.Id(MoveKind::kShoot, shot)) > prob(best_shot)) {
      best_shot = moves.Id(MoveKind::kShoot, shot);
    }
  }
  order.push_back(best_shot);
  const sim::Vec2 ball{v[ObsLayout::Ball()], v[ObsLayout::Ball() + 1]};
  std::vector<int> forward;
  for (int j = 0; j < layout.num_mates(); ++j) {
    const sim::Vec2 mate{v[layout.Mate(j)], v[layout.Mate(j) + 1]};
    if (mate.R() < ball.R()) forward.push_back(moves.Id(MoveKind::kPass, j));
  }
  by_probability(&forward);
  order.insert(order.end(), forward.begin(), forward.end());
  const int towards = moves.Id(MoveKind::kDribble, DirectionTowardsGoal(self));
  order.push_back(towards);
  std::vector<int> others;
  for (int k = 0; k < kNumDirections; ++k) {
    const int m = moves.Id(MoveKind::kDribble, k);
    if (m != towards) others.push_back(m);
  }
  by_probability(&others);
  order.insert(order.end(), others.begin(), others.end());
  order.push_back(moves.Id(MoveKind::kHold));
  for (int m : order) {
    if (prob(m) >= nets_->threshold) return m;
  }
  int best = kPass;
  for (int m = kPass + 1; m < moves.size(); ++m) {
    if (prob(m) > prob(best)) best = m;
  }
  return best;
}

PpqNets LoadPpqNets(const std::string& path, const AttackEnv& env) {
  const rl::NetFile f = rl::LoadNetFile(path);
  auto fail = [&](const std::string& what) { throw rl::FileError(path, what); };
  CheckAttackNetFile(f, path, env, "ppq");
  const AttackFeatureMap map(env.params, env.settings, env.rules);
  const int expected = env.moves.num_ball_moves();
  if (static_cast<int>(f.nets.size()) != expected) {
    fail("expected " + std::to_string(expected) + " nets");
  }
  for (const rl::Net& net : f.nets) {
    if (net.num_inputs() != map.NumInputs(kPass) || net.num_outputs() != 1) {
      fail("a net does not fit the task's features");
    }
  }
  PpqNets out;
  out.nets = f.nets;
  try {
    out.threshold = rl::ParseSettingNumber<double>(f.Metadata("threshold"), 0.0, 1.0);
  } catch (const std::exception& e) {
    fail(std::string("threshold: ") + e.what());
  }
  return out;
}

}  // namespace stormer::tactics
