// Implementation of the evaluation statistics (see eval.h).
#include "librl/eval.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace stormer::rl {

Interval WilsonInterval(int64_t successes, int64_t trials, double z) {
  if (successes < 0 || trials < 0 || successes > trials) {
    throw std::invalid_argument("WilsonInterval: need 0 <= successes (" +
                                std::to_string(successes) + ") <= trials (" +
                                std::to_string(trials) + ")");
  }
  if (trials == 0) return Interval{0.0, 1.0};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  // At k = 0 and k = n the bound is exactly 0 or 1 (centre -/+ half cancel only up to rounding:
  // 300 of 300 gave 0.9999999999999999, and a rate of 1 then fell outside its own interval).
  const double lo = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double hi = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return Interval{lo, hi};
}

void SuccessStats::Add(bool success, int steps) {
  ++n_;
  if (success) {
    ++successes_;
    success_steps_ += steps;
  }
}

void SuccessStats::Merge(const SuccessStats& other) {
  n_ += other.n_;
  successes_ += other.successes_;
  success_steps_ += other.success_steps_;
}

double SuccessStats::rate() const {
  return n_ > 0 ? static_cast<double>(successes_) / static_cast<double>(n_) : 0.0;
}

double SuccessStats::mean_success_steps() const {
  return successes_ > 0 ? static_cast<double>(success_steps_) / static_cast<double>(successes_)
                        : 0.0;
}

double McNemarExactP(int64_t b, int64_t c) {
  if (b < 0 || c < 0) throw std::invalid_argument("McNemarExactP: negative count");
  const int64_t n = b + c;
  if (n == 0) return 1.0;
  const int64_t k = std::min(b, c);
  // P(X <= k) for X ~ Binomial(n, 1/2), summed in log space from the smallest term up.
  const double log_half_n = -static_cast<double>(n) * std::log(2.0);
  const double log_n_fact = std::lgamma(static_cast<double>(n) + 1.0);
  double tail = 0.0;
  for (int64_t i = 0; i <= k; ++i) {
    const double log_term = log_n_fact - std::lgamma(static_cast<double>(i) + 1.0) -
                            std::lgamma(static_cast<double>(n - i) + 1.0) + log_half_n;
    tail += std::exp(log_term);
  }
  return std::min(1.0, 2.0 * tail);
}

McNemarResult McNemar(const std::vector<bool>& a, const std::vector<bool>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("McNemar: paired lists differ in size");
  McNemarResult result;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] && !b[i]) ++result.only_a;
    if (!a[i] && b[i]) ++result.only_b;
  }
  result.p_value = McNemarExactP(result.only_a, result.only_b);
  return result;
}

SuccessStats Summarize(const std::vector<EpisodeResult>& episodes) {
  SuccessStats stats;
  for (const EpisodeResult& e : episodes) stats.Add(e.success(), e.steps);
  return stats;
}

std::vector<bool> SuccessFlags(const std::vector<EpisodeResult>& episodes) {
  std::vector<bool> flags;
  flags.reserve(episodes.size());
  for (const EpisodeResult& e : episodes) flags.push_back(e.success());
  return flags;
}

}  // namespace stormer::rl
