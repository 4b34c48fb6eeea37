// Golden results of the 2v1 and 2v2 attack (tests/tactics/golden/attack_rows.json), recorded
// when the full-speed task was frozen and its nets were trained: the benchmark rows of every
// policy on the shipped nets (300 episodes of set 1, the task's defenders), and fingerprints of
// the nets that short training runs of every learner and of PPQ write. A refactor of the tactics
// (the server client, the Python API, ...) must leave all of them unchanged; a change of the task
// changes them, with every shipped tactic net.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "librl/binary_io.h"
#include "librl/net_file.h"
#include "tactics/attack_bench.h"
#include "tactics/attack_learner.h"
#include "tactics/attack_train.h"
#include "tactics/ppq_train.h"
#include "tests/librl/temp_path.h"

namespace stormer::tactics {
namespace {

nlohmann::json Golden() {
  const std::string path =
      std::string(STORMER_SOURCE_DIR) + "/tests/tactics/golden/attack_rows.json";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  return nlohmann::json::parse(in);
}

// FNV-1a over every weight and input scale of a net file's nets.
std::string NetsFingerprint(const std::string& path) {
  rl::ByteWriter out;
  for (const rl::Net& net : rl::LoadNetFile(path).nets) {
    for (int i = 0; i < net.num_params(); ++i) out.F64(net.params()[i]);
    for (int i = 0; i < net.num_inputs(); ++i) {
      out.F64(net.input_scale_pos()[i]);
      out.F64(net.input_scale_neg()[i]);
    }
  }
  char hex[20];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(rl::Fnv1a64(out.bytes())));
  return hex;
}

TEST(AttackGoldenTest, BenchmarkRowsAreTheRecordedOnes) {
  const nlohmann::json golden = Golden();
  AttackBenchSettings s;
  s.tasks = {"2v1", "2v2"};
  s.episodes = 300;
  s.rcg_dir = "";
  s.defenders = {"chase"};
  std::vector<std::string> notes;
  const std::vector<AttackBenchRow> rows = RunAttackBenchmark(s, &notes);
  // Every golden row, in its order among the rows (rows of policies added since may come
  // between them).
  size_t next = 0;
  for (const nlohmann::json& want : golden["rows"]) {
    while (next < rows.size() &&
           !(rows[next].task == want["task"] && rows[next].policy == want["policy"])) {
      ++next;
    }
    ASSERT_LT(next, rows.size()) << "no row " << want.dump();
    nlohmann::json row = nlohmann::json::parse(report::RowJson(ResultRow(rows[next])).dump());
    row.erase("seconds");
    row["nets"] = std::filesystem::path(row["nets"].get<std::string>()).filename().string();
    EXPECT_EQ(row, want) << row.dump();
    ++next;
  }
}

// A short run per learner and task: 120 episodes in rounds of 20, two curve points.
AttackTrainSettings Short(const std::string& task, const std::string& learner,
                          const std::string& dir) {
  AttackTrainSettings s;
  s.task = task;
  s.learner = learner;
  s.seed = 7;
  s.episodes = 120;
  s.batch = 20;
  s.eval_every = 60;
  s.eval_episodes = 20;
  if (learner == "nfq") {
    s.knobs.Set("nfq_every", "40");
    s.knobs.Set("nfq_epochs", "10");
  }
  if (learner == "rollout") {
    s.knobs.Set("rollouts", "1");
    s.knobs.Set("ball_every", "8");
    s.knobs.Set("off_ball_every", "40");
    s.knobs.Set("fit_every", "40");
    s.knobs.Set("fit_epochs", "10");
  }
  s.out = dir + "/" + task + "-" + learner + ".net";
  return s;
}

TEST(AttackGoldenTest, ShortTrainingRunsWriteTheRecordedNets) {
  const nlohmann::json golden = Golden()["training"];
  const std::string dir = rl::testing::TempPath("tactics", "attack_golden");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const std::string task : {"2v1", "2v2"}) {
    for (const AttackLearnerDef& def : AttackLearners()) {
      const std::string& learner = def.name;
      const AttackTrainSettings s = Short(task, learner, dir);
      TrainAttack(s);
      EXPECT_EQ(NetsFingerprint(s.out), golden.value(task + "/" + learner, ""))
          << task << "/" << learner;
    }
    PpqTrainSettings p;
    p.task = task;
    p.seed = 7;
    p.situations = 60;
    p.epochs = 20;
    p.eval_episodes = 10;
    p.out = dir + "/" + task + "-ppq.net";
    TrainPpq(p);
    EXPECT_EQ(NetsFingerprint(p.out), golden.value(task + "/ppq", "")) << task << "/ppq";
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stormer::tactics
