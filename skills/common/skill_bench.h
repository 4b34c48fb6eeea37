// Skill benchmarks (METHODS.md 2.2 and 7): a move's learned policy (the shipped net) against its
// hand-coded baseline on the same held-out start states (paired episodes, noisy simulator), per
// variant and preset: success rate with n and its Wilson 95 % interval, mean cycles of the
// successful episodes, McNemar's exact paired p-value on learned rows; plus the training-speed
// benchmark: seconds from a fresh net to a target rate on the progress set.
//
// With an EngineBench (e.g. the real rcssserver, rcss/transfer/skill_transfer.h) every row is also
// played on that engine, one episode at a time from the same starts, and its row printed beside
// the libsim one (column engine); the libsim rows then see what a client sees too
// (LibsimClientEngine: the kick's departure velocity from the observed ball velocity, which
// holds the ball's motion noise), one episode at a time.
//
// Start states are held-out set `test_set` (default 1, the benchmark set; set 0 is the trainers'
// progress set, any other id a fresh set never used before), all disjoint from training.
#pragma once

#include <atomic>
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
#include "skills/common/move_engine.h"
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
  std::string engine;               // "" (libsim only), else "libsim" or the EngineBench's name
  std::optional<int64_t> agree;     // engine rows with EngineBench::agree: episodes ending as
                                    // in libsim (same outcome and cycle count)
  std::optional<double> episodes_per_s;  // rows with an engine: episodes over the row's wall time
  std::vector<std::pair<std::string, double>> extras;  // e.g. {"rate_observed", 0.93}
};

/// Rows and notes (skipped combinations) of a benchmark run.
struct SkillBenchReport {
  std::vector<SkillBenchRow> rows;
  std::vector<std::string> notes;
};

/// One row as a result row (libreport: exact JSON, the table the only rounding). JSON keys in
/// this order: task, policy, preset, engine (when set), n, agree (when set), successes, rate,
/// ci95, mean_cycles, the extras, p_mcnemar (learned rows with a baseline), episodes_per_s
/// (when set); table columns task, preset, policy, engine, n, agree, successes, rate, Wilson 95%
/// CI, mean cycles, p McNemar, the extras, episodes/s (engine, agree and episodes/s only on rows
/// with an engine).
report::Row ResultRow(const SkillBenchRow& row);

/// A second engine for a skill benchmark (see the file comment).
struct EngineBench {
  MoveEngine* engine = nullptr;
  std::string name = "rcssserver";  // the rows' engine
  // The physics is noise-free: count the episodes that end on the engine as in libsim.
  bool agree = false;
  // After each engine episode: the row ("kick-2.5 learned"), episodes done, episodes of the row.
  std::function<void(const std::string& row, int done, int total)> progress;
  // When set, the engine rows stop after the current episode (partial rows, n says how many).
  const std::atomic<bool>* stop = nullptr;
  bool Stopped() const { return stop != nullptr && stop->load(); }
};

