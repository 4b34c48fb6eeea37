// benchmark: prints measured figures.
// - With no task flag, or `--tactics`: the main job (tactics/attack_bench.h): for 2v1 and 2v2,
//   greedy, PPQ and the learned policies (shipped nets) on the same held-out episodes
//   (--test-set, default 1): scoring rate, n, Wilson 95 % interval, mean cycles, McNemar p
//   against greedy, the paper's figures; a few episodes per policy as .rcg logs (--rcg-dir).
// - `--sim` times the simulator (cycles per second for one player and the ball, a noisy 2v2
//   world on one thread, and a batch of 2v2 worlds on all cores) and the learned kick,
//   intercept and dribble decisions per second on one core (rows decide-kick, ...).
// - `--skill NAME|all` evaluates a move's shipped nets (data/nets/<task>-<preset>.net) against
//   its hand-coded baseline on held-out starts (--test-set, default 1), per variant and preset
//   (skills/common/skill_bench.h); `--variants 2.5,3.0 --presets v19` subsets.
// - `--train NAME|all` times learning: per variant, seconds from a fresh net to the move's target
//   rate (or --target) on the held-out progress set, under --preset.
// - `--decide NAME|all` times the learned skills' decisions per second on one core.
// - `--soak` plays long refereed 2v2 and 11v11 games under random legal and illegal commands
//   for --cycles cycles, checking the simulator's invariants every cycle (libsim/soak.h); prints
//   cycles, cycles per second, violations (the first few described on stderr) and resident
//   memory growth; exit 1 if any invariant was violated.
// With --json it prints one JSON array of rows (tactics rows first, then sim, skill and training
// rows).
// Exit codes: 0 ok, 2 bad input (flags, preset, a missing or mismatched net file), 1 other.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "libsim/bench/sim_bench.h"
#include "libsim/params.h"
#include "libsim/soak.h"
#include "skills/skill_table.h"
#include "tactics/attack_bench.h"

namespace {

// The skills named by `name` ("all" = every skill).
std::vector<const stormer::skills::SkillDef*> Skills(const std::string& name) {
  if (name.empty()) return {};
  if (name == "all") return stormer::skills::AllSkills();
  const stormer::skills::SkillDef* def = stormer::skills::FindSkill(name);
  if (def == nullptr) throw std::invalid_argument("unknown skill '" + name + "'");
  return {def};
}

}  // namespace

