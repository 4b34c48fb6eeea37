// Tests of skills/kick/kick_bench.cc: the JSON row shape, Wilson intervals, net-file checks
// (params hash, missing files), skipped combinations, and a small end-to-end run.
#include "skills/kick/kick_bench.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "librl/eval.h"
#include "librl/net_file.h"
#include "libsim/params.h"
#include "skills/kick/kick_trainer.h"

namespace stormer::skills {
namespace {

namespace fs = std::filesystem;

MoveEvalResult Result(int n, int successes, int observed, double mean_cycles) {
  MoveEvalResult r;
  r.summary.n = n;
  r.summary.successes = successes;
  r.secondary = observed;
  r.summary.mean_steps = mean_cycles;
  r.summary.rate = n > 0 ? static_cast<double>(successes) / n : 0.0;
  r.summary.ci95 = rl::WilsonInterval(successes, n);
  return r;
}

// Reads the numbers of "ci95": [lo, hi] from a JSON row.
std::pair<double, double> JsonCi(const nlohmann::ordered_json& json) {
  return {json.at("ci95").at(0).get<double>(), json.at("ci95").at(1).get<double>()};
}

TEST(KickBenchRowTest, JsonHasExactlyTheDocumentedKeysInOrder) {
  const KickBenchRow row =
      MakeKickBenchRow("kick-2.5", "learned", "v19", Result(1000, 962, 930, 4.1));
  EXPECT_EQ(KickBenchRowJson(row).dump(),
            nlohmann::ordered_json::parse(
                "{\"task\": \"kick-2.5\", \"policy\": \"learned\", \"preset\": \"v19\", "
                "\"n\": 1000, \"successes\": 962, \"rate\": 0.962, \"ci95\": [0.948, 0.973], "
                "\"mean_cycles\": 4.1, \"rate_observed\": 0.93}")
                .dump());
  EXPECT_DOUBLE_EQ(row.rate_observed, 0.93);
}

TEST(KickBenchRowTest, WilsonIntervalIsInsideUnitIntervalAndContainsTheRate) {
  for (int n : {1, 20, 300, 1000}) {
    for (int k = 0; k <= n; k += (n > 50 ? 7 : 1)) {
      const KickBenchRow row = MakeKickBenchRow("kick-1.0", "baseline", "v19", Result(n, k, k, 2));
      EXPECT_GE(row.ci_low, 0.0);
      EXPECT_LE(row.ci_high, 1.0);
      EXPECT_LE(row.ci_low, row.rate) << k << "/" << n;
      EXPECT_GE(row.ci_high, row.rate) << k << "/" << n;
      const auto [lo, hi] = JsonCi(KickBenchRowJson(row));  // rounded outwards
      EXPECT_GE(lo, 0.0);
      EXPECT_LE(hi, 1.0);
      EXPECT_LE(lo, row.rate) << k << "/" << n;
      EXPECT_GE(hi, row.rate) << k << "/" << n;
    }
  }
}

TEST(KickBenchRowTest, TableHasAHeaderAndOneLinePerRow) {
  const std::vector<KickBenchRow> rows = {
      MakeKickBenchRow("kick-2.5", "learned", "v19", Result(1000, 962, 930, 4.1)),
      MakeKickBenchRow("kick-2.5", "baseline", "v19", Result(1000, 700, 650, 3.0))};
  const std::string table = KickBenchTable(rows);
  EXPECT_NE(table.find("rate (observed v/decay)"), std::string::npos);
  EXPECT_NE(table.find("[0.948, 0.972]"), std::string::npos);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3);
}

// A directory of nets per test, removed afterwards.
class KickBenchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("stormer_kick_bench_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes an (untrained) class-c net file for `preset_hash_of` physics under `name_preset`.
  std::string WriteNet(int c, const std::string& name_preset, const std::string& physics) {
    const sim::Params params = sim::LoadPreset(physics);
    KickMdpSettings m;
    m.target_speed = kKickSpeedClasses[c];
    const KickMdp mdp(params, m);
    rl::NetFile file;
    file.nets = MakeKickNets(mdp, 20, 0.5, 7);
    file.feature_names = mdp.FeatureNames();
    file.params_hash = sim::ParamsHash(params);
    file.metadata = {{"task", KickTaskName(c)}, {"preset", physics}, {"encoding", "K5"}};
    const std::string path = KickNetPath(dir_.string(), c, name_preset);
    rl::SaveNetFile(path, file);
    return path;
  }

  KickBenchSettings Small() const {
    KickBenchSettings s;
    s.classes = {0};
    s.presets = {"v19"};
    s.episodes = 20;
    s.nets_dir = dir_.string();
    return s;
  }

  fs::path dir_;
};

TEST_F(KickBenchTest, EvaluatesLearnedAndBaselineOnTheSameStarts) {
  WriteNet(0, "v19", "v19");
  const KickBenchReport report = RunKickBenchmark(Small());
  ASSERT_EQ(report.rows.size(), 2u);
  EXPECT_TRUE(report.notes.empty());
  EXPECT_EQ(report.rows[0].policy, "learned");
  EXPECT_EQ(report.rows[1].policy, "baseline");
  for (const KickBenchRow& r : report.rows) {
    EXPECT_EQ(r.task, "kick-1.0");
    EXPECT_EQ(r.preset, "v19");
    EXPECT_EQ(r.n, 20);
    EXPECT_LE(r.successes_observed, r.successes);
    EXPECT_LE(r.ci_low, r.rate);
    EXPECT_GE(r.ci_high, r.rate);
    EXPECT_GE(r.ci_low, 0.0);
    EXPECT_LE(r.ci_high, 1.0);
    EXPECT_EQ(KickBenchRowJson(r).dump().rfind("{\"task\":\"kick-1.0\",\"policy\":", 0), 0u);
  }
}

TEST_F(KickBenchTest, ParamsHashMismatchIsAnErrorNamingTheFile) {
  // A net trained under v19 physics stored under the paper preset's name.
  const std::string path = WriteNet(0, "paper", "v19");
  KickBenchSettings s = Small();
  s.presets = {"paper"};
  try {
    RunKickBenchmark(s);
    ADD_FAILURE() << "mismatched net accepted";
  } catch (const KickBenchError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("physics"), std::string::npos) << e.what();
  }
  KickEncoding encoding;
  EXPECT_THROW(LoadKickNets(path, sim::LoadPreset("paper"), 0, &encoding), KickBenchError);
  EXPECT_NO_THROW(LoadKickNets(path, sim::LoadPreset("v19"), 0, &encoding));
  // A net of another class under this class's name.
  EXPECT_THROW(LoadKickNets(path, sim::LoadPreset("v19"), 1, &encoding), KickBenchError);
}

