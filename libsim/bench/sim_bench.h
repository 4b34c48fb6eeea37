// Simulator throughput: cycles per second of Step for (a) one player and the ball, (b) a 2v2
// world with noise on one thread, (c) a batch of independent 2v2 worlds on all cores with
// OpenMP. Commands come from a precomputed table so that only Step is timed.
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

/// One measurement row ("sim-1v0", "sim-2v2", "sim-2v2-batch").
struct SimBenchRow {
  std::string task;
  int threads = 1;
  double cycles = 0.0;              // cycles simulated (all worlds)
  double seconds = 0.0;             // wall time
  double cycles_per_s = 0.0;        // cycles / seconds
  unsigned long long checksum = 0;  // hash of the final states (keeps the work observable)
};

/// Runs the three measurements.
std::vector<SimBenchRow> RunSimBenchmarks(const Params& params, const SimBenchSettings& settings);

}  // namespace stormer::sim
