// Skill benchmarks (METHODS.md 2.2 and 7): a move's learned policy (the shipped net) against its
// hand-coded baseline on the same held-out start states (paired episodes, noisy simulator), per
// variant and preset: success rate with n and its Wilson 95 % interval, mean cycles of the
// successful episodes, McNemar's exact paired p-value on learned rows; plus the training-speed
// benchmark: seconds from a fresh net to a target rate on the progress set.
//
// Start states are held-out set `test_set` (default 1, the benchmark set; set 0 is the trainers'
// progress set, any other id a fresh set never used before), all disjoint from training.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "libreport/result_row.h"
#include "librl/eval.h"
#include "librl/learning_curve.h"
#include "librl/net_file.h"
#include "libsim/params.h"
#include "skills/common/move_eval.h"
#include "skills/common/move_mdp.h"
#include "skills/common/move_policy.h"

namespace stormer::skills {

/// One benchmark row.
struct SkillBenchRow {
  std::string task;                 // "kick-2.5", "intercept"
  std::string policy;               // "learned" or "baseline"
  std::string preset;               // preset as given
  rl::SuccessSummary summary;       // n, successes, rate, Wilson 95 %, mean cycles of successes
  std::optional<double> p_mcnemar;  // learned rows: exact McNemar p against the baseline
  std::vector<std::pair<std::string, double>> extras;  // e.g. {"rate_observed", 0.93}
};

/// Rows and notes (skipped combinations) of a benchmark run.
struct SkillBenchReport {
  std::vector<SkillBenchRow> rows;
  std::vector<std::string> notes;
};

/// One row as a result row (libreport: exact JSON, the table the only rounding). JSON keys in
/// this order: task, policy, preset, n, successes, rate, ci95, mean_cycles, the extras,
/// p_mcnemar (learned rows with a baseline); table columns task, preset, policy, n, successes,
/// rate, Wilson 95% CI, mean cycles, p McNemar, the extras.
report::Row ResultRow(const SkillBenchRow& row);

/// Paired evaluation of a move: `learned` and `baseline` (either may be null) on the same starts.
/// `secondary_column` (with `secondary`) adds the rate of successes passing the secondary test.
template <MoveMdp M>
std::vector<SkillBenchRow> BenchmarkMove(
    const M& mdp, const std::string& task, const std::string& preset,
    const MovePolicy<typename M::State>* learned, const MovePolicy<typename M::State>* baseline,
    const std::vector<typename M::State>& starts,
    const std::function<bool(const typename M::State&)>& secondary = {},
    const std::string& secondary_column = "") {
  std::vector<SkillBenchRow> rows;
  std::optional<MoveEvalResult> l, b;
  if (learned) l = EvaluateMovePolicy<M>(mdp, *learned, starts, secondary);
  if (baseline) b = EvaluateMovePolicy<M>(mdp, *baseline, starts, secondary);
  const auto row = [&](const MoveEvalResult& r, const std::string& policy) {
    SkillBenchRow out;
    out.task = task;
    out.policy = policy;
    out.preset = preset;
    out.summary = r.summary;
    if (!secondary_column.empty()) {
      out.extras.emplace_back(
          secondary_column, r.summary.n > 0 ? static_cast<double>(r.secondary) / r.summary.n : 0.0);
    }
    return out;
  };
  if (l) {
    rows.push_back(row(*l, "learned"));
    if (b) rows.back().p_mcnemar = rl::McNemar(l->SuccessFlags(), b->SuccessFlags()).p_value;
  }
  if (b) rows.push_back(row(*b, "baseline"));
  return rows;
}

/// Decision speed of a move's learned policy (skill decisions per second).
struct DecideRow {
  std::string task;       // "decide-kick-2.5", "decide-intercept"
  std::string preset;     // preset as given
  int threads = 1;        // always one: the figure is per core
  int64_t decisions = 0;  // decisions timed
  double seconds = 0.0;   // their total wall time, s
  double decisions_per_s = 0.0;
};

/// Times `policy`'s Act on the states of noisy episodes from `starts` (in order, repeated) until
/// at least `seconds` of decisions have been timed (at least one episode). One thread.
template <MoveMdp M>
DecideRow MeasureDecisions(const M& mdp, MovePolicy<typename M::State>* policy,
                           const std::vector<typename M::State>& starts, double seconds) {
  using Clock = std::chrono::steady_clock;
  DecideRow row;
  Clock::duration spent{};
  typename M::State next;
  for (size_t i = 0; !starts.empty(); i = (i + 1) % starts.size()) {
    rl::Rng noise(rl::HeldOutNoiseSeed(i));
    typename M::State s = starts[i];
    for (int t = 0; t < mdp.MaxSteps() && mdp.Classify(s) == rl::Terminal::kNone; ++t) {
      const Clock::time_point t0 = Clock::now();
      const sim::Command c = policy->Act(s);
      spent += Clock::now() - t0;
      ++row.decisions;
      mdp.Apply(s, c, true, noise.NextU64(), &next);
      s = next;
    }
    if (std::chrono::duration<double>(spent).count() >= seconds) break;
  }
  row.seconds = std::chrono::duration<double>(spent).count();
  row.decisions_per_s = row.seconds > 0.0 ? row.decisions / row.seconds : 0.0;
  return row;
}

/// {"task": "decide-kick-2.5", "preset": "v19", "threads": 1, "decisions": ...,
///  "seconds": ..., "decisions_per_s": ...}
report::Row ResultRow(const DecideRow& row);

/// One row named `task` for several (e.g. the kick's speed classes): their decisions over their
/// total time. The preset is the first row's.
DecideRow SumDecideRows(const std::string& task, const std::vector<DecideRow>& rows);

/// Settings of a skill benchmark.
struct SkillBenchSettings {
  std::vector<std::string> variants;                    // empty = the skill's benchmark variants
  std::vector<std::string> presets = {"v19", "paper"};  // preset names or conf paths
  int episodes = 1000;                                  // held-out starts per row
  uint64_t test_set = 1;                                // held-out set id (1 = benchmark set)
  std::string nets_dir;                                 // "" = DataDir()/nets
  bool allow_missing = false;  // a missing net skips its learned row (with a note), no error
  bool baseline = true;        // also evaluate the hand-coded baseline
};

/// One (variant, preset) of a skill benchmark, as handed to the move's benchmark hook.
struct SkillBenchJob {
  std::string variant;
  std::string preset;
  sim::Params params;
  std::string net_path;            // where the net is (or would be)
  std::optional<rl::NetFile> net;  // loaded and checked against the physics and task
  int episodes = 1000;
  uint64_t test_set = 1;
  bool baseline = true;
};

/// Settings of the training-speed benchmark.
struct TrainBenchSettings {
  std::vector<std::string> variants;  // empty = the skill's benchmark variants
  std::string preset = "v19";         // preset name or conf path
  double target = 0.0;                // progress-set rate to reach; 0 = the skill's target
  int max_cycles = 30;                // give up after this many learning cycles
  uint64_t seed = 1;                  // training seed
  int threads = 0;                    // OpenMP threads (0 = all)
  std::string scratch_dir;            // where runs write; "" = a fresh temporary directory
};

/// One training-speed result.
struct TrainBenchRow {
  std::string task;             // "train-kick-2.5"; "train-<skill>-all" for a skill's total
  std::string preset;           // preset as given
  int threads = 0;              // OpenMP threads used
  double target = 0.0;          // the rate to reach
  bool reached = false;         // reached within max_cycles (a total: every run did)
  int cycles = 0;               // learning cycles run (a total: summed)
  int64_t updates = 0;          // updates (a total: summed)
  double seconds = 0.0;         // wall time to the end of the last cycle run, s (total: summed)
  rl::SuccessSummary progress;  // progress-set result of the last cycle (a total: the lowest)
};

/// {"task": "train-kick-2.5", "preset": "v19", "threads": 2, "target": 0.95, "reached": true,
///  "cycles": 1, "updates": 9876, "seconds": 1.52, "rate": 0.99, "ci95": [0.971, 0.997],
///  "n": 300} (exact values) and its table columns.
report::Row ResultRow(const TrainBenchRow& row);

struct SkillDef;

/// The whole cost of learning every move in `skills`: each move's last row in `rows` (its total,
/// or its only variant), summed: task "train-all", reached iff every move reached its target,
/// cycles, updates and seconds added, the lowest progress-set rate.
TrainBenchRow TrainTotal(const std::vector<TrainBenchRow>& rows,
                         const std::vector<const SkillDef*>& skills, const std::string& preset);

}  // namespace stormer::skills
