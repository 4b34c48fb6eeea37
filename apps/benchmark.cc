// benchmark: prints measured figures.
// - With no task flag, or `--tactics`: the main job (tactics/attack_bench.h): for each task of
//   --tasks (default 2v1,2v2; any of the task table), the baselines (greedy, script, rules), PPQ
//   and the learned policies (shipped nets) on the same held-out episodes (--test-set, default 1):
//   scoring rate, n, Wilson 95 % interval, mean cycles, McNemar p against greedy, the paper's
//   figures; then the same rows against the robustness defenders (--defenders); a few episodes
//   per policy as .rcg logs (only with --rcg-dir).
// - `--sim` times the simulator (cycles per second for one player and the ball, a noisy 2v2
//   world on one thread, and a batch of 2v2 worlds on all cores) and the learned kick,
//   intercept and dribble decisions per second on one core (rows decide-kick, ...).
// - `--skill NAME|all` evaluates a move's shipped nets (data/nets/<task>-<preset>.net) against
//   its hand-coded baseline on held-out starts (--test-set, default 1), per variant and preset
//   (skills/common/skill_bench.h); `--variants 2.5,3.0 --presets v19` subsets.
// - `--train NAME|all` times learning: per variant, seconds from a fresh net to the move's target
//   rate (or --target) on the held-out progress set, under --preset.
// - `--skill NAME|all` or `--tactics` with `--server PATH|auto` plays the same rows on the real
//   rcssserver too (it starts its own on free loopback ports, one per attack task; auto:
//   $RCSS_SERVER or build/rcssserver, built by scripts/rcssserver.sh; the attack with one client
//   per player): each row in libsim and on the server side by side (column engine),
//   with episodes per second; `--noise off` runs the server without noise and counts the
//   episodes that end as libsim's noise-free run (column agree; the attack's as its clients
//   see it, deciding on the numbers the server prints, column exact beside it). Ctrl-C stops after
//   the current episode and prints the rows so far (exit 130).
// - `--decide NAME|all` times the learned skills' decisions per second on one core.
// - `--soak` plays long refereed 2v2 and 11v11 games under random legal and illegal commands
//   for --cycles cycles, checking the simulator's invariants every cycle (libsim/soak.h); prints
//   cycles, cycles per second, violations (the first few described on stderr) and resident
//   memory growth; exit 1 if any invariant was violated.
// With --json it prints one JSON array of rows (tactics rows first, then sim, skill and training
// rows).
// Exit codes: 0 ok, 2 bad input (flags, preset, a missing or mismatched net file), 1 other.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "libreport/result_row.h"
#include "libsim/bench/sim_bench.h"
#include "libsim/bench/sim_rows.h"
#include "libsim/params.h"
#include "libsim/soak.h"
#include "rcss/server.h"
#include "rcss/transfer/attack_transfer.h"
#include "rcss/transfer/skill_transfer.h"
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

// What one runner reports: a heading, its rows, lines after the table, notes for stderr. The
// rows print as one table, or as several (`tables`: the row counts of each, in order).
struct Section {
  std::string heading;
  std::vector<stormer::report::Row> rows;
  std::vector<size_t> tables;  // empty: one table
  std::string footer;
  std::vector<std::string> notes;
  int exit_code = 0;
  bool heading_printed = false;  // printed before the (long) run, with its blank line
};

Section TacticsSection(const stormer::tactics::AttackBenchSettings& attack) {
  Section s;
  for (const stormer::tactics::AttackBenchRow& r :
       stormer::tactics::RunAttackBenchmark(attack, &s.notes)) {
    s.rows.push_back(stormer::tactics::ResultRow(r));
  }
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "benchmark --tactics: preset %s, %d held-out episodes per row (set %llu), noisy "
      "simulator; scored = goals; cycles = mean cycles to a goal; p McNemar: the policy "
      "against greedy on the same episodes; p vs best: a learner against the best "
      "baseline (greedy, script, rules, ppq) of its block; defenders: chase (the task's), "
      "guard and mark (robustness: never trained against); paper: Riedmiller et al. "
      "2000\n",
      attack.preset.c_str(), attack.episodes, static_cast<unsigned long long>(attack.test_set));
  s.heading = buf;
  return s;
}

