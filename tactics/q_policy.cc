// The learned tactical policy over Q nets, and the tactic net files it reads (attack_policy.h).
#include <utility>

#include "libio/files.h"
#include "librl/text.h"
#include "tactics/attack_policy.h"

namespace stormer::tactics {

QPolicy::QPolicy(const rl::QNets* nets, double epsilon, double tolerance)
    : evaluator_(nets), epsilon_(epsilon), tolerance_(tolerance) {}

int QPolicy::Choose(const AttackDecision& d, rl::Rng* rng) {
  if (epsilon_ > 0.0 && rng != nullptr) {
    return evaluator_.EpsilonGreedy(d.obs->v, epsilon_, rng, d.previous_move, tolerance_);
  }
  return evaluator_.Greedy(d.obs->v, nullptr, d.previous_move, tolerance_);
}

AttackNets LoadAttackNets(const std::string& path, const AttackEnv& env, const rl::QFeatureMap* map,
                          const std::string& learner) {
  return AttackNetsOf(rl::LoadNetFile(path), path, env, map, learner);
}

AttackNets AttackNetsOf(rl::NetFile file, const std::string& path, const AttackEnv& env,
                        const rl::QFeatureMap* map, const std::string& learner) {
  AttackNets out;
  out.file = std::move(file);
  const rl::NetFile& f = out.file;
  auto fail = [&](const std::string& what) { throw rl::FileError(path, what); };
  CheckAttackNetFile(f, path, env, "tactic");
  if (f.Metadata("learner") != learner) {
    fail("nets of learner '" + io::Clip(f.Metadata("learner")) + "', expected " + learner);
  }
  const int per_agent = map->NumActions();
  const int agents = env.num_attackers();
  if (static_cast<int>(f.nets.size()) != per_agent * agents) {
    fail("holds " + std::to_string(f.nets.size()) + " nets, expected " +
         std::to_string(per_agent * agents));
  }
  out.agents.resize(static_cast<size_t>(agents));
  for (int i = 0; i < agents; ++i) {
    std::vector<rl::Net> nets(f.nets.begin() + i * per_agent, f.nets.begin() + (i + 1) * per_agent);
    try {
      out.agents[i] = rl::QNets(map, std::move(nets));
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }
  return out;
}

}  // namespace stormer::tactics
