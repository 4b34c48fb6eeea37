// The tactics benchmark, the project's main job: for each attack task (2v1 and 2v2 by default,
// any of the task table with --tasks) and each defender style (chase, the task's; guard and
// mark, the robustness rows: DefenderStyle), every policy on the same fixed evaluation episodes
// (held-out set `test_set`, seeds disjoint from training): scoring rate with n and its Wilson
// 95 % interval, mean cycles to a goal, the exact McNemar p-value of the policy against greedy
// and, for the learners, against every baseline (paired by episode), and the paper's figure
// beside ours (chase rows only).
//
// Policies (rows, in this order): the hand-coded baselines of AttackBaselines() (greedy, METHODS.md
// §3.6; script: pass at once, then shoot; rules: action-chain rules); ppq (§6, the shipped
// success nets data/nets/ppq-<task>-<preset>.net); with planner_rollouts > 0 the rollout
// planner's reference row (planner_policy.h); learned, the best shipped learner; then one row
// per learner of the table (data/nets/tactic-<task>-<learner>-<preset>.net). "learned" is chosen
// by the progress-set rate recorded in the net files (held-out set 0), never by the benchmark
// set, and repeats that learner's row under its name.
//
// It also writes a few episodes per policy as .rcg logs (rcg_dir/<task>-<policy>-<i>.rcg, i the
// episode's index in the held-out set, from rcg_first on; chase rows only) so that the play can
// be watched in rcssmonitor or soccerwindow2: a message at every decision (board 1, `A2: pass`)
// and, every cycle, each defender's earliest-reach point on the log board (board 2,
// `(reach (r 1) X Y C)`: where and in how many cycles it can reach the ball, EarliestReach at
// full power). With `html`, each log also gets its replay page beside it (<name>.html,
// libview/replay.h) and the folder an index.html linking every page written, rewritten after
// each policy's logs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "libreport/result_row.h"
#include "librl/eval.h"
#include "tactics/attack_engine.h"
#include "tactics/attack_env.h"
#include "tactics/attack_eval.h"

namespace stormer::tactics {

/// What to run.
struct AttackBenchSettings {
  std::vector<std::string> tasks = {"2v1", "2v2"};
  std::string preset = "v19";
  std::string nets_dir;         // "" = DataDir()/nets (the skills' nets; the tactics' by default)
  std::string tactic_nets_dir;  // the tactic-*.net and ppq-*.net files ("" = nets_dir)
  uint64_t test_set = 1;        // the evaluation episodes' set (1 = the documented benchmark set)
  int episodes = 1000;
  int threads = 0;
  std::string rcg_dir;         // the .rcg logs' folder ("" = no logs: written only where asked)
  int rcg_episodes = 2;        // logged episodes per policy
  int rcg_first = 0;           // the first logged episode (episodes rcg_first, rcg_first + 1, ...)
  bool html = true;            // a replay page beside each log, and rcg_dir/index.html
  bool allow_missing = false;  // skip a policy whose nets are missing (else an error)
  /// The defenders' styles, one block of rows each (DefenderStyle): the task's (chase) first,
  /// then the robustness rows against defenders no policy trained with.
  std::vector<std::string> defenders = {"chase", "guard", "mark"};
  /// The rollout planner's row (planner_policy.h: a reference, not a baseline; it reads the
  /// simulator at decision time): its rollouts per move, 0 = no row (the default: it costs
  /// about 14 x rollouts episodes per decision).
  int planner_rollouts = 0;
  std::string planner_base = "rules";
  /// Also play every row (but the planner's) on this engine (e.g. the real rcssserver): each
  /// policy's libsim row is followed by its engine row on the same episodes, its p-values
  /// against the engine rows of the baselines.
  const AttackEngineBench* engine = nullptr;
  /// The physics every row runs under instead of the preset's (e.g. the server's, noise off);
  /// the nets are still checked against the preset.
  std::optional<sim::Params> physics;
};

/// One row.
struct AttackBenchRow {
  std::string task;
  std::string defenders = "chase";  // DefenderStyleName
  std::string policy;
  std::string source;          // the net file, or "" for greedy
  rl::SuccessSummary summary;  // goals; mean_steps = mean cycles to a goal
  int lost = 0, out = 0, timeouts = 0;
  double mean_passes = 0.0;
  double p_mcnemar = 1.0;    // against greedy (1 for greedy itself)
  int only_policy = 0;       // episodes this policy scored and greedy did not
  int only_greedy = 0;       // and the other way round
  double paper_rate = -1.0;  // the paper's figure (-1: none)
  // Against the baselines of the same block (AttackBaselines() and ppq), for the learned rows:
  // the McNemar p against each (in row order), and the best-scoring baseline's name and p.
  std::vector<std::pair<std::string, double>> p_baselines;
  std::string best_baseline;
  double p_best_baseline = 1.0;
  double seconds = 0.0;       // wall time of the evaluation [timing]
  std::string engine;         // "" (libsim only), else "libsim" or the AttackEngineBench's name
  std::optional<int> agree;   // engine rows with AttackEngineBench::agree: episodes ending as in
                              // libsim (same outcome and cycle count), libsim being the
                              // AttackEngineBench's reference run where it has one
  std::optional<int> random;  // and of the others, those whose libsim run separated coincident
                              // objects at a random angle (the server draws its own angle)
  std::optional<int> agree_exact;  // with a reference run: the episodes ending as in the
                                   // libsim row (its policies seeing the exact state)
};

/// Runs the benchmark; `notes` receives one line per skipped policy or written log.
std::vector<AttackBenchRow> RunAttackBenchmark(const AttackBenchSettings& settings,
                                               std::vector<std::string>* notes);

/// The row as a result row (libreport): JSON {"task", "defenders", "policy", "n", "successes",
/// "rate", "ci95", "mean_cycles", "p_mcnemar", "only_policy", "only_greedy", "paper_rate", "lost",
/// "out", "timeouts", "mean_passes", "best_baseline", "p_best_baseline", "p_baselines", "nets",
/// "seconds"} (exact values; p_mcnemar null for greedy, the baseline fields null for the baselines,
/// paper_rate null without a figure); table columns task, policy, n, scored (%), 95% CI (%),
/// cycles, p McNemar, p vs best (the best baseline), paper, lost, out, time, passes (defenders
/// after task). Rows with an engine add "engine" after "policy" (table column engine),
/// "agree", "random" and "agree_exact" after "n" (table columns agree, random and exact, "-"
/// where absent; JSON null), and "episodes_per_s" at the end.
report::Row ResultRow(const AttackBenchRow& row);

}  // namespace stormer::tactics
