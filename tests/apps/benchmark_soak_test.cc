// End-to-end test of `benchmark --soak` (apps/benchmark.cc, libsim/soak.h): a short soak through
// the built tool prints one JSON row with its cycles, no violations and the memory figures, and
// the text form its table and coverage; a bad --cycles is a one-line error.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/apps/tool_process.h"

namespace stormer::apps::testing {
namespace {

TEST(BenchmarkSoakTest, JsonRowReportsCyclesNoViolationsAndMemory) {
  const ScratchDir dir;
  std::string out;
  RunTool({ToolPath("benchmark"), "--soak", "--cycles", "5000", "--json"}, dir.File("soak"), &out);
  const nlohmann::json rows = nlohmann::json::parse(out, nullptr, false);
  ASSERT_TRUE(rows.is_array() && rows.size() == 1) << out;
  const nlohmann::json& row = rows[0];
  EXPECT_EQ(row["task"], "soak");
  EXPECT_EQ(row["cycles"], 5000);
  EXPECT_EQ(row["violations"], 0);
  EXPECT_GE(row["games"].get<int>(), 2);
  for (const char* key :
       {"seconds", "cycles_per_s", "rss_start_kb", "rss_warm_kb", "rss_end_kb", "rss_growth_kb"}) {
    EXPECT_TRUE(row.contains(key)) << key;
  }
}

TEST(BenchmarkSoakTest, TextReportAndBadCycles) {
  const ScratchDir dir;
  std::string out;
  RunTool({ToolPath("benchmark"), "--soak", "--cycles", "2000", "--soak-seed", "3"},
          dir.File("soak"), &out);
  EXPECT_NE(out.find("benchmark --soak: preset v19, seed 3, 2000 cycles"), std::string::npos)
      << out;
  EXPECT_NE(out.find("coverage: "), std::string::npos) << out;
  ToolProcess bad({ToolPath("benchmark"), "--soak", "--cycles", "0"}, dir.File("bad.out"),
                  dir.File("bad.err"));
  const ExitStatus status = bad.Wait();
  EXPECT_TRUE(status.exited && status.code == 2);
  const std::string err = bad.Stderr();
  EXPECT_NE(err.find("--cycles"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << err;
}

}  // namespace
}  // namespace stormer::apps::testing
