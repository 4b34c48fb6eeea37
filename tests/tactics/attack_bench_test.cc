// The benchmark's logs (tactics/attack_bench.h): the episodes asked for, each defender's
// earliest-reach point on the log board every cycle, a replay page beside each log and an index
// linking them all; none of the pages with html off.
#include "tactics/attack_bench.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "libsim/params.h"
#include "libsim/rcg_writer.h"
#include "libview/replay.h"
#include "tactics/attack_env.h"
#include "tactics/attack_eval.h"
#include "tactics/attack_task.h"
#include "tests/librl/temp_path.h"

namespace stormer::tactics {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Settings for the baselines alone (a nets folder without tactic or PPQ nets), chase only.
AttackBenchSettings BaselineSettings(const std::string& name) {
  AttackBenchSettings s;
  s.tasks = {"2v2"};
  s.episodes = 6;
  s.defenders = {"chase"};
  s.threads = 1;
  s.allow_missing = true;
  s.nets_dir = rl::testing::TempPath("tactics", name + "_nets");
  std::filesystem::remove_all(s.nets_dir);
  std::filesystem::create_directories(s.nets_dir);
  for (const auto& entry : std::filesystem::directory_iterator(sim::DataDir() + "/nets")) {
    const std::string file = entry.path().filename().string();
    if (file.rfind("tactic-", 0) == 0 || file.rfind("ppq-", 0) == 0) continue;
    std::filesystem::copy_file(entry.path(), s.nets_dir + "/" + file);
  }
  s.rcg_dir = rl::testing::TempPath("tactics", name + "_rcg");
  std::filesystem::remove_all(s.rcg_dir);
  return s;
}

TEST(AttackBenchLogs, TheEpisodesAskedForWithReachPointsAndAReplayPageEach) {
  AttackBenchSettings s = BaselineSettings("bench_logs");
  s.rcg_first = 3;
  s.rcg_episodes = 2;
  std::vector<std::string> notes;
  RunAttackBenchmark(s, &notes);
  const AttackEnv env = MakeAttackEnv("2v2", "v19", s.nets_dir);
  const std::string index = ReadText(s.rcg_dir + "/index.html");
  int pages = 0;
  for (const char* policy : {"greedy", "script", "rules"}) {
    EXPECT_FALSE(std::filesystem::exists(s.rcg_dir + "/2v2-" + std::string(policy) + "-0.rcg"));
    for (int i = 3; i <= 4; ++i) {
      const std::string stem = s.rcg_dir + "/2v2-" + policy + "-" + std::to_string(i);
      SCOPED_TRACE(stem);
      const sim::RcgLog log = sim::ReadRcg(stem + ".rcg");
      const nlohmann::json d = view::ReplayData(log, "t", stem + ".rcg");
      EXPECT_GT(d["decisions"].size(), 0u);
      // every frame: both defenders' reach points, the first one that of the episode's start
      for (const nlohmann::json& fr : d["frames"]) {
        ASSERT_EQ(fr["reach"].size(), 2u);
        EXPECT_EQ(d["players"][fr["reach"][0][0].get<int>()]["side"], "r");
        EXPECT_EQ(d["players"][fr["reach"][1][0].get<int>()]["side"], "r");
      }
      const sim::WorldState start = HeldOutAttackStart(env, s.test_set, i);
      for (int k = 0; k < 2; ++k) {
        const Reach r =
            EarliestReach(env.params, start, env.num_attackers() + k, env.params.maxpower,
                          env.settings.turn_threshold_deg, env.settings.reach_horizon);
        const nlohmann::json& got = d["frames"][0]["reach"][k];
        EXPECT_NEAR(got[1].get<double>(), r.point.x, 0.005 + 1e-9);
        EXPECT_NEAR(got[2].get<double>(), r.point.y, 0.005 + 1e-9);
        EXPECT_EQ(got[3].get<int>(), r.cycles);
      }
      // the page beside the log, linked from the index
      EXPECT_NE(ReadText(stem + ".html").find("id=\"replay-data\""), std::string::npos);
      const std::string href = "2v2-" + std::string(policy) + "-" + std::to_string(i) + ".html";
      EXPECT_NE(index.find("<a href=\"" + href + "\">"), std::string::npos);
      ++pages;
    }
  }
  EXPECT_EQ(pages, 6);
  EXPECT_NE(index.find("6 episodes"), std::string::npos);
  bool told = false;
  for (const std::string& n : notes) told = told || n.find("index.html") != std::string::npos;
  EXPECT_TRUE(told) << "the run did not say where to open the replays";
  std::filesystem::remove_all(s.rcg_dir);
  std::filesystem::remove_all(s.nets_dir);
}

TEST(AttackBenchLogs, NoPagesWithHtmlOff) {
  AttackBenchSettings s = BaselineSettings("bench_logs_nohtml");
  s.rcg_episodes = 1;
  s.html = false;
  std::vector<std::string> notes;
  RunAttackBenchmark(s, &notes);
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(s.rcg_dir)) {
    files.push_back(e.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files,
            (std::vector<std::string>{"2v2-greedy-0.rcg", "2v2-rules-0.rcg", "2v2-script-0.rcg"}));
  std::filesystem::remove_all(s.rcg_dir);
  std::filesystem::remove_all(s.nets_dir);
}

}  // namespace
}  // namespace stormer::tactics
