// Monte-Carlo rollouts of the attack (rollout.h).
#include "tactics/rollout.h"

#include <memory>
#include <stdexcept>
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
                            int attacker, int move, AttackPolicies base, uint64_t seed) {
  if (static_cast<int>(base.size()) != env.num_attackers()) {
    throw std::invalid_argument("rollout: one base policy per attacker expected");
  }
  world.rng.Seed(seed);
  base[static_cast<size_t>(attacker)] =
      std::make_unique<Forced>(move, std::move(base[static_cast<size_t>(attacker)]));
  return RunAttackEpisode(env, skills, world, PolicyPointers(base), {});
}

AttackEpisodeResult Rollout(const AttackEnv& env, AttackSkills* skills, sim::WorldState world,
                            int attacker, int move, const AttackBaselineDef& base, uint64_t seed) {
  AttackPolicies policies;
  for (int a = 0; a < env.num_attackers(); ++a) policies.push_back(base.make(env));
  return Rollout(env, skills, std::move(world), attacker, move, std::move(policies), seed);
}

}  // namespace stormer::tactics
