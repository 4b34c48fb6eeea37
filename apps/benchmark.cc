// benchmark: prints measured figures. `--sim` times the simulator (cycles per second for one
// player and the ball, a noisy 2v2 world on one thread, and a batch of 2v2 worlds on all
// cores). With --json it prints one JSON array of rows, one per measurement.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "libsim/bench/sim_bench.h"
#include "libsim/params.h"

int main(int argc, char** argv) {
  CLI::App app{"stormer benchmark: simulator throughput (and, as they come, learned skills)"};
  bool sim = false;
  bool json = false;
  std::string preset = "v19";
  stormer::sim::SimBenchSettings settings;
  app.add_flag("--sim", sim, "measure simulator cycles per second");
  app.add_flag("--json", json, "print one JSON array of result rows");
  app.add_option("--preset", preset, "parameter preset name or conf file")->capture_default_str();
  app.add_option("--seconds", settings.seconds, "wall time per measurement (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--threads", settings.threads, "OpenMP threads for the batch (0 = all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--batch-worlds", settings.batch_worlds, "worlds in the batch measurement")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (!sim) sim = true;  // the simulator benchmark is the default task

  stormer::sim::Params params;
  try {
    params = stormer::sim::LoadPreset(preset);
  } catch (const stormer::sim::ParamsError& e) {
    std::fprintf(stderr, "benchmark: %s\n", e.what());
    return 2;
  }
  nlohmann::json rows = nlohmann::json::array();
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
      std::printf("%-16s %8d %14.0f %16.4g\n", r.task.c_str(), r.threads, r.cycles, r.cycles_per_s);
    }
  }
  if (json) std::cout << rows.dump(1) << "\n";
  return 0;
}
