// benchmark: prints measured figures.
// - `--sim` times the simulator (cycles per second for one player and the ball, a noisy 2v2
//   world on one thread, and a batch of 2v2 worlds on all cores); the default task.
// - `--skill kick` evaluates the shipped kick nets (data/nets/kick-<speed>-<preset>.net) and the
//   hand-coded baseline on the held-out benchmark starts (skills/kick/kick_bench.h), per speed
//   class and preset; `--classes 2.5,3.0 --presets v19` subsets.
// - `--train kick` times learning: per speed class, seconds from a fresh net to --target success
//   on the held-out progress set (skills/kick/kick_train_bench.h), under --preset.
// With --json it prints one JSON array of rows (sim rows first, then skill rows).
// Exit codes: 0 ok, 2 bad input (flags, preset, a missing or mismatched net file), 1 other.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "librl/binary_io.h"
#include "libsim/bench/sim_bench.h"
#include "libsim/params.h"
#include "skills/kick/kick_bench.h"
#include "skills/kick/kick_train_bench.h"
#include "skills/kick/kick_trainer.h"

namespace {

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

}  // namespace

int main(int argc, char** argv) {
  namespace skills = stormer::skills;
  CLI::App app{"stormer benchmark: simulator throughput and learned skills"};
  bool sim = false;
  bool json = false;
  std::string preset = "v19";
  std::string skill;
  std::string classes = "1.0,2.0,2.5,3.0";
  std::string presets = "v19,paper";
  std::string train;
  stormer::sim::SimBenchSettings settings;
  skills::KickBenchSettings kick;
  skills::KickTrainBenchSettings train_kick;
  app.add_flag("--sim", sim, "measure simulator cycles per second (default task)");
  app.add_option("--skill", skill, "evaluate a learned skill: kick")
      ->check(CLI::IsMember({"kick"}));
  app.add_option("--train", train, "time learning a skill from a fresh net: kick")
      ->check(CLI::IsMember({"kick"}));
  app.add_flag("--json", json, "print one JSON array of result rows");
  app.add_option("--preset", preset, "--sim, --train: parameter preset name or conf file")
      ->capture_default_str();
  app.add_option("--seconds", settings.seconds, "--sim: wall time per measurement (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--threads", settings.threads, "OpenMP threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--batch-worlds", settings.batch_worlds, "--sim: worlds in the batch measurement")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--classes", classes,
                 "--skill/--train kick: speed classes (1.0,2.0,2.5,3.0 or 0..3)")
      ->capture_default_str();
  app.add_option("--target", train_kick.target, "--train kick: progress-set success to reach")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  app.add_option("--max-cycles", train_kick.max_cycles, "--train kick: learning cycles at most")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--seed", train_kick.seed, "--train kick: training seed")->capture_default_str();
  app.add_option("--presets", presets, "--skill kick: presets (names or conf files)")
      ->capture_default_str();
  app.add_option("--episodes", kick.episodes, "--skill kick: held-out starts per class")
      ->capture_default_str();
  app.add_option("--nets-dir", kick.nets_dir, "--skill kick: net directory (default data/nets)");
  app.add_flag("--allow-missing", kick.allow_missing,
               "--skill kick: skip the learned row of a missing net instead of failing");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  if (!sim && skill.empty() && train.empty()) sim = true;  // the default task
  if (settings.threads > 0) omp_set_num_threads(settings.threads);

  if (!skill.empty() || !train.empty()) {
    kick.classes.clear();
    for (const std::string& c : SplitList(classes)) {
      const std::optional<int> index = skills::ParseKickSpeedClass(c);
      if (!index) {
        std::fprintf(stderr,
                     "benchmark: --classes: '%s' is not a speed class (1.0, 2.0, 2.5, 3.0 or "
                     "0..3)\n",
                     c.c_str());
        return 2;
      }
      kick.classes.push_back(*index);
    }
    kick.presets = SplitList(presets);
    train_kick.classes = kick.classes;
    train_kick.preset = preset;
    train_kick.threads = settings.threads;
  }

  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  try {
    if (sim) {
      const stormer::sim::Params params = stormer::sim::LoadPreset(preset);
      if (!json) {
        std::printf("benchmark --sim: preset %s, %.2f s per measurement, batch of %d worlds\n",
                    preset.c_str(), settings.seconds, settings.batch_worlds);
        std::printf("%-16s %8s %14s %16s\n", "task", "threads", "cycles", "cycles/s");
      }
      for (const stormer::sim::SimBenchRow& r : stormer::sim::RunSimBenchmarks(params, settings)) {
        if (json) {
          rows.push_back({{"task", r.task},
                          {"threads", r.threads},
                          {"cycles", r.cycles},
                          {"seconds", r.seconds},
                          {"cycles_per_s", r.cycles_per_s}});
        } else {
          std::printf("%-16s %8d %14.0f %16.4g\n", r.task.c_str(), r.threads, r.cycles,
                      r.cycles_per_s);
        }
      }
      if (!json && !skill.empty()) std::printf("\n");
    }
    if (!skill.empty()) {
      const skills::KickBenchReport report = skills::RunKickBenchmark(kick);
      for (const std::string& note : report.notes)
        std::fprintf(stderr, "benchmark: %s\n", note.c_str());
      if (json) {
        for (const skills::KickBenchRow& r : report.rows) {
          rows.push_back(skills::KickBenchRowJson(r));
        }
      } else {
        std::printf(
            "benchmark --skill kick: %d held-out starts per class (set 1), greedy "
            "policies, noisy simulator\n%s",
            kick.episodes, skills::KickBenchTable(report.rows).c_str());
      }
    }
    if (!train.empty()) {
      if (!json && (sim || !skill.empty())) std::printf("\n");
      if (!json) {
        std::printf(
            "benchmark --train kick: preset %s, seed %llu, fresh nets until %.3f success on the "
            "held-out progress set (set 0), at most %d cycles\n",
            preset.c_str(), static_cast<unsigned long long>(train_kick.seed), train_kick.target,
            train_kick.max_cycles);
      }
      const auto progress = [&](const std::string& task, const skills::KickCurvePoint& p) {
        std::fprintf(stderr, "  %s cycle %d: %lld updates, success %.3f, %.1f s\n", task.c_str(),
                     p.cycle, static_cast<long long>(p.updates), p.success_rate, p.seconds);
      };
      const std::vector<skills::KickTrainBenchRow> train_rows =
          skills::RunKickTrainBenchmark(train_kick, progress);
      for (const skills::KickTrainBenchRow& r : train_rows) {
        if (json) rows.push_back(skills::KickTrainBenchRowJson(r));
      }
      if (!json) std::printf("%s", skills::KickTrainBenchTable(train_rows).c_str());
    }
  } catch (const std::runtime_error& e) {
    // Bad input: a preset conf (sim::ParamsError), a net file (rl::FileError), a net that does
    // not fit (skills::KickBenchError). The message names the file.
    std::fprintf(stderr, "benchmark: %s\n", e.what());
    return 2;
  }
  if (json) std::cout << rows.dump(1) << "\n";
  return 0;
}