TEST_F(KickBenchTest, MissingNetIsAnErrorUnlessAllowed) {
  KickBenchSettings s = Small();
  const std::string path = KickNetPath(dir_.string(), 0, "v19");
  try {
    RunKickBenchmark(s);
    ADD_FAILURE() << "missing net accepted";
  } catch (const KickBenchError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  s.allow_missing = true;
  const KickBenchReport report = RunKickBenchmark(s);
  ASSERT_EQ(report.rows.size(), 1u);
  EXPECT_EQ(report.rows[0].policy, "baseline");
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_NE(report.notes[0].find(path), std::string::npos);
}

TEST_F(KickBenchTest, UnreachableClassIsSkippedWithANote) {
  KickBenchSettings s = Small();
  s.classes = {3};
  s.presets = {"paper"};
  const KickBenchReport report = RunKickBenchmark(s);
  EXPECT_TRUE(report.rows.empty());
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_NE(report.notes[0].find("kick-3.0"), std::string::npos);
}

TEST(KickBenchPathTest, NetPathFollowsTheTrainerNaming) {
  EXPECT_EQ(KickNetPath("/d", 2, "v19"), "/d/kick-2.5-v19.net");
  EXPECT_EQ(KickNetPath("/d", 0, "paper"), "/d/kick-1.0-paper.net");
  EXPECT_EQ(KickNetPath("", 3, "v19"), sim::DataDir() + "/nets/kick-3.0-v19.net");
}

}  // namespace
}  // namespace stormer::skills
