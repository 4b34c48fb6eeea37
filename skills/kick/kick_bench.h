// The kick benchmark (METHODS.md §7): for each speed class and parameter preset, the shipped
// learned net (DataDir()/nets/kick-<speed>-<preset>.net) and the hand-coded baseline on the same
// held-out benchmark starts (KickTestStarts set 1, paired episodes), with success rate, Wilson 95%
// interval, mean commands of the successes, and the rate measured on the observed next-cycle ball
// velocity / ball_decay (reported beside the departure-velocity rate, METHODS.md §1.2).
//
// A net is only used if it was trained under the preset's physics (its params_hash equals
// ParamsHash of the preset) and with this MDP's features; anything else is an error naming the
// file. Classes a preset cannot reach (3.0 under paper, ball_speed_max 2.7) are skipped with a
// note.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "librl/net.h"
#include "libsim/params.h"
#include "skills/kick/kick_eval.h"
#include "skills/kick/kick_mdp.h"

namespace stormer::skills {

/// Settings of the kick benchmark.
struct KickBenchSettings {
  std::vector<int> classes = {0, 1, 2, 3};              // speed-class indices
  std::vector<std::string> presets = {"v19", "paper"};  // preset names (or conf paths)
  int episodes = 1000;                                  // benchmark starts per class (set 1)
  std::string nets_dir;        // where the nets are; "" = DataDir() + "/nets"
  bool allow_missing = false;  // a missing net skips its learned row (with a note), no error
  bool baseline = true;        // also evaluate the hand-coded baseline
};

/// One benchmark row.
struct KickBenchRow {
  std::string task;            // "kick-2.5"
  std::string policy;          // "learned" or "baseline"
  std::string preset;          // preset name as given
  int n = 0;                   // episodes
  int successes = 0;           // S+ on the departure velocity
  int successes_observed = 0;  // S+ also on the observed velocity / ball_decay
  double rate = 0.0;           // successes / n
  double ci_low = 0.0;         // Wilson 95% interval of rate
  double ci_high = 0.0;
  double mean_cycles = 0.0;    // mean commands of the successful episodes
  double rate_observed = 0.0;  // successes_observed / n
};

/// Rows and notes (skipped combinations) of a benchmark run.
struct KickBenchReport {
  std::vector<KickBenchRow> rows;
  std::vector<std::string> notes;
};

/// An unusable net file or bad benchmark settings; what() names the file where there is one.
class KickBenchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The path of the net of class c under `preset` in `nets_dir` ("" = DataDir()/nets).
std::string KickNetPath(const std::string& nets_dir, int speed_class, const std::string& preset);

/// Loads a kick net file for class c and checks it against the physics and the MDP: params_hash
/// == ParamsHash(params), the "task" metadata (if any) names class c, the feature names equal
/// the MDP's for the file's encoding, the nets fit the MDP. Returns the nets and sets *encoding
/// (from the "encoding" metadata, K5 if absent). Throws KickBenchError / rl::FileError naming
/// the file.
std::vector<rl::Net> LoadKickNets(const std::string& path, const sim::Params& params,
                                  int speed_class, KickEncoding* encoding);

/// A Wilson interval as a JSON pair [lo, hi], rounded outwards to 3 decimals so that it still
/// contains the rate.
nlohmann::ordered_json Ci95Json(double lo, double hi);

/// A row from an evaluation result.
KickBenchRow MakeKickBenchRow(const std::string& task, const std::string& policy,
                              const std::string& preset, const MoveEvalResult& result);

/// Runs the benchmark (see the file comment). Every net is loaded and checked before anything is
/// evaluated. Throws KickBenchError for a missing net (unless allow_missing), a mismatched net,
/// an empty class or preset list, or episodes < 1; sim::ParamsError for a bad preset.
KickBenchReport RunKickBenchmark(const KickBenchSettings& settings);

/// One row as a JSON object, keys in this order: task, policy, preset, n, successes, rate,
/// ci95 (the Wilson interval rounded outwards to 3 decimals), mean_cycles (2 decimals),
/// rate_observed; e.g. {"task": "kick-2.5", "policy": "learned", "preset": "v19", "n": 1000,
/// "successes": 962, "rate": 0.962, "ci95": [0.948, 0.973], "mean_cycles": 4.1,
/// "rate_observed": 0.93}. Rates are exact (shortest round-trip form).
nlohmann::ordered_json KickBenchRowJson(const KickBenchRow& row);

/// The rows as a plain-text table with a header line.
std::string KickBenchTable(const std::vector<KickBenchRow>& rows);

}  // namespace stormer::skills