/// Paired evaluation of a move: `learned` and `baseline` (either may be null) on the same starts.
/// `secondary_column` (with `secondary`) adds the rate of successes passing the secondary test.
/// With `engine`, each policy's libsim row is followed by its row on the engine (same starts;
/// McNemar between the engine's learned and baseline episodes; none once stopped).
template <MoveMdp M>
std::vector<SkillBenchRow> BenchmarkMove(
    const M& mdp, const std::string& task, const std::string& preset,
    const MovePolicy<typename M::State>* learned, const MovePolicy<typename M::State>* baseline,
    const std::vector<typename M::State>& starts,
    const std::function<bool(const typename M::State&)>& secondary = {},
    const std::string& secondary_column = "", const EngineBench* engine = nullptr) {
  using Clock = std::chrono::steady_clock;
  std::optional<MoveEvalResult> l, b, el, eb;
  double seconds[4] = {0.0, 0.0, 0.0, 0.0};  // l, el, b, eb
  const auto timed = [&](int k, const auto& run) {
    const Clock::time_point t0 = Clock::now();
    auto r = run();
    seconds[k] = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  };
  // With an engine, libsim plays as a client sees it (LibsimClientEngine), so that both rows
  // measure the same thing; alone, with its own events and all threads.
  const auto in_sim = [&](const MovePolicy<typename M::State>& policy) {
    if constexpr (CycleMdp<M>) {
      if (engine != nullptr) {
        LibsimClientEngine client(mdp.params());
        return EvaluateMovePolicyWith<M>(mdp, policy, starts, &client, secondary);
      }
    }
    return EvaluateMovePolicy<M>(mdp, policy, starts, secondary);
  };
  if (learned) l = timed(0, [&] { return in_sim(*learned); });
  if (baseline) b = timed(2, [&] { return in_sim(*baseline); });
  const auto on_engine = [&](const MovePolicy<typename M::State>& policy,
                             const std::string& name) -> std::optional<MoveEvalResult> {
    if (engine == nullptr || engine->Stopped()) return std::nullopt;
    if constexpr (CycleMdp<M>) {
      const std::string label = task + " " + name;
      const int total = static_cast<int>(starts.size());
      return EvaluateMovePolicyWith<M>(mdp, policy, starts, engine->engine, secondary,
                                       [&](size_t i) {
                                         if (engine->progress) {
                                           engine->progress(label, static_cast<int>(i) + 1, total);
                                         }
                                         return !engine->Stopped();
                                       });
    } else {
      throw std::logic_error(task + ": the move does not say what one cycle steps (no Cycle)");
    }
  };
  if (learned) el = timed(1, [&] { return on_engine(*learned, "learned"); });
  if (baseline) eb = timed(3, [&] { return on_engine(*baseline, "baseline"); });
  const auto row = [&](const MoveEvalResult& r, const std::string& policy,
                       const std::string& engine_name, double wall) {
    SkillBenchRow out;
    out.task = task;
    out.policy = policy;
    out.preset = preset;
    out.engine = engine_name;
    out.summary = r.summary;
    if (engine != nullptr && wall > 0.0) out.episodes_per_s = r.summary.n / wall;
    if (!secondary_column.empty()) {
      out.extras.emplace_back(
          secondary_column, r.summary.n > 0 ? static_cast<double>(r.secondary) / r.summary.n : 0.0);
    }
    return out;
  };
  const auto agree = [](const MoveEvalResult& sim, const MoveEvalResult& other) {
    int64_t n = 0;
    for (size_t i = 0; i < other.episodes.size(); ++i) {
      n += sim.episodes[i].success == other.episodes[i].success &&
           sim.episodes[i].cycles == other.episodes[i].cycles;
    }
    return n;
  };
  const auto paired = [](const MoveEvalResult& x, const MoveEvalResult& y) {
    return x.episodes.size() == y.episodes.size()
               ? std::optional<double>(rl::McNemar(x.SuccessFlags(), y.SuccessFlags()).p_value)
               : std::nullopt;
  };
  const std::string sim_name = engine ? "libsim" : "";
  const auto add = [&](const std::optional<MoveEvalResult>& r,
                       const std::optional<MoveEvalResult>& other, const std::string& policy,
                       const std::optional<MoveEvalResult>& against, bool learned_row,
                       std::vector<SkillBenchRow>* rows) {
    const int k = learned_row ? 0 : 2;
    rows->push_back(row(*r, policy, sim_name, seconds[k]));
    if (learned_row && b) rows->back().p_mcnemar = paired(*r, *b);
    if (!other) return;
    rows->push_back(row(*other, policy, engine->name, seconds[k + 1]));
    if (engine->agree) rows->back().agree = agree(*r, *other);
    if (learned_row && against) rows->back().p_mcnemar = paired(*other, *against);
  };
  std::vector<SkillBenchRow> rows;
  if (l) add(l, el, "learned", eb, true, &rows);
  if (b) add(b, eb, "baseline", std::nullopt, false, &rows);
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
  // The physics every row runs under instead of the preset's (e.g. the server's, noise off);
  // nets are still checked against the preset they were trained under.
  std::optional<sim::Params> physics;
  const EngineBench* engine = nullptr;  // also play every row on this engine (see above)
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
  const EngineBench* engine = nullptr;  // SkillBenchSettings::engine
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
