// Learning the attack (METHODS.md §3.5, §4, §5): one independent learner per attacker, each with
// its own per-move Q nets (23 in 2v1 / 2v2), learning from the same costs without seeing each
// other's choices.
//
// The learners are a table (attack_learner.h: iql, optimistic, nfq, lambda, rollout); each attacker
// has its own. Exploration: epsilon-greedy, epsilon falling linearly from epsilon_start to
// epsilon_end over the run's episodes; with a teacher, a share of the moves is the teacher's.
//
// Data flow per round: `batch` training episodes (TrainingAttackStart(seed, e)) are played in
// parallel with the nets frozen, each with its own exploration stream; their transitions are
// then handed to the learners in episode order (agent 0's, then agent 1's, ...). So results are
// identical for any thread count. The run is librl's training run (training_run.h), one learning
// cycle per eval_every episodes: after each, the greedy policy is scored on the progress set
// (held-out set 0, eval_episodes episodes) for a learning-curve point, a checkpoint and a progress
// report; a stop (Ctrl-C) is taken after the current round with a checkpoint inside the cycle,
// and a resumed run ends with exactly the nets of an uninterrupted one.
//
// Online Q-learning is noisy from point to point; with keep_best (the default) the net file holds
// the nets of the curve point with the best progress-set rate (earliest on ties), a selection on
// the progress set only, never on the benchmark set.
//
// Output: one net file with every agent's nets (agent 0's, then agent 1's, ...), the curve as CSV
// and SVG (with greedy's progress-set rate and the paper's rate as reference lines), and the
// checkpoint.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "librl/learning_curve.h"
#include "librl/net_file.h"
#include "librl/settings_table.h"
#include "librl/smdp_q.h"
#include "tactics/attack_eval.h"
#include "tactics/attack_learner.h"

namespace stormer::tactics {

/// Everything a training run is given.
struct AttackTrainSettings {
  std::string task = "2v1";            // a task of the table (attack_task.h)
  std::string learner = "optimistic";  // a learner of the table (attack_learner.h)
  LearnerKnobs knobs;                  // that learner's knobs (its flags; unset: its defaults)
  std::string preset = "v19";          // physics and the skills' nets
  std::string nets_dir;                // the skills' nets ("" = DataDir()/nets)
  uint64_t seed = 1;
  int threads = 0;           // OpenMP threads, 0 = all; same results for any
  int64_t episodes = 20000;  // training episodes
  int batch = 50;            // episodes per round (played with frozen nets)
  double epsilon_start = 0.1;
  double epsilon_end = 0.02;
  // A teacher: at each decision of a training episode, with a probability falling linearly from
  // teacher_start to teacher_end over the run, the attacker plays the move of this baseline
  // (AttackBaselines(), e.g. "rules") instead of its own epsilon-greedy one; Q-learning is
  // off-policy, so the learner learns the values of its greedy policy from the teacher's play.
  // "" = none.
  std::string teacher;
  double teacher_start = 0.5;
  double teacher_end = 0.0;
  std::string hidden = "16";  // hidden layer sizes, comma-separated
  double init_range = 0.1;    // initial weights uniform in [-this, this]
  int eval_every = 2000;      // episodes between learning-curve points
  int eval_episodes = 200;    // progress-set episodes per point
  std::string out;            // net file ("" = tactic-<task>-<learner>-seed<N>.net)
  std::string curve_csv;      // "" = out with .csv
  std::string curve_svg;      // "" = out with .svg
  std::string checkpoint;     // "" = out with .ckpt
  bool keep_best = true;      // write the nets of the best curve point (progress set)
  bool resume = false;        // continue from the checkpoint
};

/// The settings table (flags, printing, resume keys, net-file metadata).
rl::SettingsTable<AttackTrainSettings> AttackTrainTable();
/// Paths derived and values checked (std::invalid_argument / rl::SettingError naming the
/// setting).
AttackTrainSettings ResolveAttackTrainSettings(const AttackTrainSettings& settings);
/// Observers of a run.
struct AttackTrainCallbacks {
  std::function<void(const rl::CurvePoint&)> progress;  // after each curve point's checkpoint
  const std::atomic<bool>* stop = nullptr;  // polled after every round; stops with a checkpoint
};

/// What a run did.
struct AttackTrainResult {
  AttackTrainSettings settings;  // resolved
  bool stopped = false;
  bool resumed = false;
  int64_t episodes_done = 0;
  int64_t transitions = 0;            // SMDP transitions learned from (both agents)
  double wall_seconds = 0.0;          // across resumes
  double greedy_progress_rate = 0.0;  // greedy on the progress set
  int64_t best_episodes = 0;          // keep_best: the curve point whose nets were written
  double best_rate = -1.0;            // and its progress-set rate
  std::vector<rl::CurvePoint> curve;
};

/// Runs (or resumes) the training; throws std::invalid_argument / rl::SettingError for bad
/// settings, rl::FileError for unusable files (and, on a fresh run, for an existing checkpoint,
/// which it will not overwrite).
AttackTrainResult TrainAttack(const AttackTrainSettings& settings,
                              const AttackTrainCallbacks& callbacks = {});

}  // namespace stormer::tactics
