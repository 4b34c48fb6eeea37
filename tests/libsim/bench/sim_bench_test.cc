// Tests of libsim/bench/sim_bench.cc: the sim-2v2-batch row (StepBatch over chunks of worlds)
// and the sim-2v2-loop row (Step world by world) do the same work, restarts included: equal
// checksums for any thread count and any number of worlds; and the benchmark gives its rows.
#include "libsim/bench/sim_bench.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace stormer::sim {
namespace {

TEST(SimBenchTest, BatchAndLoopRowsComputeTheSameWorlds) {
  const Params p;
  for (bool noise : {true, false}) {
    for (int worlds : {21, 64}) {
      SimBenchSettings set;
      set.noise = noise;
      set.batch_worlds = worlds;
      set.threads = 1;
      // 300 cycles: past the restarts at cycles 127 and 255.
      const Sim2v2BatchRun loop = RunSim2v2Batch(p, set, 300, /*batched=*/false);
      const Sim2v2BatchRun batch = RunSim2v2Batch(p, set, 300, /*batched=*/true);
      EXPECT_EQ(batch.checksum, loop.checksum) << worlds << " worlds, noise " << noise;
      EXPECT_EQ(batch.cycles, 300.0 * worlds);
      EXPECT_GT(batch.fast_fraction, 0.5);
      set.threads = 2;
      EXPECT_EQ(RunSim2v2Batch(p, set, 300, true).checksum, loop.checksum);
      EXPECT_EQ(RunSim2v2Batch(p, set, 300, false).checksum, loop.checksum);
    }
  }
}

TEST(SimBenchTest, BatchRowsDependOnTheCycleCount) {
  const Params p;
  SimBenchSettings set;
  set.batch_worlds = 8;
  EXPECT_NE(RunSim2v2Batch(p, set, 200, true).checksum, RunSim2v2Batch(p, set, 201, true).checksum);
}

TEST(SimBenchTest, RunsTheFourRows) {
  const Params p;
  SimBenchSettings set;
  set.seconds = 0.001;
  set.batch_worlds = 4;
  set.threads = 1;
  const std::vector<SimBenchRow> rows = RunSimBenchmarks(p, set);
  ASSERT_EQ(rows.size(), 4u);
  const char* names[] = {"sim-1v0", "sim-2v2", "sim-2v2-loop", "sim-2v2-batch"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i].task, names[i]);
    EXPECT_GT(rows[i].cycles_per_s, 0.0);
  }
  // The fastest run of both batch rows is their first (4096 cycles per world): same work.
  EXPECT_EQ(rows[2].checksum, rows[3].checksum);
  EXPECT_GT(rows[3].fast_fraction, 0.5);
}

}  // namespace
}  // namespace stormer::sim
