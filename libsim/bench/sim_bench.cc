// Simulator throughput measurements; see sim_bench.h.
#include "libsim/bench/sim_bench.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <span>
#include <vector>

#include "libsim/batch_step.h"
#include "libsim/scenario.h"
#include "libsim/step.h"

namespace stormer::sim {
namespace {

constexpr int kTableSize = 64;
constexpr int kMaxBatchChunk = 32;  // worlds per WorldBatch in sim-2v2-batch, at most

using Clock = std::chrono::steady_clock;

// A table of per-cycle command sets for n players, mixed like play: half forward dashes, some
// omni-directional dashes, turns and kicks (which fail unless the ball is kickable).
std::vector<Command> CommandTable(int n, uint64_t seed) {
  Rng rng(seed, 99);
  std::vector<Command> table(kTableSize * n);
  for (Command& c : table) {
    const double u = rng.Uniform01();
    if (u < 0.5) {
      c = Command::Dash(rng.Uniform(30, 100));
    } else if (u < 0.6) {
      c = Command::Dash(rng.Uniform(30, 100), rng.Uniform(-180, 180));
    } else if (u < 0.8) {
      c = Command::Turn(rng.Uniform(-90, 90));
    } else {
      c = Command::Kick(rng.Uniform(20, 100), rng.Uniform(-180, 180));
    }
  }
  return table;
}

// Steps one world `cycles` times; restarts it every 128 cycles (keeping the RNG) so that it stays
// in play and its players never run out of stamina.
void RunWorld(const Params& p, const StepOptions& opt, const WorldState& start,
              const std::vector<Command>& table, long long cycles, WorldState* s) {
  *s = start;
  const int n = s->num_players;
  for (long long t = 0; t < cycles; ++t) {
    if ((t & 127) == 127) {
      const Rng rng = s->rng;
      *s = start;
      s->rng = rng;
    }
    const std::span<const Command> c(&table[(t % kTableSize) * n], n);
    Step(p, s, c, opt);
  }
}

SimBenchRow Measure(const Params& p, const SimBenchSettings& set, const std::string& task,
                    const WorldState& start) {
  const StepOptions opt{.noise = set.noise, .referee = false};
  const std::vector<Command> table = CommandTable(start.num_players, 1);
  WorldState s;
  long long cycles = 1 << 14;
  SimBenchRow row{.task = task, .threads = 1};
  for (;;) {
    const auto t0 = Clock::now();
    RunWorld(p, opt, start, table, cycles, &s);
    const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
    if (secs >= set.seconds || cycles > (1LL << 40)) {
      row.cycles = static_cast<double>(cycles);
      row.seconds = secs;
      break;
    }
    cycles *= 2;
  }
  row.cycles_per_s = row.cycles / row.seconds;
  row.checksum = StateHash(s);
  return row;
}

// Steps worlds starts[0..n) like RunWorld does each of them (same commands, same restarts), as
// one WorldBatch. Returns the world-cycles that took the fast path.
long long RunBatch(const Params& p, const StepOptions& opt, const WorldState* starts, int n,
                   const std::vector<Command>& table, long long cycles, WorldState* ends) {
  const int np = starts[0].num_players;
  WorldBatch batch(n, np);
  for (int w = 0; w < n; ++w) batch.Load(w, starts[w]);
  // Every world acts with the same table row in a cycle: the rows, repeated for each world.
  std::vector<Command> rows(static_cast<size_t>(kTableSize) * n * np);
  for (int r = 0; r < kTableSize; ++r) {
    for (int w = 0; w < n; ++w) {
      for (int k = 0; k < np; ++k) rows[(r * n + w) * np + k] = table[r * np + k];
    }
  }
  long long fast = 0;
  WorldState restart;
  for (long long t = 0; t < cycles; ++t) {
    if ((t & 127) == 127) {
      for (int w = 0; w < n; ++w) {
        restart = starts[w];
        restart.rng = batch.rng(w);
        batch.Load(w, restart);
      }
    }
    const std::span<const Command> c(rows.data() + (t % kTableSize) * n * np,
                                     static_cast<size_t>(n) * np);
    fast += StepBatch(p, &batch, c, opt).fast;
  }
  for (int w = 0; w < n; ++w) batch.Store(w, &ends[w]);
  return fast;
}

// The batch measurements' worlds: independent 2v2 worlds, seeds 1000 + w.
std::vector<WorldState> BatchWorlds(const Params& p, int worlds) {
  std::vector<WorldState> starts(worlds);
  for (int w = 0; w < worlds; ++w) starts[w] = Make2v2World(p, 1000 + w);
  return starts;
}

// One run of the batch workload: every world `per_world` cycles, on `threads` OpenMP threads,
// by StepBatch over chunks of worlds or by Step world by world.
Sim2v2BatchRun RunBatchWorkload(const Params& p, const StepOptions& opt,
                                const std::vector<WorldState>& starts,
                                const std::vector<Command>& table, long long per_world, int threads,
                                bool batched) {
  const int worlds = static_cast<int>(starts.size());
  std::vector<WorldState> ends(worlds);
  long long fast = 0;
  if (batched) {
    // Chunks of up to 32 worlds (larger batches amortise the per-slot loops, and 32 worlds keep
    // a batch's arrays in the first-level cache), a multiple of 8 (the widest vector) and at
    // least one per thread. Per-world results do not depend on the chunking.
    const int per_thread = (worlds + threads - 1) / threads;
    const int chunk = std::max(1, std::min(kMaxBatchChunk, (per_thread + 7) / 8 * 8));
    const int chunks = (worlds + chunk - 1) / chunk;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : fast)
    for (int c = 0; c < chunks; ++c) {
      const int first = c * chunk;
      const int n = std::min(chunk, worlds - first);
      fast += RunBatch(p, opt, &starts[first], n, table, per_world, &ends[first]);
    }
  } else {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int w = 0; w < worlds; ++w) RunWorld(p, opt, starts[w], table, per_world, &ends[w]);
  }
  Sim2v2BatchRun run;
  uint64_t h = 0;
  for (const WorldState& e : ends) h = h * 31 + StateHash(e);
  run.checksum = h;
  run.cycles = static_cast<double>(per_world) * worlds;
  run.fast_fraction = batched && run.cycles > 0 ? static_cast<double>(fast) / run.cycles : 0.0;
  return run;
}

