// The rollout planner (planner_policy.h).
#include "tactics/planner_policy.h"

#include <cstring>
#include <stdexcept>
#include <vector>

#include "librl/binary_io.h"
#include "librl/rng.h"
#include "tactics/attack_episode.h"

namespace stormer::tactics {
namespace {

// Plays `first` at its first decision, then the base policy.
class Forced : public AttackPolicy {
 public:
  Forced(int first, std::unique_ptr<AttackPolicy> base) : first_(first), base_(std::move(base)) {}
  int Choose(const AttackDecision& d, rl::Rng* rng) override {
    if (!used_) {
      used_ = true;
      return first_;
    }
    return base_->Choose(d, rng);
  }

 private:
  int first_;
  bool used_ = false;
  std::unique_ptr<AttackPolicy> base_;
};

// A hash of the decision's world: the cycle, the ball's and every player's position and velocity.
uint64_t WorldKey(const sim::WorldState& w, int attacker) {
  rl::ByteWriter out;
  out.U32(static_cast<uint32_t>(w.cycle));
  out.U32(static_cast<uint32_t>(attacker));
  out.F64(w.ball.pos.x);
  out.F64(w.ball.pos.y);
  out.F64(w.ball.vel.x);
  out.F64(w.ball.vel.y);
  for (int i = 0; i < w.num_players; ++i) {
    out.F64(w.players[i].pos.x);
    out.F64(w.players[i].pos.y);
    out.F64(w.players[i].vel.x);
    out.F64(w.players[i].vel.y);
    out.F64(w.players[i].body);
  }
  return rl::Fnv1a64(out.bytes());
}

}  // namespace

PlannerPolicy::PlannerPolicy(const AttackEnv& env, const std::string& base, int rollouts)
    : env_(&env), base_(FindAttackBaseline(base)), rollouts_(rollouts) {
  if (base_ == nullptr) throw std::invalid_argument("planner: no baseline '" + base + "'");
  if (rollouts < 1) throw std::invalid_argument("planner: rollouts must be at least 1");
  own_base_ = base_->make(env);
  skills_ = env.MakeSkills();
}

int PlannerPolicy::Choose(const AttackDecision& d, rl::Rng* rng) {
  if (!d.obs->has_ball) return own_base_->Choose(d, rng);
  const int na = env_->num_attackers();
  const uint64_t key = WorldKey(*d.world, d.attacker);
  int best = -1;
  double best_value = -1.0;
  for (int m = kPass; m < env_->moves.size(); ++m) {
    double value = 0.0;
    for (int k = 0; k < rollouts_; ++k) {
      sim::WorldState w = *d.world;
      w.rng.Seed(rl::DeriveSeed(key, static_cast<uint64_t>(m), static_cast<uint64_t>(k)));
      std::vector<std::unique_ptr<AttackPolicy>> policies;
      std::vector<AttackPolicy*> pointers;
      for (int a = 0; a < na; ++a) {
        if (a == d.attacker) {
          policies.push_back(std::make_unique<Forced>(m, base_->make(*env_)));
        } else {
          policies.push_back(base_->make(*env_));
        }
        pointers.push_back(policies.back().get());
      }
      const AttackEpisodeResult r = RunAttackEpisode(*env_, skills_.get(), w, pointers, {});
      if (r.outcome == AttackOutcome::kGoal) value += 1.0 - r.cost;
    }
    if (value > best_value) {
      best_value = value;
      best = m;
    }
  }
  return best;
}

}  // namespace stormer::tactics
