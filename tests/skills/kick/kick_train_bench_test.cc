// Tests of skills/kick/kick_train_bench.cc: the 1.0 class trained to its target, the total row,
// thread-count independence of everything but the timing, the scratch directory, bad settings and
// the JSON row shape.
#include "skills/kick/kick_train_bench.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "skills/kick/kick_trainer.h"

namespace stormer::skills {
namespace {

namespace fs = std::filesystem;

// Scratch directories of this process left in the temporary directory.
int LeftoverScratchDirs() {
  const std::string prefix = "stormer-train-bench-" + std::to_string(::getpid()) + "-";
  int n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::temp_directory_path())) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) ++n;
  }
  return n;
}

TEST(KickTrainBenchTest, TrainsToTheTargetAndIsThreadIndependent) {
  KickTrainBenchSettings s;
  s.classes = {0};
  s.max_cycles = 3;
  std::vector<std::vector<KickTrainBenchRow>> runs;
  for (int threads : {1, 2}) {
    s.threads = threads;
    int calls = 0;
    runs.push_back(RunKickTrainBenchmark(s, [&](const std::string& task, const KickCurvePoint& p) {
      EXPECT_EQ(task, "train-kick-1.0");
      EXPECT_EQ(p.cycle, ++calls);
    }));
    const std::vector<KickTrainBenchRow>& rows = runs.back();
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(calls, rows[0].cycles);
    EXPECT_EQ(rows[0].task, "train-kick-1.0");
    EXPECT_EQ(rows[0].threads, threads);
    EXPECT_TRUE(rows[0].reached);
    EXPECT_GE(rows[0].rate, 0.95);
    EXPECT_LE(rows[0].ci_low, rows[0].rate);
    EXPECT_GE(rows[0].ci_high, rows[0].rate);
    EXPECT_GT(rows[0].updates, 0);
    EXPECT_GT(rows[0].seconds, 0.0);
    EXPECT_EQ(rows[0].n, 300);
    // The total of one class is that class.
    EXPECT_EQ(rows[1].task, "train-kick-all");
    EXPECT_EQ(rows[1].reached, rows[0].reached);
    EXPECT_EQ(rows[1].cycles, rows[0].cycles);
    EXPECT_EQ(rows[1].updates, rows[0].updates);
    EXPECT_EQ(rows[1].seconds, rows[0].seconds);
    EXPECT_EQ(rows[1].rate, rows[0].rate);
  }
  EXPECT_EQ(runs[0][0].cycles, runs[1][0].cycles);
  EXPECT_EQ(runs[0][0].updates, runs[1][0].updates);
  EXPECT_EQ(runs[0][0].rate, runs[1][0].rate);
  EXPECT_EQ(LeftoverScratchDirs(), 0);
}

TEST(KickTrainBenchTest, StopsAtMaxCyclesAndKeepsAGivenScratchDirectory) {
  const fs::path dir =
      fs::temp_directory_path() / ("stormer_kick_train_bench_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  KickTrainBenchSettings s;
  s.classes = {0};
  s.max_cycles = 1;
  s.target = 1.0;
  s.scratch_dir = dir.string();
  // A target of 1 may or may not be met in one cycle; either way the run ends after max_cycles
  // and `reached` says which.
  const std::vector<KickTrainBenchRow> rows = RunKickTrainBenchmark(s);
  EXPECT_EQ(rows[0].cycles, 1);
  EXPECT_EQ(rows[0].reached, rows[0].rate >= 1.0);
  // A given scratch directory is kept, with the run's files in it.
  EXPECT_TRUE(fs::exists(dir / "kick-1.0-v19.net"));
  fs::remove_all(dir);
}

TEST(KickTrainBenchTest, RejectsBadSettings) {
  KickTrainBenchSettings s;
  s.classes.clear();
  EXPECT_THROW(RunKickTrainBenchmark(s), KickTrainError);
  s = KickTrainBenchSettings{};
  s.max_cycles = 0;
  EXPECT_THROW(RunKickTrainBenchmark(s), KickTrainError);
  s = KickTrainBenchSettings{};
  s.target = 1.5;
  EXPECT_THROW(RunKickTrainBenchmark(s), KickTrainError);
  s = KickTrainBenchSettings{};
  s.classes = {3};
  s.preset = "paper";  // ball_speed_max 2.7: the 3.0 class is unreachable
  EXPECT_THROW(RunKickTrainBenchmark(s), KickTrainError);
  EXPECT_EQ(LeftoverScratchDirs(), 0);
}

TEST(KickTrainBenchTest, JsonRowHasTheDocumentedKeysInOrder) {
  KickTrainBenchRow r;
  r.task = "train-kick-2.5";
  r.preset = "v19";
  r.threads = 2;
  r.target = 0.95;
  r.reached = true;
  r.cycles = 1;
  r.updates = 9007;
  r.seconds = 0.916;
  r.rate = 0.99;
  r.ci_low = 0.97123;
  r.ci_high = 0.99712;
  r.n = 300;
  const nlohmann::ordered_json j = KickTrainBenchRowJson(r);
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"task", "preset", "threads", "target", "reached",
                                            "cycles", "updates", "seconds", "rate", "ci95", "n"}));
  EXPECT_EQ(j["seconds"].get<double>(), 0.92);
  EXPECT_EQ(j["ci95"][0].get<double>(), 0.971);
  EXPECT_EQ(j["ci95"][1].get<double>(), 0.998);
  const std::string table = KickTrainBenchTable({r});
  EXPECT_NE(table.find("train-kick-2.5"), std::string::npos);
  EXPECT_NE(table.find("[0.971, 0.997]"), std::string::npos);
}

}  // namespace
}  // namespace stormer::skills
