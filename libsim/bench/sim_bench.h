// Simulator throughput: cycles per second of Step for (a) one player and the ball, (b) a 2v2
// world with noise on one thread, and a batch of independent 2v2 worlds on `threads` OpenMP
// threads stepped (c) world by world with Step ("sim-2v2-loop") and (d) with StepBatch over
// chunks of up to 32 worlds, one WorldBatch per chunk and at least one chunk per thread
// ("sim-2v2-batch"). Both batch rows step the
// same worlds with the same commands and restarts, so their checksums are equal whatever the
// thread count. Commands come from a precomputed table so that only the stepping is timed;
// every 128 cycles a world is reset to its start state, keeping its RNG, so that it stays in
// play and its players never run out of stamina.
#pragma once

#include <string>
#include <vector>

#include "libsim/params.h"

namespace stormer::sim {

/// What to measure.
struct SimBenchSettings {
  double seconds = 1.0;   // wall time per measurement (s), at least
  int batch_worlds = 64;  // worlds in the batch measurement
  int threads = 0;        // OpenMP threads for the batch; 0 = all cores
  bool noise = true;      // noise on in every measurement
};

/// One measurement row ("sim-1v0", "sim-2v2", "sim-2v2-loop", "sim-2v2-batch").
struct SimBenchRow {
  std::string task;
  int threads = 1;
  double cycles = 0.0;              // cycles simulated (all worlds)
  double seconds = 0.0;             // wall time
  double cycles_per_s = 0.0;        // cycles / seconds
  unsigned long long checksum = 0;  // hash of the final states (keeps the work observable)
  double fast_fraction = 0.0;       // sim-2v2-batch: world-cycles on StepBatch's fast path
};

/// Runs the four measurements.
std::vector<SimBenchRow> RunSimBenchmarks(const Params& params, const SimBenchSettings& settings);

/// One untimed run of the batch rows' workload.
struct Sim2v2BatchRun {
  double cycles = 0.0;              // world-cycles
  unsigned long long checksum = 0;  // as the row's
  double fast_fraction = 0.0;       // batched: world-cycles on the fast path
};

/// The batch rows' workload for a fixed number of cycles per world: settings.batch_worlds 2v2
/// worlds on settings.threads threads (0 = all cores), noise as settings.noise, referee off;
/// stepped by StepBatch (batched, as sim-2v2-batch) or by Step (as sim-2v2-loop).
Sim2v2BatchRun RunSim2v2Batch(const Params& params, const SimBenchSettings& settings,
                              long long cycles_per_world, bool batched);

}  // namespace stormer::sim