Section SimSection(const std::string& preset, const stormer::sim::SimBenchSettings& settings,
                   const stormer::skills::SkillBenchSettings& bench, double decide_seconds) {
  namespace skills = stormer::skills;
  Section s;
  const stormer::sim::Params params = stormer::sim::LoadPreset(preset);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "benchmark --sim: preset %s, %.2f s per measurement, batch of %d worlds\n",
                preset.c_str(), settings.seconds, settings.batch_worlds);
  s.heading = buf;
  for (const stormer::sim::SimBenchRow& r : stormer::sim::RunSimBenchmarks(params, settings)) {
    s.rows.push_back(stormer::sim::ResultRow(r));
  }
  // Full skill decisions from real world states, where lookahead spends the simulator's model:
  // one row per skill (the kick's speed classes summed), one core, the shipped nets.
  std::vector<stormer::report::Row> decide;
  omp_set_num_threads(1);
  for (const char* name : {"kick", "intercept", "dribble"}) {
    skills::SkillBenchSettings one = bench;
    one.presets = {preset};
    const std::vector<skills::DecideRow> parts =
        skills::RunDecideBenchmark(*skills::FindSkill(name), one, decide_seconds, &s.notes);
    decide.push_back(
        skills::ResultRow(skills::SumDecideRows(std::string("decide-") + name, parts)));
  }
  omp_set_num_threads(settings.threads > 0 ? settings.threads : omp_get_num_procs());
  // The decisions are a table of their own under the throughput table (and follow it in JSON).
  s.tables = {s.rows.size(), decide.size()};
  for (stormer::report::Row& r : decide) s.rows.push_back(std::move(r));
  return s;
}

Section SkillSection(const stormer::skills::SkillDef& def,
                     const stormer::skills::SkillBenchSettings& bench) {
  namespace skills = stormer::skills;
  Section s;
  const skills::SkillBenchReport report = skills::RunSkillBenchmark(def, bench);
  s.notes = report.notes;
  for (const skills::SkillBenchRow& r : report.rows) s.rows.push_back(skills::ResultRow(r));
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "benchmark --skill %s: %d held-out starts per row (set %llu), greedy policies, "
                "noisy simulator; p McNemar: learned vs baseline, paired\n",
                def.name.c_str(), bench.episodes, static_cast<unsigned long long>(bench.test_set));
  s.heading = buf;
  return s;
}

// Progress of server rows on stderr: a line every 5 s and at each row's end.
std::function<void(const std::string&, int, int)> ServerProgress() {
  using Clock = std::chrono::steady_clock;
  auto last = std::make_shared<Clock::time_point>(Clock::now());
  return [last](const std::string& row, int done, int total) {
    const Clock::time_point now = Clock::now();
    if (done == total || now - *last > std::chrono::seconds(5)) {
      std::fprintf(stderr, "benchmark: %s on rcssserver: %d / %d episodes\n", row.c_str(), done,
                   total);
      *last = now;
    }
  };
}

// The server side of a --server run (`auto`: FindServer's default); Ctrl-C stops it after the
// current episode.
stormer::rcss::ServerBenchSettings ServerSettings(const std::string& server, bool noise) {
  stormer::rcss::ServerBenchSettings on;
  on.binary = stormer::rcss::FindServer(server == "auto" ? "" : server);
  on.noise = noise;
  on.stop = &stormer::apps::StopFlag();
  on.progress = ServerProgress();
  stormer::apps::InstallStopOnSigint(
      "benchmark: stopping after this episode (Ctrl-C again quits at once)\n");
  return on;
}

// The attack rows in libsim and on the real server (rcss/transfer/attack_transfer.h).
Section ServerTacticsSection(const stormer::tactics::AttackBenchSettings& attack,
                             const std::string& server, bool noise, bool* stopped) {
  const stormer::rcss::ServerBenchSettings on = ServerSettings(server, noise);
  Section s;
  const stormer::rcss::ServerAttackBenchReport report =
      stormer::rcss::RunAttackBenchmarkOnServer(attack, on, &s.notes);
  *stopped = report.stopped;
  for (const stormer::tactics::AttackBenchRow& r : report.rows) {
    s.rows.push_back(stormer::tactics::ResultRow(r));
  }
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "benchmark --tactics --server: preset %s, %d held-out episodes per row (set %llu), "
                "the server's physics (noise %s, its referee on) in libsim and on rcssserver %s "
                "(one client per player); agree: episodes ending on the server as in libsim "
                "as the clients see it (its policies deciding on the fullstate's 6-digit "
                "numbers), exact: as in the libsim row (same outcome, same cycles); p values "
                "against greedy and the baselines on the same engine; episodes/s: wall time of "
                "the row (libsim on %d threads)%s\n",
                attack.preset.c_str(), attack.episodes,
                static_cast<unsigned long long>(attack.test_set), noise ? "on" : "off",
                on.binary.c_str(), omp_get_max_threads(),
                report.stopped ? "; interrupted: the last rows hold the episodes played" : "");
  s.heading = buf;
  return s;
}

