// Evaluation statistics and greedy-policy evaluation (METHODS.md sections 2.2 and 7):
// - Wilson score interval for k successes in n trials (z = 1.96 for 95 %):
//     p = k/n; centre = (p + z^2/(2n)) / (1 + z^2/n);
//     half-width = z * sqrt(p(1-p)/n + z^2/(4n^2)) / (1 + z^2/n)      [Wilson 1927]
// - SuccessStats: n, successes, rate, mean steps of the successful episodes;
// - McNemar's exact test for paired success/failure outcomes: two-sided binomial test of the
//   discordant pairs b, c against p = 1/2 [McNemar 1947];
// - RunGreedyEpisodes: the greedy lookahead policy (eps = 0) on the noisy MDP over a fixed list of
//   episodes, in parallel over episodes, results in episode order (identical for any thread
//   count). Success = reaching S+ within the step limit; a timeout counts as a failure.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "librl/lookahead.h"
#include "librl/mdp.h"
#include "librl/net.h"
#include "librl/rng.h"

namespace stormer::rl {

// A closed interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 1.0;
  bool operator==(const Interval&) const = default;
};

// Wilson score interval for *successes* out of *trials* with normal quantile *z* (1.96: 95 %),
// clamped to [0, 1]. trials == 0 gives [0, 1]. Throws std::invalid_argument unless
// 0 <= successes <= trials.
Interval WilsonInterval(int64_t successes, int64_t trials, double z = 1.96);

// The one summary of a set of episodes used everywhere results are reported (trainer progress,
// learning curves, benchmark rows, training-speed rows): n episodes, how many succeeded, the
// rate, its Wilson 95 % interval and the mean number of steps of the successful episodes.
struct SuccessSummary {
  int64_t n = 0;            // Episodes.
  int64_t successes = 0;    // Episodes that reached S+.
  double rate = 0.0;        // successes / n (0 if n == 0).
  Interval ci95{0.0, 1.0};  // Wilson 95 % interval of rate.
  double mean_steps = 0.0;  // Mean steps of the successful episodes (0 if none).
  bool operator==(const SuccessSummary&) const = default;
};

// Accumulates episode outcomes.
class SuccessStats {
 public:
  // Adds one episode; *steps* counts towards the mean only for successes.
  void Add(bool success, int steps);
  // Adds all episodes of *other*.
  void Merge(const SuccessStats& other);
  int64_t n() const { return n_; }
  int64_t successes() const { return successes_; }
  // successes / n (0 if n == 0).
  double rate() const;
  // Mean steps of the successful episodes (0 if none).
  double mean_success_steps() const;
  // Wilson 95 % interval of the rate.
  Interval Wilson(double z = 1.96) const { return WilsonInterval(successes_, n_, z); }
  // n, successes, rate, Wilson 95 % interval and mean success steps.
  SuccessSummary Summary() const {
    return SuccessSummary{n_, successes_, rate(), Wilson(), mean_success_steps()};
  }

 private:
  int64_t n_ = 0;
  int64_t successes_ = 0;
  int64_t success_steps_ = 0;
};

// Two-sided exact McNemar p-value for *b* pairs where only A succeeded and *c* where only B did:
// min(1, 2 * P(X <= min(b, c))) with X ~ Binomial(b + c, 1/2); 1 when b + c == 0.
double McNemarExactP(int64_t b, int64_t c);

// Result of a paired comparison.
struct McNemarResult {
  int64_t only_a = 0;    // Episodes A solved and B did not (b).
  int64_t only_b = 0;    // Episodes B solved and A did not (c).
  double p_value = 1.0;  // Two-sided exact p-value.
};

// McNemar's exact test on paired outcomes a[i], b[i] (same episodes). Throws
// std::invalid_argument if the sizes differ.
McNemarResult McNemar(const std::vector<bool>& a, const std::vector<bool>& b);

// Outcome of one evaluation episode.
struct EpisodeResult {
  Terminal outcome = Terminal::kNone;  // kNone: timeout (counts as failure).
  int steps = 0;                       // Real steps taken.
  double cost = 0.0;                   // Accumulated transition cost (0 into S+, 1 into S-,
                                       // c_step otherwise).
  bool success() const { return outcome == Terminal::kSuccess; }
};

// Summary of a list of episodes.
SuccessStats Summarize(const std::vector<EpisodeResult>& episodes);

// Success flags of a list of episodes (input to McNemar).
std::vector<bool> SuccessFlags(const std::vector<EpisodeResult>& episodes);

// Evaluation settings.
struct EvalSettings {
  int max_steps = 0;            // Step limit; 0 takes mdp.MaxSteps().
  LookaheadSettings lookahead;  // Lookahead of the greedy policy.
};

