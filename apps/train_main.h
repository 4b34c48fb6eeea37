// The body of train-skill and train-kick: trains one move (one variant) from its skill-table
// entry (skills/skill_table.h) with the flags of its settings table, prints the effective
// settings, one progress line per learning cycle, and at the end (or after Ctrl-C, which stops
// after the current cycle; a second Ctrl-C exits at once) what was written and, when stopped,
// the exact command that resumes the run.
// Exit codes: 0 done, 130 interrupted, 2 bad input (flags, preset or conf, checkpoint), 1 other.
#pragma once

#include <cstdio>
#include <cstring>
#include <string>

#include "apps/cli.h"
#include "skills/common/skill_def.h"
#include "skills/skill_table.h"

namespace stormer::apps {

inline int TrainMain(int argc, char** argv, const char* program, const std::string& fixed_skill) {
  namespace skills = stormer::skills;
  // The skill decides the flags (its variants and encodings): find it first.
  std::string skill = fixed_skill;
  for (int i = 1; i < argc && fixed_skill.empty(); ++i) {
    if (std::strcmp(argv[i], "--skill") == 0 && i + 1 < argc) skill = argv[i + 1];
    if (std::strncmp(argv[i], "--skill=", 8) == 0) skill = argv[i] + 8;
  }
  std::string names;
  for (const std::string& n : skills::SkillNames()) names += (names.empty() ? "" : ", ") + n;
  const skills::SkillDef* def = skills::FindSkill(skill.empty() ? "kick" : skill);
  if (def == nullptr) {
    std::fprintf(stderr, "%s: --skill %s: unknown skill (one of %s)\n", program,
                 rl::Clip(skill).c_str(), names.c_str());
    return 2;
  }
  CLI::App app{std::string(program) + ": learn a move's value nets (" + def->summary +
               "); skills: " + names};
  skills::SkillTrainSettings settings = skills::SkillDefaults(*def);
  const rl::SettingsTable<skills::SkillTrainSettings> table = skills::SkillTable(*def, settings);
  TableFlags<skills::SkillTrainSettings> flags(app, table, settings);
  bool quiet = false;
  app.add_flag("--quiet", quiet, "print errors only");
  if (const int code = ParseOrExit(app, argc, argv, program); code >= 0) return code;

  return GuardedRun(program, [&]() {
    flags.Apply(&settings);
    if (!fixed_skill.empty() && settings.skill != fixed_skill) {
      throw std::invalid_argument("--skill " + rl::Clip(settings.skill) + ": " + program +
                                  " trains " + fixed_skill + " only (use train-skill)");
    }
    rl::TrainingCallbacks callbacks;
    callbacks.stop = &StopFlag();
    const int cycles = settings.cycles;
    callbacks.progress = [quiet, cycles](const rl::CurvePoint& p) {
      if (quiet) return;
      std::printf(
          "cycle %d/%d  updates %lld  success %.3f [%.3f, %.3f] (held-out n=%lld)  mean steps "
          "%.1f  %.1f s\n",
          p.cycle, cycles, static_cast<long long>(p.updates), p.progress.rate, p.progress.ci95.lo,
          p.progress.ci95.hi, static_cast<long long>(p.progress.n), p.progress.mean_steps,
          p.cycle_seconds);
      std::fflush(stdout);
    };
    // Print the resolved settings before training starts (paths derived, variant canonical).
    skills::SkillTrainSettings shown = settings;
    if (!(def->variants.size() == 1 && def->variants[0].empty()) && def->parse_variant) {
      const std::string v = def->parse_variant(shown.variant);
      if (!v.empty()) shown.variant = v;
    }
    if (!shown.variant.empty() || (def->variants.size() == 1 && def->variants[0].empty())) {
      try {
        shown = skills::ResolveSkillTrainSettings(shown, def->task(shown.variant));
      } catch (const std::exception&) {
        // TrainSkill reports it.
      }
    }
    if (!quiet) std::printf("%s\n%s\n", program, rl::DescribeSettings(table, shown).c_str());
    std::fflush(stdout);
    InstallStopOnSigint("\ninterrupt: stopping after this cycle (Ctrl-C again to quit now)\n");
    const skills::SkillTrainResult result = skills::TrainSkill(*def, settings, callbacks);
    const skills::SkillTrainSettings& s = result.settings;
    const rl::TrainingRunResult& run = result.run;
    if (run.stopped) {
      std::printf(
          "stopped after cycle %lld/%d (%lld updates); wrote %s (status interrupted), %s, %s\n"
          "checkpoint: %s\nresume with:\n  %s\n",
          static_cast<long long>(run.cycles_done), s.cycles, static_cast<long long>(run.updates),
          s.out.c_str(), s.curve_csv.c_str(), s.curve_svg.c_str(), s.checkpoint.c_str(),
          rl::SettingsCommandLine(program, table, s, "--resume").c_str());
      return 130;
    }
    if (!quiet) {
      const rl::CurvePoint last = run.curve.empty() ? rl::CurvePoint{} : run.curve.back();
      std::printf(
          "done: %lld cycles, %lld updates, %.1f s; final held-out success %.3f [%.3f, %.3f]\n"
          "wrote %s, %s, %s (checkpoint %s)\n",
          static_cast<long long>(run.cycles_done), static_cast<long long>(run.updates),
          run.wall_seconds, last.progress.rate, last.progress.ci95.lo, last.progress.ci95.hi,
          s.out.c_str(), s.curve_csv.c_str(), s.curve_svg.c_str(), s.checkpoint.c_str());
    }
    return 0;
  });
}

}  // namespace stormer::apps
