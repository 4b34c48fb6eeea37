// Simulator throughput measurements; see sim_bench.h.
#include "libsim/bench/sim_bench.h"

#include <omp.h>

#include <chrono>
#include <vector>

#include "libsim/scenario.h"
#include "libsim/step.h"

namespace stormer::sim {
namespace {

constexpr int kTableSize = 64;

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

SimBenchRow MeasureBatch(const Params& p, const SimBenchSettings& set) {
  const StepOptions opt{.noise = set.noise, .referee = false};
  const int threads = set.threads > 0 ? set.threads : omp_get_num_procs();
  const int worlds = set.batch_worlds;
  std::vector<WorldState> starts(worlds);
  for (int w = 0; w < worlds; ++w) starts[w] = Make2v2World(p, 1000 + w);
  const std::vector<Command> table = CommandTable(4, 2);
  std::vector<WorldState> ends(worlds);
  long long per_world = 1 << 12;
  SimBenchRow row{.task = "sim-2v2-batch", .threads = threads};
  for (;;) {
    const auto t0 = Clock::now();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int w = 0; w < worlds; ++w) RunWorld(p, opt, starts[w], table, per_world, &ends[w]);
    const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
    if (secs >= set.seconds || per_world > (1LL << 36)) {
      row.cycles = static_cast<double>(per_world) * worlds;
      row.seconds = secs;
      break;
    }
    per_world *= 2;
  }
  row.cycles_per_s = row.cycles / row.seconds;
  uint64_t h = 0;
  for (const WorldState& e : ends) h = h * 31 + StateHash(e);
  row.checksum = h;
  return row;
}

}  // namespace

std::vector<SimBenchRow> RunSimBenchmarks(const Params& p, const SimBenchSettings& set) {
  std::vector<SimBenchRow> rows;
  rows.push_back(Measure(p, set, "sim-1v0", Make1v0World(p, 1)));
  rows.push_back(Measure(p, set, "sim-2v2", Make2v2World(p, 1)));
  rows.push_back(MeasureBatch(p, set));
  return rows;
}

}  // namespace stormer::sim
