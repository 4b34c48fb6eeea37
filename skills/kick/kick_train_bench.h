// The kick training-speed benchmark: wall-clock seconds from a fresh net to a success rate.
//
// For each speed class, a fresh train-kick run (TrainKick with the shipped nets' settings: seed,
// 2000 trials per cycle, learning rate 0.3, 5-20-1 net) is stopped after the first learning cycle
// whose greedy policy reaches `target` success on the held-out progress set (KickTestStarts set
// 0, 300 starts), or after max_cycles. The seconds are the run's wall time up to the end of that
// cycle: training, the held-out evaluation that establishes the rate, and the checkpoint write.
// The classes run one after another, each on all `threads`, in a scratch directory that is
// removed afterwards. Everything but the timing is deterministic (same cycles, updates and rates
// for any thread count).
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "skills/kick/learning_curve.h"

namespace stormer::skills {

/// Settings of the training-speed benchmark.
struct KickTrainBenchSettings {
  std::vector<int> classes = {0, 1, 2, 3};  // speed-class indices
  std::string preset = "v19";               // preset name or conf path
  double target = 0.95;                     // success rate on the progress set to reach
  int max_cycles = 30;                      // give up after this many learning cycles
  uint64_t seed = 1;                        // training seed
  int threads = 0;                          // OpenMP threads (0 = all)
  std::string scratch_dir;                  // where runs write; "" = a fresh temporary directory
};

/// One class's result.
struct KickTrainBenchRow {
  std::string task;      // "train-kick-2.5"; "train-kick-all" for the total
  std::string preset;    // preset as given
  int threads = 0;       // OpenMP threads used
  double target = 0.0;   // the success rate to reach
  bool reached = false;  // reached within max_cycles (the total: every class did)
  int cycles = 0;        // learning cycles run (the total: summed)
  int64_t updates = 0;   // states backed up (the total: summed)
  double seconds = 0.0;  // wall time to the end of the last cycle run, s (the total: summed)
  double rate = 0.0;     // progress-set success after the last cycle run (the total: the lowest)
  double ci_low = 0.0;   // its Wilson 95% interval
  double ci_high = 0.0;
  int n = 0;  // progress-set episodes
};

/// Runs the benchmark: one row per class, then the "train-kick-all" total. `progress` (optional)
/// is called after every learning cycle with the class's task name and the curve point. Throws
/// what TrainKick throws (bad preset, infeasible class, unwritable scratch directory).
std::vector<KickTrainBenchRow> RunKickTrainBenchmark(
    const KickTrainBenchSettings& settings,
    const std::function<void(const std::string&, const KickCurvePoint&)>& progress = {});

/// {"task": "train-kick-2.5", "preset": "v19", "threads": 2, "target": 0.95, "reached": true,
///  "cycles": 1, "updates": 9876, "seconds": 1.52, "rate": 0.99, "ci95": [0.971, 0.997],
///  "n": 300}
nlohmann::ordered_json KickTrainBenchRowJson(const KickTrainBenchRow& row);

/// The rows as a text table with a header line.
std::string KickTrainBenchTable(const std::vector<KickTrainBenchRow>& rows);

}  // namespace stormer::skills
