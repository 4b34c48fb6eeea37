// Result rows of the simulator benchmarks (sim_rows.h).
#include "libsim/bench/sim_rows.h"

#include <cstdio>

namespace stormer::sim {

report::Row ResultRow(const SimBenchRow& r) {
  report::Row row;
  row.Text("task", r.task, {"task", 16})
      .Int("threads", r.threads, {"threads", 8})
      .Real("cycles", r.cycles, "%.0f", {"cycles", 14})
      .Real("seconds", r.seconds, "%g")
      .Real("cycles_per_s", r.cycles_per_s, "%.4g", {"cycles/s", 16});
  if (r.task == "sim-2v2-batch") {
    row.Real("fast_fraction", r.fast_fraction, "%g");
    row.Note("   (" + report::Format("%.1f", 100.0 * r.fast_fraction) +
             "% of world-cycles on the fast path)");
  }
  return row;
}

report::Row SoakRow(const SoakResult& r, const std::string& preset, uint64_t seed) {
  report::Row row;
  row.Text("task", "soak", {"task", 8, -1, true, 0})
      .Text("preset", preset)
      .Int("seed", static_cast<int64_t>(seed))
      .Int("cycles", r.cycles, {"cycles", 14, -1, false, 1})
      .Int("games", r.games, {"games", 8, -1, false, 2})
      .Int("violations", r.violations, {"violations", 12, -1, false, 5})
      .Real("seconds", r.seconds, "%.1f", {"seconds", 10, -1, false, 3})
      .Real("cycles_per_s", r.cycles_per_s, "%.4g", {"cycles/s", 12, -1, false, 4})
      .Int("rss_start_kb", r.rss_start_kb)
      .Int("rss_warm_kb", r.rss_warm_kb)
      .Int("rss_end_kb", r.rss_end_kb, {"RSS kB", 10, -1, false, 6})
      .Int("rss_growth_kb", r.rss_growth_kb, {"RSS growth kB", 16, -1, false, 7});
  return row;
}

std::string SoakCoverageText(const SoakResult& r) {
  char buf[1024];
  std::snprintf(
      buf, sizeof buf,
      "resident memory: %lld kB at the start, %lld kB after the first two games, %lld kB at the "
      "end\n"
      "coverage: %lld commands (%lld with illegal arguments, %lld for absent players), %lld "
      "kicks, %lld catches, %lld tackles, %lld moves, %lld goals, %lld balls out, %lld post hits, "
      "%lld mode changes, %lld games ended by a catch fault; farthest ball %.2f m beyond a pitch "
      "line, farthest player %.2f m beyond the margin\n",
      static_cast<long long>(r.rss_start_kb), static_cast<long long>(r.rss_warm_kb),
      static_cast<long long>(r.rss_end_kb), static_cast<long long>(r.commands),
      static_cast<long long>(r.garbage_commands), static_cast<long long>(r.absent_commands),
      static_cast<long long>(r.kicks), static_cast<long long>(r.catches),
      static_cast<long long>(r.tackles), static_cast<long long>(r.moves),
      static_cast<long long>(r.goals), static_cast<long long>(r.ball_out),
      static_cast<long long>(r.post_collisions), static_cast<long long>(r.mode_changes),
      static_cast<long long>(r.catch_fault_games), r.max_ball_beyond_pitch,
      r.max_player_beyond_margin);
  return buf;
}

}  // namespace stormer::sim