// The skill rows in libsim and on the real server (rcss/transfer/skill_transfer.h), one section
// per skill; progress on stderr.
std::vector<Section> ServerSkillSections(const std::vector<const stormer::skills::SkillDef*>& defs,
                                         const stormer::skills::SkillBenchSettings& bench,
                                         const std::string& server, bool noise, bool* stopped) {
  namespace skills = stormer::skills;
  const stormer::rcss::ServerBenchSettings on = ServerSettings(server, noise);
  const stormer::rcss::ServerSkillBenchReport report =
      stormer::rcss::RunSkillBenchmarkOnServer(defs, bench, on);
  *stopped = report.stopped;
  std::vector<Section> sections;
  for (size_t i = 0; i < report.skills.size(); ++i) {
    Section s;
    s.notes = report.skills[i].notes;
    for (const skills::SkillBenchRow& r : report.skills[i].rows) {
      s.rows.push_back(skills::ResultRow(r));
    }
    char buf[768];
    std::snprintf(
        buf, sizeof buf,
        "benchmark --skill %s --server: %d held-out starts per row (set %llu), greedy "
        "policies, the server's physics (noise %s) on rcssserver %s and in libsim as a "
        "client sees it (the kick's departure velocity from the observed ball); agree: "
        "episodes ending on the server as in libsim (same outcome, same cycles); episodes/s: "
        "wall time of the row (both one episode at a time)%s\n",
        defs[i]->name.c_str(), bench.episodes, static_cast<unsigned long long>(bench.test_set),
        noise ? "on" : "off", on.binary.c_str(),
        report.stopped && i + 1 == report.skills.size()
            ? "; interrupted: rows hold the episodes played"
            : "");
    s.heading = buf;
    sections.push_back(std::move(s));
  }
  return sections;
}

Section DecideSection(const std::vector<const stormer::skills::SkillDef*>& defs,
                      const stormer::skills::SkillBenchSettings& bench, double decide_seconds) {
  namespace skills = stormer::skills;
  Section s;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);  // decisions per second per core
  for (const skills::SkillDef* def : defs) {
    for (const skills::DecideRow& r :
         skills::RunDecideBenchmark(*def, bench, decide_seconds, &s.notes)) {
      s.rows.push_back(skills::ResultRow(r));
    }
  }
  omp_set_num_threads(threads);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "benchmark --decide: learned skill decisions (Command) per second on one core, "
                "from held-out episodes (set %llu), preset %s\n",
                static_cast<unsigned long long>(bench.test_set), bench.presets.front().c_str());
  s.heading = buf;
  return s;
}

Section TrainSection(const stormer::skills::SkillDef& def,
                     const stormer::skills::TrainBenchSettings& train, const std::string& preset,
                     bool json, std::vector<stormer::skills::TrainBenchRow>* all) {
  namespace skills = stormer::skills;
  Section s;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "benchmark --train %s: preset %s, seed %llu, fresh nets until %.3f success on the "
                "held-out progress set (set 0), at most %d cycles\n",
                def.name.c_str(), preset.c_str(), static_cast<unsigned long long>(train.seed),
                train.target > 0.0 ? train.target : def.train_target, train.max_cycles);
  s.heading = buf;
  // The heading goes out before the (long) training, the progress lines on stderr.
  if (!json) {
    std::printf("\n%s", s.heading.c_str());
    std::fflush(stdout);
    s.heading.clear();
    s.heading_printed = true;
  }
  const auto progress = [](const std::string& task, const stormer::rl::CurvePoint& p) {
    std::fprintf(stderr, "  %s cycle %d: %lld updates, success %.3f, %.1f s\n", task.c_str(),
                 p.cycle, static_cast<long long>(p.updates), p.progress.rate, p.seconds);
  };
  for (const skills::TrainBenchRow& r : skills::RunTrainBenchmark(def, train, progress)) {
    s.rows.push_back(skills::ResultRow(r));
    all->push_back(r);
  }
  return s;
}

