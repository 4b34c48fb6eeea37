// The body of train-attack (--task NAME, any task of the table) and of its fixed-task names
// train-2v1 and train-2v2: trains the attack's independent learners, one per attacker
// (tactics/attack_train.h), with the flags of its settings table, prints the effective settings,
// one progress line per learning-curve point, and at the end (or after Ctrl-C, which stops after
// the current round with a checkpoint; a second Ctrl-C exits at once) what was written and, when
// stopped, the exact command that resumes the run.
// Exit codes: 0 done, 130 interrupted, 2 bad input (flags, preset, files), 1 other.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "tactics/attack_learner.h"
#include "tactics/attack_train.h"

namespace stormer::apps {

/// `task` fixes the task (train-2v1, train-2v2: no --task flag); "" takes it from --task.
inline int TrainAttackMain(int argc, char** argv, const char* program, const std::string& task) {
  namespace tactics = stormer::tactics;
  using S = tactics::AttackTrainSettings;
  CLI::App app{std::string(program) + ": learn the " + (task.empty() ? "N-vs-M" : task) +
               " attack (one independent learner per attacker over the moves, METHODS.md 3-5)"};
  S settings;
  if (!task.empty()) settings.task = task;
  const std::vector<std::string> skip =
      task.empty() ? std::vector<std::string>{} : std::vector<std::string>{"task"};
  const rl::SettingsTable<S> table = tactics::AttackTrainTable();
  TableFlags<S> flags(app, table, settings, skip);
  bool quiet = false;
  app.add_flag("--quiet", quiet, "print errors only");
  bool list_learners = false;
  app.add_flag("--list-learners", list_learners,
               "print the learners of the table, one per line, and exit");
  if (const int code = ParseOrExit(app, argc, argv, program); code >= 0) return code;
  if (list_learners) {
    for (const tactics::AttackLearnerDef& d : tactics::AttackLearners()) {
      std::printf("%s\n", d.name.c_str());
    }
    return 0;
  }
  return GuardedRun(program, [&]() {
    flags.Apply(&settings);
    const S shown = tactics::ResolveAttackTrainSettings(settings);
    if (!quiet) std::printf("%s\n%s\n", program, rl::DescribeSettings(table, shown).c_str());
    std::fflush(stdout);
    tactics::AttackTrainCallbacks callbacks;
    callbacks.stop = &StopFlag();
    const int64_t total = shown.episodes;
    callbacks.progress = [quiet, total](const rl::CurvePoint& p) {
      if (quiet) return;
      std::printf(
          "episodes %lld/%lld  scoring %.3f [%.3f, %.3f] (progress set n=%lld)  mean cycles "
          "%.1f  training goals %.3f  %.1f s\n",
          static_cast<long long>(p.updates), static_cast<long long>(total), p.progress.rate,
          p.progress.ci95.lo, p.progress.ci95.hi, static_cast<long long>(p.progress.n),
          p.progress.mean_steps, p.train_success, p.cycle_seconds);
      std::fflush(stdout);
    };
    InstallStopOnSigint("\ninterrupt: stopping after this round (Ctrl-C again to quit now)\n");
    const tactics::AttackTrainResult r = tactics::TrainAttack(settings, callbacks);
    const S& s = r.settings;
    if (r.stopped) {
      std::printf(
          "stopped after %lld/%lld episodes; wrote %s (status interrupted), %s, %s\n"
          "checkpoint: %s\nresume with:\n  %s\n",
          static_cast<long long>(r.episodes_done), static_cast<long long>(s.episodes),
          s.out.c_str(), s.curve_csv.c_str(), s.curve_svg.c_str(), s.checkpoint.c_str(),
          rl::SettingsCommandLine(program, table, s, "--resume", skip).c_str());
      return 130;
    }
    if (!quiet) {
      const rl::CurvePoint last = r.curve.empty() ? rl::CurvePoint{} : r.curve.back();
      std::printf(
          "done: %lld episodes, %lld transitions, %.1f s; final progress-set scoring %.3f "
          "[%.3f, %.3f] (greedy %.3f)\nwrote %s, %s, %s (checkpoint %s)\n",
          static_cast<long long>(r.episodes_done), static_cast<long long>(r.transitions),
          r.wall_seconds, last.progress.rate, last.progress.ci95.lo, last.progress.ci95.hi,
          r.greedy_progress_rate, s.out.c_str(), s.curve_csv.c_str(), s.curve_svg.c_str(),
          s.checkpoint.c_str());
    }
    return 0;
  });
}

}  // namespace stormer::apps