int main(int argc, char** argv) {
  namespace skills = stormer::skills;
  namespace apps = stormer::apps;
  std::vector<std::string> choices = skills::SkillNames();
  choices.push_back("all");
  CLI::App app{"stormer benchmark: simulator throughput and learned skills"};
  bool sim = false;
  bool tactics_rows = false;
  bool json = false;
  stormer::tactics::AttackBenchSettings attack;
  std::string tasks = "2v1,2v2";
  std::string preset = "v19";
  std::string skill;
  std::string variants;
  std::string presets = "v19,paper";
  std::string train;
  std::string decide;
  double decide_seconds = 1.0;
  stormer::sim::SimBenchSettings settings;
  skills::SkillBenchSettings bench;
  skills::TrainBenchSettings train_bench;
  app.add_flag(
      "--tactics", tactics_rows,
      "the attack (--tasks, default 2v1,2v2): greedy, PPQ and learned policies on held-out "
      "episodes (the default job)");
  app.add_flag(
      "--sim", sim,
      "measure simulator cycles per second and kick/intercept/dribble decisions per second");
  app.add_option("--skill", skill, "evaluate a learned skill against its baseline, or all")
      ->check(CLI::IsMember(choices));
  app.add_option("--train", train, "time learning a skill from a fresh net, or all")
      ->check(CLI::IsMember(choices));
  app.add_option("--decide", decide,
                 "time a learned skill's decisions per second on one core, or all")
      ->check(CLI::IsMember(choices));
  app.add_option("--decide-seconds", decide_seconds,
                 "--decide, --sim: decision time measured per row")
      ->check(apps::FiniteRange(0.001, 3600.0))
      ->capture_default_str();
  app.add_flag("--json", json, "print one JSON array of result rows");
  app.add_option("--preset", preset, "--sim, --train: parameter preset name or conf file")
      ->capture_default_str();
  app.add_option("--seconds", settings.seconds, "--sim: wall time per measurement (s)")
      ->check(apps::FiniteRange(0.001, 3600.0))
      ->capture_default_str();
  app.add_option("--threads", settings.threads, "OpenMP threads (0 = all cores)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  app.add_option("--batch-worlds", settings.batch_worlds, "--sim: worlds in the batch measurement")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--variants,--classes", variants,
                 "--skill/--train: variants, e.g. kick speed classes 1.0,2.5 (default: all)");
  app.add_option("--target", train_bench.target,
                 "--train: progress-set rate to reach (default: the skill's target)")
      ->check(apps::FiniteRange(0.01, 1.0));
  app.add_option("--max-cycles", train_bench.max_cycles, "--train: learning cycles at most")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--seed", train_bench.seed, "--train: training seed")
      ->check(CLI::Range(uint64_t{0}, uint64_t{1} << 62))
      ->capture_default_str();
  app.add_option("--presets", presets, "--skill: presets (names or conf files)")
      ->capture_default_str();
  app.add_option("--rcg-dir", attack.rcg_dir,
                 "--tactics: directory for the .rcg logs of a few episodes per policy (default: "
                 "none)")
      ->capture_default_str();
  app.add_option("--tactic-nets", attack.tactic_nets_dir,
                 "--tactics: directory of the tactic-*.net and ppq-*.net files (default: "
                 "--nets-dir)");
  app.add_option("--tasks", tasks,
                 "--tactics: tasks of " + stormer::tactics::AttackTaskNames() +
                     ", e.g. 2v1,3v2 (default: 2v1,2v2)")
      ->capture_default_str();
  app.add_option("--rcg-episodes", attack.rcg_episodes, "--tactics: logged episodes per policy")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--episodes", bench.episodes, "--skill, --tactics: held-out episodes per row")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  app.add_option("--test-set", bench.test_set,
                 "--skill, --tactics: held-out set (1 = the benchmark set; any other id is a fresh "
                 "set never used in training or progress)")
      ->check(CLI::Range(uint64_t{0}, uint64_t{1} << 32))
      ->capture_default_str();
  app.add_option("--nets-dir", bench.nets_dir, "--skill: net directory (default data/nets)");
  app.add_flag("--allow-missing", bench.allow_missing,
               "--skill: skip the learned row of a missing net instead of failing");
  // --soak: the simulator's invariants over long random games (libsim/soak.h).
  bool soak = false;
  stormer::sim::SoakSettings soak_settings;
  app.add_flag("--soak", soak, "check the simulator's invariants over long random games");
  app.add_option("--cycles", soak_settings.cycles, "--soak: cycles to simulate")
      ->check(CLI::Range(int64_t{1}, int64_t{1} << 50))
      ->capture_default_str();
  app.add_option("--soak-seed", soak_settings.seed, "--soak: seed of worlds, commands and noise")
      ->check(CLI::Range(uint64_t{0}, uint64_t{1} << 62))
      ->capture_default_str();
  if (const int code = apps::ParseOrExit(app, argc, argv, "benchmark"); code >= 0) return code;
  if (!sim && skill.empty() && train.empty() && decide.empty() && !soak) {
    tactics_rows = true;  // the main job
  }
  if (settings.threads > 0) omp_set_num_threads(settings.threads);

  return apps::GuardedRun("benchmark", [&]() {
    const std::vector<const skills::SkillDef*> bench_skills = Skills(skill);
    const std::vector<const skills::SkillDef*> train_skills = Skills(train);
    const std::vector<const skills::SkillDef*> decide_skills = Skills(decide);
    bench.variants = apps::ListFlag(variants, "--variants", /*allow_empty=*/true);
    bench.presets = apps::ListFlag(presets, "--presets", /*allow_empty=*/false);
    train_bench.variants = bench.variants;
    train_bench.preset = preset;
    train_bench.threads = settings.threads;
    if (!bench.variants.empty() && bench_skills.size() + train_skills.size() > 1 &&
        (bench_skills.size() > 1 || train_skills.size() > 1)) {
      throw std::invalid_argument("--variants: name one skill, not all");
    }
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    if (tactics_rows) {
      attack.tasks = apps::ListFlag(tasks, "--tasks", /*allow_empty=*/false);
      attack.preset = preset;
      attack.nets_dir = bench.nets_dir;
      attack.test_set = bench.test_set;
      attack.episodes = bench.episodes;
      attack.threads = settings.threads;
      attack.allow_missing = bench.allow_missing;
      std::vector<std::string> notes;
      const std::vector<stormer::tactics::AttackBenchRow> attack_rows =
          stormer::tactics::RunAttackBenchmark(attack, &notes);
      for (const std::string& note : notes) std::fprintf(stderr, "benchmark: %s\n", note.c_str());
      if (json) {
        for (const auto& r : attack_rows) rows.push_back(stormer::tactics::AttackBenchRowJson(r));
      } else {
        std::printf(
            "benchmark --tactics: preset %s, %d held-out episodes per row (set %llu), noisy "
            "simulator; scored = goals; cycles = mean cycles to a goal; p McNemar: the policy "
            "against greedy on the same episodes; paper: Riedmiller et al. 2000\n%s",
            preset.c_str(), attack.episodes, static_cast<unsigned long long>(attack.test_set),
            stormer::tactics::AttackBenchTable(attack_rows).c_str());
      }
      std::fflush(stdout);
    }
    if (sim) {
      const stormer::sim::Params params = stormer::sim::LoadPreset(preset);
      if (!json) {
        std::printf("benchmark --sim: preset %s, %.2f s per measurement, batch of %d worlds\n",
                    preset.c_str(), settings.seconds, settings.batch_worlds);
        std::printf("%-16s %8s %14s %16s\n", "task", "threads", "cycles", "cycles/s");
      }
      for (const stormer::sim::SimBenchRow& r : stormer::sim::RunSimBenchmarks(params, settings)) {
        if (json) {
          nlohmann::ordered_json row = {{"task", r.task},
                                        {"threads", r.threads},
                                        {"cycles", r.cycles},
                                        {"seconds", r.seconds},
                                        {"cycles_per_s", r.cycles_per_s}};
          if (r.task == "sim-2v2-batch") row["fast_fraction"] = r.fast_fraction;
          rows.push_back(std::move(row));
        } else {
          std::printf("%-16s %8d %14.0f %16.4g", r.task.c_str(), r.threads, r.cycles,
                      r.cycles_per_s);
          if (r.task == "sim-2v2-batch") {
            std::printf("   (%.1f%% of world-cycles on the fast path)", 100.0 * r.fast_fraction);
          }
          std::printf("\n");
        }
      }
      // Full skill decisions from real world states, where lookahead spends the simulator's
      // model: one row per skill (the kick's speed classes summed), one core, the shipped nets.
      std::vector<skills::DecideRow> sim_decide;
      omp_set_num_threads(1);
      for (const char* name : {"kick", "intercept", "dribble"}) {
        std::vector<std::string> notes;
        skills::SkillBenchSettings one = bench;
        one.presets = {preset};
        const std::vector<skills::DecideRow> parts =
            skills::RunDecideBenchmark(*skills::FindSkill(name), one, decide_seconds, &notes);
        for (const std::string& note : notes) std::fprintf(stderr, "benchmark: %s\n", note.c_str());
        sim_decide.push_back(skills::SumDecideRows(std::string("decide-") + name, parts));
      }
      omp_set_num_threads(settings.threads > 0 ? settings.threads : omp_get_num_procs());
      if (json) {
        for (const skills::DecideRow& r : sim_decide) rows.push_back(skills::DecideRowJson(r));
      } else {
        std::printf("\n%s", skills::DecideTable(sim_decide).c_str());
      }
    }
    for (const skills::SkillDef* def : bench_skills) {
      const skills::SkillBenchReport report = skills::RunSkillBenchmark(*def, bench);
      for (const std::string& note : report.notes)
        std::fprintf(stderr, "benchmark: %s\n", note.c_str());
      if (json) {
        for (const skills::SkillBenchRow& r : report.rows) {
          rows.push_back(skills::SkillBenchRowJson(r));
        }
      } else {
        std::printf(
            "\nbenchmark --skill %s: %d held-out starts per row (set %llu), greedy policies, "
            "noisy simulator; p McNemar: learned vs baseline, paired\n%s",
            def->name.c_str(), bench.episodes, static_cast<unsigned long long>(bench.test_set),
            skills::SkillBenchTable(report.rows).c_str());
      }
      std::fflush(stdout);
    }
    if (!decide_skills.empty()) {
      std::vector<skills::DecideRow> decide_rows;
      omp_set_num_threads(1);  // decisions per second per core
      for (const skills::SkillDef* def : decide_skills) {
        std::vector<std::string> notes;
        for (skills::DecideRow& r :
             skills::RunDecideBenchmark(*def, bench, decide_seconds, &notes)) {
          decide_rows.push_back(std::move(r));
        }
        for (const std::string& note : notes) std::fprintf(stderr, "benchmark: %s\n", note.c_str());
      }
      omp_set_num_threads(settings.threads > 0 ? settings.threads : omp_get_num_procs());
      for (const skills::DecideRow& r : decide_rows) {
        if (json) rows.push_back(skills::DecideRowJson(r));
      }
      if (!json) {
        std::printf(
            "\nbenchmark --decide: learned skill decisions (Command) per second on one "
            "core, from held-out episodes (set %llu), preset %s\n%s",
            static_cast<unsigned long long>(bench.test_set), bench.presets.front().c_str(),
            skills::DecideTable(decide_rows).c_str());
      }
      std::fflush(stdout);
    }
    std::vector<skills::TrainBenchRow> all_train;
    for (const skills::SkillDef* def : train_skills) {
      if (!json) {
        std::printf(
            "\nbenchmark --train %s: preset %s, seed %llu, fresh nets until %.3f success on the "
            "held-out progress set (set 0), at most %d cycles\n",
            def->name.c_str(), preset.c_str(), static_cast<unsigned long long>(train_bench.seed),
            train_bench.target > 0.0 ? train_bench.target : def->train_target,
            train_bench.max_cycles);
      }
      const auto progress = [&](const std::string& task, const stormer::rl::CurvePoint& p) {
        std::fprintf(stderr, "  %s cycle %d: %lld updates, success %.3f, %.1f s\n", task.c_str(),
                     p.cycle, static_cast<long long>(p.updates), p.progress.rate, p.seconds);
      };
      const std::vector<skills::TrainBenchRow> train_rows =
          skills::RunTrainBenchmark(*def, train_bench, progress);
      for (const skills::TrainBenchRow& r : train_rows) {
        if (json) rows.push_back(skills::TrainBenchRowJson(r));
        all_train.push_back(r);
      }
      if (!json) std::printf("%s", skills::TrainBenchTable(train_rows).c_str());
      std::fflush(stdout);
    }
    if (train_skills.size() > 1) {
      // The whole cost of learning every move: each move's total (or its only row).
      skills::TrainBenchRow total;
      total.task = "train-all";
      total.preset = preset;
      total.reached = true;
      total.progress.rate = 1.0;
      for (const skills::SkillDef* def : train_skills) {
        const std::string prefix = "train-" + def->name;
        const skills::TrainBenchRow* last = nullptr;
        for (const skills::TrainBenchRow& r : all_train) {
          if (r.task.rfind(prefix, 0) == 0) last = &r;
        }
        if (last == nullptr) continue;
        total.threads = last->threads;
        total.reached = total.reached && last->reached;
        total.cycles += last->cycles;
        total.updates += last->updates;
        total.seconds += last->seconds;
        if (last->progress.rate < total.progress.rate) total.progress = last->progress;
      }
      if (json) {
        rows.push_back(skills::TrainBenchRowJson(total));
      } else {
        std::printf("\nevery move from fresh nets to its target, one after another:\n%s",
                    skills::TrainBenchTable({total}).c_str());
      }
    }
    int exit_code = 0;
    if (soak) {
      const stormer::sim::Params params = stormer::sim::LoadPreset(preset);
      if (!json) {
        std::printf(
            "\nbenchmark --soak: preset %s, seed %llu, %lld cycles of refereed 2v2 and 11v11 "
            "games, random legal and illegal commands, invariants checked every cycle\n",
            preset.c_str(), static_cast<unsigned long long>(soak_settings.seed),
            static_cast<long long>(soak_settings.cycles));
        std::fflush(stdout);
      }
      const stormer::sim::SoakResult r = stormer::sim::RunSoak(params, soak_settings);
      for (const std::string& v : r.first_violations) {
        std::fprintf(stderr, "benchmark: soak violation: %s\n", v.c_str());
      }
      if (json) {
        rows.push_back({{"task", "soak"},
                        {"preset", preset},
                        {"seed", soak_settings.seed},
                        {"cycles", r.cycles},
                        {"games", r.games},
                        {"violations", r.violations},
                        {"seconds", r.seconds},
                        {"cycles_per_s", r.cycles_per_s},
                        {"rss_start_kb", r.rss_start_kb},
                        {"rss_warm_kb", r.rss_warm_kb},
                        {"rss_end_kb", r.rss_end_kb},
                        {"rss_growth_kb", r.rss_growth_kb}});
      } else {
        std::printf("%-8s %14s %8s %10s %12s %12s %10s %16s\n", "task", "cycles", "games",
                    "seconds", "cycles/s", "violations", "RSS kB", "RSS growth kB");
        std::printf("%-8s %14lld %8lld %10.1f %12.4g %12lld %10lld %16lld\n", "soak",
                    static_cast<long long>(r.cycles), static_cast<long long>(r.games), r.seconds,
                    r.cycles_per_s, static_cast<long long>(r.violations),
                    static_cast<long long>(r.rss_end_kb), static_cast<long long>(r.rss_growth_kb));
        std::printf(
            "resident memory: %lld kB at the start, %lld kB after the first two games, %lld kB "
            "at the end\n"
            "coverage: %lld commands (%lld with illegal arguments, %lld for absent players), "
            "%lld kicks, %lld catches, %lld tackles, %lld moves, %lld goals, %lld balls out, "
            "%lld post hits, %lld mode changes, %lld games ended by a catch fault; farthest "
            "ball %.2f m beyond a pitch line, farthest player %.2f m beyond the margin\n",
            static_cast<long long>(r.rss_start_kb), static_cast<long long>(r.rss_warm_kb),
            static_cast<long long>(r.rss_end_kb), static_cast<long long>(r.commands),
            static_cast<long long>(r.garbage_commands), static_cast<long long>(r.absent_commands),
            static_cast<long long>(r.kicks), static_cast<long long>(r.catches),
            static_cast<long long>(r.tackles), static_cast<long long>(r.moves),
            static_cast<long long>(r.goals), static_cast<long long>(r.ball_out),
            static_cast<long long>(r.post_collisions), static_cast<long long>(r.mode_changes),
            static_cast<long long>(r.catch_fault_games), r.max_ball_beyond_pitch,
            r.max_player_beyond_margin);
      }
      std::fflush(stdout);
      if (r.violations > 0) exit_code = 1;
    }
    if (json) std::cout << rows.dump(1) << "\n";
    return exit_code;
  });
}