// Held-out start sets (METHODS.md 7): set *set_id*'s i-th start state is
// mdp.Reset(HeldOutStartSeed(set_id, i)), generated from seed 20000 + set_id through a stream no
// trainer draws from (trainers reset from DeriveSeed(train_seed, cycle, trial)), so held-out sets
// are disjoint from training. By convention set 0 is a trainer's progress set and set 1 the
// benchmark set; other ids are fresh sets for checking a figure. The noise of held-out episode i
// is seeded from HeldOutNoiseSeed(i) = 1000000 + i.
inline constexpr uint64_t kHeldOutSetSeedBase = 20000;
inline constexpr uint64_t kHeldOutStream = 0x7E57;
inline constexpr uint64_t kHeldOutNoiseSeedBase = 1000000;
inline uint64_t HeldOutStartSeed(uint64_t set_id, uint64_t i) {
  return DeriveSeed(kHeldOutSetSeedBase + set_id, i, kHeldOutStream);
}
inline uint64_t HeldOutNoiseSeed(uint64_t i) { return kHeldOutNoiseSeedBase + i; }

// The first *n* start states of held-out set *set_id* (see HeldOutStartSeed).
template <Mdp M>
std::vector<typename M::State> HeldOutStarts(const M& mdp, uint64_t set_id, int n) {
  std::vector<typename M::State> starts;
  starts.reserve(static_cast<size_t>(std::max(0, n)));
  for (int i = 0; i < n; ++i) {
    starts.push_back(mdp.Reset(HeldOutStartSeed(set_id, static_cast<uint64_t>(i))));
  }
  return starts;
}

// Stream id of the evaluation noise generator: episode i steps with Rng(noise_seeds[i], stream).
inline constexpr uint64_t kEvalStepStream = 0x4556414C;  // "EVAL"

// Runs one greedy episode from *start* with noise from Rng(noise_seed, kEvalStepStream).
template <Mdp M>
EpisodeResult RunGreedyEpisode(const M& mdp, const std::vector<Net>& nets,
                               const typename M::State& start, uint64_t noise_seed,
                               const EvalSettings& settings, Lookahead<M>* lookahead) {
  using State = typename M::State;
  const int max_steps = settings.max_steps > 0 ? settings.max_steps : mdp.MaxSteps();
  Rng rng(noise_seed, kEvalStepStream);
  State s = start;
  State next;
  EpisodeResult result;
  result.outcome = mdp.Classify(s);
  while (result.outcome == Terminal::kNone && result.steps < max_steps) {
    const int action = lookahead->Evaluate(nets, s, DeriveSeed(noise_seed, result.steps));
    mdp.Step(s, action, &rng, &next);
    std::swap(s, next);
    ++result.steps;
    result.outcome = mdp.Classify(s);
    result.cost += BackedUpCost(
        result.outcome, result.outcome == Terminal::kFailure ? kFailureValue : kSuccessValue,
        mdp.StepCost(), LookaheadSettings{});
  }
  return result;
}

// Greedy episodes from explicit start states (e.g. a stored test set); episode i uses noise seed
// noise_seeds[i] (METHODS.md 7: 1000000 + i). Parallel over episodes; results in index order.
template <Mdp M>
std::vector<EpisodeResult> RunGreedyEpisodes(const M& mdp, const std::vector<Net>& nets,
                                             const std::vector<typename M::State>& starts,
                                             const std::vector<uint64_t>& noise_seeds,
                                             const EvalSettings& settings) {
  CheckValueNets(mdp, nets);
  if (starts.size() != noise_seeds.size()) {
    throw std::invalid_argument("RunGreedyEpisodes: one noise seed per start state needed");
  }
  const int n = static_cast<int>(starts.size());
  std::vector<EpisodeResult> results(starts.size());
#pragma omp parallel if (n > 1 && !omp_in_parallel())
  {
    Lookahead<M> lookahead(&mdp, settings.lookahead);
#pragma omp for schedule(dynamic, 1)
    for (int i = 0; i < n; ++i) {
      results[static_cast<size_t>(i)] =
          RunGreedyEpisode(mdp, nets, starts[static_cast<size_t>(i)],
                           noise_seeds[static_cast<size_t>(i)], settings, &lookahead);
    }
  }
  return results;
}

// Greedy episodes whose start states are mdp.Reset(seeds[i]) and whose noise seed is seeds[i].
template <Mdp M>
std::vector<EpisodeResult> RunGreedyEpisodes(const M& mdp, const std::vector<Net>& nets,
                                             const std::vector<uint64_t>& seeds,
                                             const EvalSettings& settings) {
  std::vector<typename M::State> starts;
  starts.reserve(seeds.size());
  for (uint64_t seed : seeds) starts.push_back(mdp.Reset(seed));
  return RunGreedyEpisodes(mdp, nets, starts, seeds, settings);
}

}  // namespace stormer::rl
