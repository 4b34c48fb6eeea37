// Monte-Carlo rollouts of the attack (rollout.h).
#include "tactics/rollout.h"

#include <memory>
#include <vector>

#include "librl/binary_io.h"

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

}  // namespace

uint64_t DecisionKey(const sim::WorldState& w, int attacker) {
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

AttackEpisodeResult Rollout(const AttackEnv& env, AttackSkills* skills, sim::WorldState world,
                            int attacker, int move, const AttackBaselineDef& base, uint64_t seed) {
  world.rng.Seed(seed);
  const int na = env.num_attackers();
  std::vector<std::unique_ptr<AttackPolicy>> policies;
  std::vector<AttackPolicy*> pointers;
  for (int a = 0; a < na; ++a) {
    if (a == attacker) {
      policies.push_back(std::make_unique<Forced>(move, base.make(env)));
    } else {
      policies.push_back(base.make(env));
    }
    pointers.push_back(policies.back().get());
  }
  return RunAttackEpisode(env, skills, world, pointers, {});
}

}  // namespace stormer::tactics
