// Training the PPQ tactic's success nets (ppq_policy.h says what they are): situations from
// exploring episodes on training seeds, each with-ball move executed alone and labelled, Rprop
// fits, and the threshold chosen on the progress set (held-out set 0).
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "librl/eval.h"
#include "tactics/ppq_policy.h"

namespace stormer::tactics {

/// How the PPQ nets are trained.
struct PpqTrainSettings {
  std::string task = "2v1";  // a task of the table (attack_task.h)
  std::string preset = "v19";
  std::string nets_dir;
  uint64_t seed = 1;
  int threads = 0;
  int situations = 3000;  // labelled situations (each gives one pattern per with-ball move)
  double explore = 0.5;   // situation episodes: probability of a random move per decision
  int epochs = 300;       // Rprop epochs per net
  int hidden = 5;
  int label_max_cycles = 40;  // a pass or shot must succeed within this many cycles
  int eval_episodes = 200;    // progress-set episodes per threshold
  std::string out;            // "" = ppq-<task>-<preset label>-seed<N>.net
};

/// What training did.
struct PpqTrainResult {
  PpqTrainSettings settings;  // resolved
  PpqNets nets;
  std::vector<double> positive_rate;  // per with-ball move: the fraction of successful labels
  std::vector<std::pair<double, rl::SuccessSummary>> sweep;  // threshold -> progress-set rate
  double seconds = 0.0;
};

/// Labels, fits, sweeps the threshold and writes the net file (atomically).
PpqTrainResult TrainPpq(const PpqTrainSettings& settings,
                        const std::function<void(const std::string&)>& progress = {});

}  // namespace stormer::tactics
