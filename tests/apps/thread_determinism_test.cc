// End-to-end tests that what the tools print and write does not depend on the number of OpenMP
// threads (README "Determinism"), through the built benchmark and train-skill: `benchmark
// --json` rows for --threads 1, 2 and 3 are identical but for their timing fields and the
// thread count itself, and train-skill's net file for --threads 1 and 3 is the same bytes but
// for its wall time, for an RTDP and a fitted-value-iteration run. (The library-level versions
// are in tests/skills/kick/kick_def_test.cc; these go through flag parsing, the apps' own
// thread setting and the files as written.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "tests/apps/tool_process.h"

namespace stormer::apps::testing {
namespace {

// Row keys that are measurements of time (or the thread count they were measured with), not
// results: removed before rows are compared.
const std::set<std::string>& TimingKeys() {
  static const std::set<std::string> keys = {"seconds", "cycles_per_s", "decisions_per_s",
                                             "decisions", "threads"};
  return keys;
}

// The JSON array `benchmark ARGS --json --threads N` prints, timing keys removed.
nlohmann::json BenchmarkRows(const ScratchDir& dir, const std::vector<std::string>& args,
                             int threads) {
  std::vector<std::string> argv = {ToolPath("benchmark")};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--json", "--threads", std::to_string(threads)});
  std::string out;
  RunTool(argv, dir.File("bench" + std::to_string(threads)), &out);
  nlohmann::json rows = nlohmann::json::parse(out, nullptr, /*allow_exceptions=*/false);
  if (!rows.is_array()) {
    ADD_FAILURE() << "not a JSON array:\n" << out;
    return nlohmann::json::array();
  }
  for (nlohmann::json& row : rows) {
    for (const std::string& key : TimingKeys()) row.erase(key);
  }
  return rows;
}

void ExpectSameRowsForThreads123(const std::vector<std::string>& args) {
  const ScratchDir dir;
  const nlohmann::json one = BenchmarkRows(dir, args, 1);
  ASSERT_FALSE(one.empty());
  for (const nlohmann::json& row : one) {
    EXPECT_TRUE(row.contains("task")) << row.dump();
    EXPECT_GE(row.size(), 4u) << "nothing left to compare in " << row.dump();
  }
  for (int threads : {2, 3}) {
    EXPECT_EQ(BenchmarkRows(dir, args, threads).dump(1), one.dump(1)) << "--threads " << threads;
  }
}

TEST(ThreadDeterminismTest, BenchmarkSkillRowsAreTheSameForAnyThreadCount) {
  ExpectSameRowsForThreads123({"--skill", "intercept", "--episodes", "100", "--presets", "v19"});
}

TEST(ThreadDeterminismTest, BenchmarkKickRowsAreTheSameForAnyThreadCount) {
  ExpectSameRowsForThreads123(
      {"--skill", "kick", "--variants", "1.0,2.5", "--episodes", "100", "--presets", "v19"});
}

TEST(ThreadDeterminismTest, BenchmarkTrainRowsAreTheSameForAnyThreadCount) {
  ExpectSameRowsForThreads123({"--train", "intercept", "--max-cycles", "2"});
}

// train-skill with --threads 1 and 3: the same net file but for its wall time.
void ExpectSameNetForThreads1And3(const std::vector<std::string>& args) {
  const ScratchDir dir;
  for (const char* threads : {"1", "3"}) {
    const std::string stem = dir.File(std::string("t") + threads);
    std::vector<std::string> argv = {ToolPath("train-skill")};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--threads", threads, "--quiet", "--out", stem + ".net"});
    RunTool(argv, stem);
  }
  ExpectSameNetFileButWallTime(dir.File("t1.net"), dir.File("t3.net"));
}

TEST(ThreadDeterminismTest, TrainSkillRtdpNetIsTheSameForOneAndThreeThreads) {
  ExpectSameNetForThreads1And3({"--skill", "intercept", "--cycles", "3", "--trials", "50",
                                "--eval-states", "50", "--trainer", "rtdp"});
}

TEST(ThreadDeterminismTest, TrainSkillFviNetIsTheSameForOneAndThreeThreads) {
  ExpectSameNetForThreads1And3({"--skill", "intercept", "--cycles", "3", "--trials", "100",
                                "--epochs", "10", "--eval-states", "50", "--trainer", "fvi"});
}

}  // namespace
}  // namespace stormer::apps::testing
