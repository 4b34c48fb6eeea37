// The result rows (libreport) of the simulator's benchmarks: the throughput rows of `benchmark
// --sim` and the soak run's row of `benchmark --soak`, with the soak's coverage as text.
#pragma once

#include <cstdint>
#include <string>

#include "libreport/result_row.h"
#include "libsim/bench/sim_bench.h"
#include "libsim/soak.h"

namespace stormer::sim {

/// {"task", "threads", "cycles", "seconds", "cycles_per_s"} (+ "fast_fraction" for
/// sim-2v2-batch, also noted after its table line).
report::Row ResultRow(const SimBenchRow& row);

/// {"task": "soak", "preset", "seed", "cycles", "games", "violations", "seconds",
/// "cycles_per_s", "rss_start_kb", "rss_warm_kb", "rss_end_kb", "rss_growth_kb"}.
report::Row SoakRow(const SoakResult& result, const std::string& preset, uint64_t seed);

/// The resident memory and coverage lines printed under the soak's table.
std::string SoakCoverageText(const SoakResult& result);

}  // namespace stormer::sim
