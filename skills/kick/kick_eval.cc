// Kick policy evaluation; see kick_eval.h.
#include "skills/kick/kick_eval.h"

#include <omp.h>

#include <memory>

#include "librl/eval.h"
#include "librl/rng.h"

namespace stormer::skills {
namespace {

constexpr uint64_t kTestStream = 0x7E57;
constexpr uint64_t kTestSetSeedBase = 20000;
constexpr uint64_t kTestNoiseSeedBase = 1000000;

struct Episode {
  bool success = false;
  bool success_observed = false;
  int cycles = 0;
};

Episode RunEpisode(const KickMdp& mdp, KickPolicy* policy, KickState s, uint64_t noise_seed) {
  Episode e;
  rl::Rng noise(noise_seed);
  for (int t = 0; t < mdp.MaxSteps(); ++t) {
    const sim::Command c = policy->Act(s);
    KickState next;
    mdp.Apply(s, c, true, noise.NextU64(), &next);
    s = next;
    e.cycles = t + 1;
    if (s.terminal != rl::Terminal::kNone) break;
  }
  e.success = s.terminal == rl::Terminal::kSuccess;
  e.success_observed = e.success && s.success_observed;
  return e;
}

}  // namespace

std::vector<KickState> KickTestStarts(const KickMdp& mdp, uint64_t set_id, int n) {
  std::vector<KickState> starts;
  starts.reserve(n);
  for (int i = 0; i < n; ++i) {
    starts.push_back(mdp.Reset(
        rl::DeriveSeed(kTestSetSeedBase + set_id, static_cast<uint64_t>(i), kTestStream)));
  }
  return starts;
}

KickEvalResult EvaluateKickPolicy(const KickMdp& mdp, const KickPolicy& policy,
                                  const std::vector<KickState>& starts) {
  const int n = static_cast<int>(starts.size());
  std::vector<Episode> episodes(starts.size());
#pragma omp parallel if (n > 1)
  {
    std::unique_ptr<KickPolicy> local = policy.Clone();
#pragma omp for schedule(dynamic, 4)
    for (int i = 0; i < n; ++i) {
      episodes[i] = RunEpisode(mdp, local.get(), starts[i], kTestNoiseSeedBase + i);
    }
  }
  KickEvalResult r;
  r.n = n;
  long long cycles = 0;
  for (const Episode& e : episodes) {
    if (!e.success) continue;
    r.successes++;
    r.successes_observed += e.success_observed ? 1 : 0;
    cycles += e.cycles;
  }
  r.rate = n > 0 ? static_cast<double>(r.successes) / n : 0.0;
  r.mean_cycles = r.successes > 0 ? static_cast<double>(cycles) / r.successes : 0.0;
  const rl::Interval ci = rl::WilsonInterval(r.successes, n);
  r.ci_low = ci.lo;
  r.ci_high = ci.hi;
  return r;
}

}  // namespace stormer::skills