int Threads(const SimBenchSettings& set) {
  return set.threads > 0 ? set.threads : omp_get_num_procs();
}

SimBenchRow MeasureBatch(const Params& p, const SimBenchSettings& set, bool batched) {
  const StepOptions opt{.noise = set.noise, .referee = false};
  const int threads = Threads(set);
  const std::vector<WorldState> starts = BatchWorlds(p, set.batch_worlds);
  const std::vector<Command> table = CommandTable(4, 2);
  long long per_world = 1 << 12;
  SimBenchRow row{.task = batched ? "sim-2v2-batch" : "sim-2v2-loop", .threads = threads};
  for (;;) {
    const auto t0 = Clock::now();
    const Sim2v2BatchRun run = RunBatchWorkload(p, opt, starts, table, per_world, threads, batched);
    const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
    if (secs >= set.seconds || per_world > (1LL << 36)) {
      row.cycles = run.cycles;
      row.seconds = secs;
      row.checksum = run.checksum;
      row.fast_fraction = run.fast_fraction;
      break;
    }
    per_world *= 2;
  }
  row.cycles_per_s = row.cycles / row.seconds;
  return row;
}

}  // namespace

std::vector<SimBenchRow> RunSimBenchmarks(const Params& p, const SimBenchSettings& set) {
  std::vector<SimBenchRow> rows;
  rows.push_back(Measure(p, set, "sim-1v0", Make1v0World(p, 1)));
  rows.push_back(Measure(p, set, "sim-2v2", Make2v2World(p, 1)));
  rows.push_back(MeasureBatch(p, set, /*batched=*/false));
  rows.push_back(MeasureBatch(p, set, /*batched=*/true));
  return rows;
}

Sim2v2BatchRun RunSim2v2Batch(const Params& p, const SimBenchSettings& set, long long per_world,
                              bool batched) {
  const StepOptions opt{.noise = set.noise, .referee = false};
  return RunBatchWorkload(p, opt, BatchWorlds(p, set.batch_worlds), CommandTable(4, 2), per_world,
                          Threads(set), batched);
}

}  // namespace stormer::sim
