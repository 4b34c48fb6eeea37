// benchmark --server (apps/benchmark.cc, rcss/transfer/): a missing server is a one-line error
// naming it, before any work; where the server is built, Ctrl-C during the server rows stops
// after the current episode, prints the rows so far (the server row partial) and exits 130.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "tests/apps/tool_process.h"
#include "tests/rcss/server_skip.h"

namespace stormer::apps::testing {
namespace {

TEST(BenchmarkServer, AMissingServerIsAOneLineErrorBeforeAnyWork) {
  const ScratchDir dir;
  ToolProcess p({ToolPath("benchmark"), "--skill", "intercept", "--server",
                 "/nonexistent/rcssserver", "--episodes", "10"},
                dir.File("out"), dir.File("err"));
  const ExitStatus status = p.Wait();
  EXPECT_TRUE(status.exited && status.code == 2) << p.Stderr();
  const std::string err = p.Stderr();
  EXPECT_NE(err.find("benchmark: rcssserver '/nonexistent/rcssserver' cannot be run"),
            std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_TRUE(p.Stdout().empty());
  // and a flag it does not go with
  ToolProcess q({ToolPath("benchmark"), "--sim", "--server", "auto"}, dir.File("out2"),
                dir.File("err2"));
  EXPECT_EQ(q.Wait().code, 2);
  EXPECT_NE(q.Stderr().find("--server: with --skill or --tactics only"), std::string::npos)
      << q.Stderr();
}

TEST(BenchmarkServer, CtrlCStopsAfterTheCurrentEpisodeWithThePartialRows) {
  SKIP_WITHOUT_SERVER(binary);
  const ScratchDir dir;
  ToolProcess p({ToolPath("benchmark"), "--skill", "intercept", "--server", binary, "--episodes",
                 "3000", "--json"},
                dir.File("out"), dir.File("err"));
  // the first progress line of a server row comes after 5 s of it
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (p.Stderr().find("on rcssserver:") == std::string::npos && !p.Done() &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_NE(p.Stderr().find("on rcssserver:"), std::string::npos) << p.Stderr();
  p.Kill(SIGINT);
  const ExitStatus status = p.Wait(60.0);
  EXPECT_TRUE(status.exited && status.code == 130) << p.Stderr();
  EXPECT_NE(p.Stderr().find("stopping after this episode"), std::string::npos) << p.Stderr();
  const nlohmann::json rows = nlohmann::json::parse(p.Stdout());
  ASSERT_GE(rows.size(), 3u)
      << p.Stdout();  // libsim learned, its partial server row, libsim baseline
  EXPECT_EQ(rows[0]["engine"], "libsim");
  EXPECT_EQ(rows[0]["n"], 3000);
  EXPECT_EQ(rows[1]["engine"], "rcssserver");
  EXPECT_GT(rows[1]["n"].get<int>(), 0);
  EXPECT_LT(rows[1]["n"].get<int>(), 3000);
  for (const auto& r : rows) {
    if (r["engine"] == "rcssserver") {
      EXPECT_LT(r["n"].get<int>(), 3000);
    }
  }
}

}  // namespace
}  // namespace stormer::apps::testing