Section SoakSection(const std::string& preset, const stormer::sim::SoakSettings& soak, bool json) {
  Section s;
  const stormer::sim::Params params = stormer::sim::LoadPreset(preset);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "benchmark --soak: preset %s, seed %llu, %lld cycles of refereed 2v2 and 11v11 "
                "games, random legal and illegal commands, invariants checked every cycle\n",
                preset.c_str(), static_cast<unsigned long long>(soak.seed),
                static_cast<long long>(soak.cycles));
  if (!json) {
    std::printf("\n%s", buf);
    std::fflush(stdout);
    s.heading_printed = true;
  }
  const stormer::sim::SoakResult r = stormer::sim::RunSoak(params, soak);
  for (const std::string& v : r.first_violations) s.notes.push_back("soak violation: " + v);
  s.rows.push_back(stormer::sim::SoakRow(r, preset, soak.seed));
  s.footer = stormer::sim::SoakCoverageText(r);
  if (r.violations > 0) s.exit_code = 1;
  return s;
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
  std::string defenders = "chase,guard,mark";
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
  app.add_option("--defenders", defenders,
                 "--tactics: defender styles, one block of rows each: chase (the task's), guard "
                 "(the goal mouth), mark (the attacker without the ball)")
      ->capture_default_str();
  app.add_option("--planner", attack.planner_rollouts,
                 "--tactics: add the rollout planner's reference row with this many rollouts per "
                 "move (slow: it simulates every move at each decision; 0 = none)")
      ->capture_default_str();
  app.add_option("--html", attack.html,
                 "--tactics: with --rcg-dir, a replay page beside each log and an index.html "
                 "(1) or none (0)")
      ->capture_default_str();
  app.add_option("--rcg-first", attack.rcg_first,
                 "--tactics: the first logged episode (its index in the held-out set)")
      ->check(CLI::Range(0, 10000000))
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
  std::string server;
  std::string noise = "on";
  app.add_option("--server", server,
                 "--skill: also play every row on the real rcssserver at PATH (auto: "
                 "$RCSS_SERVER or build/rcssserver from scripts/rcssserver.sh)");
  app.add_option("--noise", noise,
                 "--server: on, or off (a noise-free server; each episode checked against "
                 "libsim's)")
      ->check(CLI::IsMember({"on", "off"}))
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
    if (!server.empty() && (sim || soak || !train_skills.empty() || !decide_skills.empty())) {
      throw std::invalid_argument("--server: with --skill or --tactics only");
    }
    if (server.empty() && noise != "on") throw std::invalid_argument("--noise: only with --server");
    if (!server.empty() && app.count("--presets") == 0) bench.presets = {"v19"};
    if (tactics_rows) {
      attack.tasks = apps::ListFlag(tasks, "--tasks", /*allow_empty=*/false);
      attack.defenders = apps::ListFlag(defenders, "--defenders", /*allow_empty=*/false);
      attack.preset = preset;
      attack.nets_dir = bench.nets_dir;
      attack.test_set = bench.test_set;
      attack.episodes = bench.episodes;
      attack.threads = settings.threads;
      attack.allow_missing = bench.allow_missing;
    }
    // Each runner's section is printed as soon as it is done (or kept for the JSON array).
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    int exit_code = 0;
    bool first = true;
    const auto emit = [&](const Section& section) {
      for (const std::string& note : section.notes) {
        std::fprintf(stderr, "benchmark: %s\n", note.c_str());
      }
      if (json) {
        stormer::report::AppendJson(section.rows, &rows);
      } else {
        std::string tables;
        size_t from = 0;
        for (size_t count :
             section.tables.empty() ? std::vector<size_t>{section.rows.size()} : section.tables) {
          const std::vector<stormer::report::Row> part(
              section.rows.begin() + static_cast<std::ptrdiff_t>(from),
              section.rows.begin() + static_cast<std::ptrdiff_t>(from + count));
          tables += (from ? "\n" : "") + stormer::report::Table(part);
          from += count;
        }
        std::printf("%s%s%s%s", first || section.heading_printed ? "" : "\n",
                    section.heading.c_str(), tables.c_str(), section.footer.c_str());
        first = false;
      }
      std::fflush(stdout);
      if (section.exit_code != 0) exit_code = section.exit_code;
    };
    if (tactics_rows && !server.empty()) {
      bool stopped = false;
      emit(ServerTacticsSection(attack, server, noise == "on", &stopped));
      if (stopped) exit_code = 130;
    } else if (tactics_rows) {
      emit(TacticsSection(attack));
    }
    if (sim) emit(SimSection(preset, settings, bench, decide_seconds));
    if (!server.empty()) {
      bool stopped = false;
      for (const Section& section :
           ServerSkillSections(bench_skills, bench, server, noise == "on", &stopped)) {
        emit(section);
      }
      if (stopped) exit_code = 130;
    } else {
      for (const skills::SkillDef* def : bench_skills) emit(SkillSection(*def, bench));
    }
    if (!decide_skills.empty()) emit(DecideSection(decide_skills, bench, decide_seconds));
    std::vector<skills::TrainBenchRow> all_train;
    for (const skills::SkillDef* def : train_skills) {
      emit(TrainSection(*def, train_bench, preset, json, &all_train));
    }
    if (train_skills.size() > 1) {
      Section total;
      total.heading = "every move from fresh nets to its target, one after another:\n";
      total.rows.push_back(skills::ResultRow(skills::TrainTotal(all_train, train_skills, preset)));
      emit(total);
    }
    if (soak) emit(SoakSection(preset, soak_settings, json));
    if (json) std::cout << rows.dump(1) << "\n";
    return exit_code;
  });
}
