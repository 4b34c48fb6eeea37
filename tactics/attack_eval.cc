// Paired evaluation of tactical policies (attack_eval.h).
#include "tactics/attack_eval.h"

#include <omp.h>

#include <chrono>
#include <exception>

#include "librl/rng.h"

namespace stormer::tactics {
namespace {

constexpr uint64_t kTrainingDrawStream = 0x7AC71C;
constexpr uint64_t kTrainingNoiseStream = 0x7AC72C;

AttackEpisodeRecord Record(const AttackEpisodeResult& r) {
  return {r.outcome, r.cycles, r.passes, r.random_separations > 0};
}

void Summarise(AttackEvalResult* out) {
  rl::SuccessStats stats;
  int64_t passes = 0;
  for (const AttackEpisodeRecord& e : out->episodes) {
    stats.Add(e.goal(), e.cycles);
    passes += e.passes;
    if (e.outcome == AttackOutcome::kLost) ++out->lost;
    if (e.outcome == AttackOutcome::kOut) ++out->out;
    if (e.outcome == AttackOutcome::kTimeout) ++out->timeouts;
  }
  out->summary = stats.Summary();
  out->mean_passes =
      out->episodes.empty() ? 0.0 : static_cast<double>(passes) / out->episodes.size();
}

}  // namespace

sim::WorldState HeldOutAttackStart(const AttackEnv& env, uint64_t set, int i) {
  return SampleAttackStart(env.params, env.settings,
                           rl::HeldOutStartSeed(set, static_cast<uint64_t>(i)),
                           rl::HeldOutNoiseSeed(static_cast<uint64_t>(i)));
}

sim::WorldState TrainingAttackStart(const AttackEnv& env, uint64_t seed, int64_t episode) {
  const uint64_t e = static_cast<uint64_t>(episode);
  return SampleAttackStart(env.params, env.settings, rl::DeriveSeed(seed, e, kTrainingDrawStream),
                           rl::DeriveSeed(seed, e, kTrainingNoiseStream));
}

std::vector<AttackPolicy*> PolicyPointers(const AttackPolicies& policies) {
  std::vector<AttackPolicy*> p;
  for (const auto& q : policies) p.push_back(q.get());
  return p;
}

std::vector<bool> AttackEvalResult::Goals() const {
  std::vector<bool> g;
  g.reserve(episodes.size());
  for (const AttackEpisodeRecord& e : episodes) g.push_back(e.goal());
  return g;
}

AttackEvalResult EvaluateAttack(const AttackEnv& env, const PolicyFactory& factory,
                                const AttackEvalSettings& eval) {
  const auto t0 = std::chrono::steady_clock::now();
  AttackEvalResult out;
  out.episodes.resize(static_cast<size_t>(std::max(0, eval.episodes)));
  std::exception_ptr error;
  const int threads = eval.threads > 0 ? eval.threads : omp_get_max_threads();
#pragma omp parallel num_threads(threads)
  {
    std::unique_ptr<AttackSkills> skills;
    AttackPolicies policies;
    std::vector<AttackPolicy*> pointers;
    try {
      skills = env.MakeSkills();
      policies = factory();
      pointers = PolicyPointers(policies);
    } catch (...) {
#pragma omp critical(stormer_attack_eval_error)
      if (!error) error = std::current_exception();
    }
#pragma omp for schedule(dynamic, 4)
    for (int i = 0; i < eval.episodes; ++i) {
      if (!skills) continue;
      try {
        const AttackEpisodeResult r = RunAttackEpisode(
            env, skills.get(), HeldOutAttackStart(env, eval.set, eval.first + i), pointers);
        out.episodes[i] = Record(r);
      } catch (...) {
#pragma omp critical(stormer_attack_eval_error)
        if (!error) error = std::current_exception();
      }
    }
  }
  if (error) std::rethrow_exception(error);
  Summarise(&out);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

AttackEvalResult EvaluateAttackWith(const AttackEnv& env, const PolicyFactory& factory,
                                    const AttackEvalSettings& eval, AttackEngine* engine,
                                    const std::function<bool(int)>& after_episode) {
  const auto t0 = std::chrono::steady_clock::now();
  AttackEvalResult out;
  const std::unique_ptr<AttackSkills> skills = env.MakeSkills();
  const AttackPolicies policies = factory();
  const std::vector<AttackPolicy*> pointers = PolicyPointers(policies);
  EpisodeOptions options;
  options.engine = engine;
  for (int i = 0; i < eval.episodes; ++i) {
    const AttackEpisodeResult r = RunAttackEpisode(
        env, skills.get(), HeldOutAttackStart(env, eval.set, eval.first + i), pointers, options);
    out.episodes.push_back(Record(r));
    if (after_episode && !after_episode(i)) break;
  }
  engine->Pause();
  Summarise(&out);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace stormer::tactics
