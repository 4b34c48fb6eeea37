// Tests of the tactics trainers (tactics/attack_train.h, tactics/ppq.h) and the benchmark rows
// (tactics/attack_bench.h): determinism for any thread count, bit-identical resume, refusing to
// overwrite a checkpoint, and the files they write.
#include "tactics/attack_train.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "librl/binary_io.h"
#include "librl/checkpoint.h"
#include "tactics/attack_bench.h"
#include "tactics/attack_learner.h"
#include "tactics/ppq_train.h"
#include "tests/librl/temp_path.h"

namespace stormer::tactics {
namespace {

AttackTrainSettings Tiny(const std::string& learner, const std::string& dir) {
  AttackTrainSettings s;
  s.task = "2v1";
  s.learner = learner;
  s.episodes = 60;
  s.batch = 10;
  s.eval_every = 30;
  s.eval_episodes = 12;
  if (learner == "nfq") {
    s.knobs.Set("nfq_every", "20");
    s.knobs.Set("nfq_iterations", "1");
    s.knobs.Set("nfq_epochs", "15");
  }
  if (learner == "rollout") {  // a few states, one rollout each
    s.knobs.Set("rollouts", "1");
    s.knobs.Set("ball_every", "6");
    s.knobs.Set("off_ball_every", "30");
    s.knobs.Set("fit_every", "20");
    s.knobs.Set("fit_epochs", "10");
  }
  s.out = dir + "/" + learner + ".net";
  return s;
}

std::vector<rl::Net> NetsOf(const std::string& path) { return rl::LoadNetFile(path).nets; }

class AttackTrainTest : public ::testing::TestWithParam<std::string> {};

TEST_P(AttackTrainTest, IdenticalForAnyThreadCount) {
  const std::string dir = rl::testing::TempPath("tactics", "attack_train_threads_" + GetParam());
  std::filesystem::create_directories(dir);
  AttackTrainSettings one = Tiny(GetParam(), dir + "/t1");
  std::filesystem::create_directories(dir + "/t1");
  one.threads = 1;
  AttackTrainSettings three = Tiny(GetParam(), dir + "/t3");
  std::filesystem::create_directories(dir + "/t3");
  three.threads = 3;
  const AttackTrainResult a = TrainAttack(one);
  const AttackTrainResult b = TrainAttack(three);
  EXPECT_EQ(NetsOf(one.out), NetsOf(three.out));
  EXPECT_TRUE(rl::SameCurveIgnoringTiming(a.curve, b.curve));
  EXPECT_EQ(a.transitions, b.transitions);
  ASSERT_EQ(a.curve.size(), 2u);
  EXPECT_EQ(a.curve.back().updates, 60);
  std::filesystem::remove_all(dir);
}

TEST_P(AttackTrainTest, AStoppedRunResumesBitIdentically) {
  const std::string dir = rl::testing::TempPath("tactics", "attack_train_resume_" + GetParam());
  std::filesystem::create_directories(dir + "/full");
  std::filesystem::create_directories(dir + "/cut");
  const AttackTrainSettings full = Tiny(GetParam(), dir + "/full");
  const AttackTrainResult straight = TrainAttack(full);
  // Stop after the first round past 20 episodes (mid-way between curve points), then resume.
  AttackTrainSettings cut = Tiny(GetParam(), dir + "/cut");
  std::atomic<bool> stop{false};
  AttackTrainCallbacks callbacks;
  callbacks.stop = &stop;
  stop = true;  // polled after the first round
  const AttackTrainResult first = TrainAttack(cut, callbacks);
  ASSERT_TRUE(first.stopped);
  EXPECT_EQ(first.episodes_done, 10);
  // Without --resume the checkpoint is not overwritten.
  EXPECT_THROW(TrainAttack(cut), rl::FileError);
  cut.resume = true;
  const AttackTrainResult rest = TrainAttack(cut);
  EXPECT_TRUE(rest.resumed);
  EXPECT_FALSE(rest.stopped);
  EXPECT_EQ(NetsOf(cut.out), NetsOf(full.out));
  EXPECT_TRUE(rl::SameCurveIgnoringTiming(rest.curve, straight.curve));
  // Stopped right after the first curve point (the best nets so far ride in the checkpoint).
  std::filesystem::remove_all(dir + "/cut");
  std::filesystem::create_directories(dir + "/cut");
  cut.resume = false;
  stop = false;
  callbacks.progress = [&stop](const rl::CurvePoint&) { stop = true; };
  const AttackTrainResult at_point = TrainAttack(cut, callbacks);
  ASSERT_TRUE(at_point.stopped);
  EXPECT_EQ(at_point.episodes_done, 30);
  cut.resume = true;
  TrainAttack(cut);
  EXPECT_EQ(NetsOf(cut.out), NetsOf(full.out));
  // keep_best: the file holds the best point's nets and says which.
  const rl::NetFile file = rl::LoadNetFile(full.out);
  double best = -1.0;
  int64_t best_episodes = 0;
  for (const rl::CurvePoint& p : straight.curve) {
    if (p.progress.rate > best) {
      best = p.progress.rate;
      best_episodes = p.updates;
    }
  }
  EXPECT_EQ(file.Metadata("nets_from_episodes"), std::to_string(best_episodes));
  EXPECT_EQ(std::stod(file.Metadata("progress_rate")), best);
  // Another learner's settings are refused.
  AttackTrainSettings other = cut;
  other.knobs.Set("lr", "0.5");
  EXPECT_THROW(TrainAttack(other), std::exception);
  std::filesystem::remove_all(dir);
}

// A checkpoint whose checksum is valid but whose numbers are not (the former state's NaN elapsed
// time resumed, wrote a nan curve row, and the run's next checkpoint was then refused): a
// non-finite time in the curve or of an unfinished cycle, a NaN best rate, a count out of range.
// Refused on resume, naming the file and the number.
TEST(AttackTrainCheckpointTest, NonFiniteOrOutOfRangeNumbersAreRefusedOnResume) {
  const std::string dir = rl::testing::TempPath("tactics", "attack_train_nan");
  std::filesystem::create_directories(dir);
  AttackTrainSettings s = Tiny("iql", dir);
  std::atomic<bool> stop{false};
  AttackTrainCallbacks callbacks;
  callbacks.stop = &stop;
  callbacks.progress = [&stop](const rl::CurvePoint&) { stop = true; };
  ASSERT_TRUE(TrainAttack(s, callbacks).stopped);
  const std::string ckpt = dir + "/iql.ckpt";
  const rl::TrainerCheckpoint good = rl::LoadCheckpoint(ckpt);
  auto with_metadata = [&](const std::string& key, const std::string& value) {
    rl::TrainerCheckpoint c = good;
    bool found = false;
    for (auto& [k, v] : c.metadata) {
      if (k == key) {
        v = value;
        found = true;
      }
    }
    if (!found) c.metadata.emplace_back(key, value);
    rl::SaveCheckpoint(ckpt, c);
  };
  std::string curve = rl::MetadataValue(good.metadata, "curve");
  ASSERT_FALSE(curve.empty());
  const size_t last_comma = curve.find_last_of(',', curve.size() - 2);
  const std::string nan_curve = curve.substr(0, last_comma + 1) + "nan\n";
  s.resume = true;
  const struct {
    std::string key, value;
    const char* message;
  } cases[] = {{"partial_seconds", "nan", "bad partial_seconds"},
               {"partial_seconds", "-1", "bad partial_seconds"},
               {"best_rate", "nan", "bad best-cycle record"},
               {"curve", nan_curve, "(curve)"}};
  for (const auto& c : cases) {
    with_metadata(c.key, c.value);
    try {
      TrainAttack(s);
      ADD_FAILURE() << c.message;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(ckpt), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  // The state: cycles, episodes, transitions, this cycle's training goals and episodes (i64).
  {
    rl::TrainerCheckpoint c = good;
    const int64_t goals = 5;
    std::memcpy(c.state.data() + 24, &goals, sizeof goals);  // more goals than episodes
    rl::SaveCheckpoint(ckpt, c);
    try {
      TrainAttack(s);
      ADD_FAILURE() << "a count out of range";
    } catch (const rl::FileError& e) {
      EXPECT_EQ(e.file(), ckpt);
      EXPECT_NE(std::string(e.what()).find("a count out of range"), std::string::npos);
    }
  }
  rl::SaveCheckpoint(ckpt, good);
  EXPECT_TRUE(TrainAttack(s).resumed);
  std::filesystem::remove_all(dir);
}

// Every learner of the table.
std::vector<std::string> LearnerNames() {
  std::vector<std::string> names;
  for (const AttackLearnerDef& d : AttackLearners()) names.push_back(d.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Learners, AttackTrainTest, ::testing::ValuesIn(LearnerNames()));

// A teacher's moves change what is learned, identically for any thread count; an unknown
// teacher is refused before any work.
TEST(AttackTrain, ATeacherChangesTheRunAndStaysDeterministic) {
  const std::string dir = rl::testing::TempPath("tactics", "attack_train_teacher");
  for (const char* sub : {"/plain", "/t1", "/t2"}) std::filesystem::create_directories(dir + sub);
  const AttackTrainSettings plain = Tiny("iql", dir + "/plain");
  AttackTrainSettings one = Tiny("iql", dir + "/t1");
  one.teacher = "rules";
  one.teacher_start = 0.8;
  one.threads = 1;
  AttackTrainSettings two = one;
  two.out = dir + "/t2/iql.net";
  two.threads = 2;
  TrainAttack(plain);
  TrainAttack(one);
  TrainAttack(two);
  EXPECT_EQ(NetsOf(one.out), NetsOf(two.out));
  EXPECT_NE(NetsOf(one.out), NetsOf(plain.out));
  EXPECT_EQ(rl::LoadNetFile(one.out).Metadata("teacher"), "rules");
  AttackTrainSettings bad = Tiny("iql", dir + "/plain");
  bad.teacher = "oracle";
  bad.out = dir + "/plain/bad.net";
  EXPECT_THROW(TrainAttack(bad), std::exception);
  EXPECT_FALSE(std::filesystem::exists(bad.out));
  std::filesystem::remove_all(dir);
}

// The rollout learner's next iteration: the greedy policy of an earlier run's nets as the
// rollouts' base changes what is learned, identically for any thread count; the file is loaded
// with its own learner's tie-break, and a file of another task is refused, naming it, before
// anything is written.
TEST(AttackTrain, RolloutsOverAnEarlierRunsNetsAreDeterministic) {
  const std::string dir = rl::testing::TempPath("tactics", "attack_train_rollout_nets");
  for (const char* sub : {"/first", "/t1", "/t2"}) std::filesystem::create_directories(dir + sub);
  AttackTrainSettings first = Tiny("optimistic", dir + "/first");
  TrainAttack(first);
  const AttackEnv env = MakeAttackEnv("2v1", "v19", "");
  const AttackFeatureMap map(env.params, env.settings, env.rules);
  const LearnedNets learned = LoadLearnedNets(first.out, env, &map);
  EXPECT_EQ(learned.learner, "optimistic");
  EXPECT_EQ(learned.tolerance, 0.005);
  EXPECT_GE(learned.progress_rate, 0.0);
  EXPECT_THROW(LoadLearnedNets(first.out, env, &map, "iql"), rl::FileError);

  const AttackTrainSettings plain = Tiny("rollout", dir + "/first");
  AttackTrainSettings one = Tiny("rollout", dir + "/t1");
  one.knobs.Set("rollout_nets", first.out);
  one.threads = 1;
  AttackTrainSettings two = one;
  two.out = dir + "/t2/rollout.net";
  two.threads = 2;
  TrainAttack(plain);
  TrainAttack(one);
  TrainAttack(two);
  EXPECT_EQ(NetsOf(one.out), NetsOf(two.out));
  EXPECT_NE(NetsOf(one.out), NetsOf(plain.out));
  EXPECT_EQ(rl::LoadNetFile(one.out).Metadata("rollout_nets"), first.out);

  AttackTrainSettings other = Tiny("rollout", dir + "/t2");
  other.task = "2v2";
  other.knobs.Set("rollout_nets", first.out);
  other.out = dir + "/t2/other.net";
  try {
    TrainAttack(other);
    ADD_FAILURE() << "2v1 nets accepted as a 2v2 base";
  } catch (const rl::FileError& e) {
    EXPECT_NE(std::string(e.what()).find(first.out), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(other.out));
  std::filesystem::remove_all(dir);
}

TEST(AttackTrain, TheNetFileHoldsBothAgentsAndLoadsForItsTaskOnly) {
  const std::string dir = rl::testing::TempPath("tactics", "attack_train_file");
  std::filesystem::create_directories(dir);
  AttackTrainSettings s = Tiny("iql", dir);
  s.episodes = 20;
  s.eval_every = 20;
  TrainAttack(s);
  const AttackEnv env = MakeAttackEnv("2v1", "v19", "");
  const AttackFeatureMap map(env.params, env.settings, env.rules);
  const AttackNets nets = LoadAttackNets(s.out, env, &map, "iql");
  ASSERT_EQ(nets.agents.size(), 2u);
  EXPECT_EQ(nets.agents[0].num_actions(), 23);
  EXPECT_EQ(nets.file.Metadata("learner"), "iql");
  const AttackEnv other = MakeAttackEnv("2v2", "v19", "");
  const AttackFeatureMap other_map(other.params, other.settings, other.rules);
  EXPECT_THROW(LoadAttackNets(s.out, other, &other_map, "iql"), rl::FileError);
  // An iql net file is not an nfq (or any other learner's) net file.
  try {
    LoadAttackNets(s.out, env, &map, "nfq");
    ADD_FAILURE() << "an iql net loaded as nfq";
  } catch (const rl::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("learner 'iql', expected nfq"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(AttackTrain, BadSettingsAreRefused) {
  rl::SettingsTable<AttackTrainSettings> table = AttackTrainTable();
  AttackTrainSettings s;
  EXPECT_THROW(rl::FindSetting(table, "learner").set(&s, "sarsa"), rl::SettingError);
  EXPECT_THROW(rl::FindSetting(table, "hidden").set(&s, "0"), rl::SettingError);
  EXPECT_THROW(rl::FindSetting(table, "episodes").set(&s, "nan"), rl::SettingError);
  EXPECT_THROW(MakeAttackEnv("5v1", "v19", ""), std::invalid_argument);
  EXPECT_THROW(rl::FindSetting(table, "task").set(&s, "5v1"), rl::SettingError);
  rl::FindSetting(table, "task").set(&s, "3v2");
  EXPECT_EQ(s.task, "3v2");
}

TEST(Ppq, TrainsLoadsAndIsIdenticalForAnyThreadCount) {
  const std::string dir = rl::testing::TempPath("tactics", "ppq_train");
  std::filesystem::create_directories(dir);
  PpqTrainSettings s;
  s.situations = 40;
  s.epochs = 20;
  s.eval_episodes = 8;
  s.threads = 1;
  s.out = dir + "/a.net";
  const PpqTrainResult a = TrainPpq(s);
  s.threads = 2;
  s.out = dir + "/b.net";
  const PpqTrainResult b = TrainPpq(s);
  EXPECT_EQ(NetsOf(dir + "/a.net"), NetsOf(dir + "/b.net"));
  EXPECT_EQ(a.nets.threshold, b.nets.threshold);
  ASSERT_EQ(a.positive_rate.size(), 13u);
  const AttackEnv env = MakeAttackEnv("2v1", "v19", "");
  const PpqNets nets = LoadPpqNets(dir + "/a.net", env);
  EXPECT_EQ(nets.threshold, a.nets.threshold);
  // The policy plays held-out episodes to their ends with legal moves (the episode checks).
  const PolicyFactory factory =
      EachAttacker(2, [&env, &nets](int) { return std::make_unique<PpqPolicy>(env, &nets); });
  AttackEvalSettings e;
  e.episodes = 10;
  const AttackEvalResult r = EvaluateAttack(env, factory, e);
  EXPECT_EQ(r.summary.n, 10);
  const AttackEnv other = MakeAttackEnv("2v2", "v19", "");
  EXPECT_THROW(LoadPpqNets(dir + "/a.net", other), rl::FileError);
  EXPECT_THROW(LoadPpqNets(dir + "/missing.net", env), rl::FileError);
  std::filesystem::remove_all(dir);
}

// Three attackers: every learner trains one agent of 24 move nets (a pass to each teammate) per
// attacker, the same for any thread count, and PPQ fits 14 success nets.
TEST(AttackTrain, ThreeAttackersTrainOneAgentPerAttacker) {
  const std::string dir = rl::testing::TempPath("tactics", "attack_train_3v2");
  std::filesystem::create_directories(dir + "/t1");
  std::filesystem::create_directories(dir + "/t2");
  const AttackEnv env = MakeAttackEnv("3v2", "v19", "");
  const AttackFeatureMap map(env.params, env.settings, env.rules);
  EXPECT_EQ(map.NumActions(), 24);
  for (const std::string& learner : LearnerNames()) {
    AttackTrainSettings one = Tiny(learner, dir + "/t1");
    one.task = "3v2";
    one.threads = 1;
    AttackTrainSettings two = one;
    two.threads = 2;
    two.out = dir + "/t2/" + learner + ".net";
    TrainAttack(one);
    TrainAttack(two);
    EXPECT_EQ(NetsOf(one.out), NetsOf(two.out)) << learner;
    const AttackNets nets = LoadAttackNets(one.out, env, &map, learner);
    ASSERT_EQ(nets.agents.size(), 3u);
    EXPECT_EQ(nets.file.Metadata("agents"), "3");
    EXPECT_EQ(nets.file.Metadata("moves"), "24");
    EXPECT_EQ(nets.file.nets.size(), 72u);
  }
  PpqTrainSettings p;
  p.task = "3v2";
  p.situations = 30;
  p.epochs = 10;
  p.eval_episodes = 6;
  p.out = dir + "/ppq.net";
  const PpqTrainResult r = TrainPpq(p);
  ASSERT_EQ(r.positive_rate.size(), 14u);
  const PpqNets nets = LoadPpqNets(p.out, env);
  EXPECT_EQ(nets.nets.size(), 14u);
  EXPECT_THROW(LoadPpqNets(p.out, MakeAttackEnv("2v2", "v19", "")), rl::FileError);
  std::filesystem::remove_all(dir);
}

TEST(AttackBench, RowsArePairedAndIdenticalForAnyThreadCount) {
  AttackBenchSettings s;
  s.tasks = {"2v2"};
  s.episodes = 30;
  s.rcg_dir = "";
  s.allow_missing = true;  // greedy, plus whatever nets are shipped
  s.nets_dir = rl::testing::TempPath("tactics", "attack_bench_empty_nets");
  std::filesystem::create_directories(s.nets_dir);
  for (const auto& entry : std::filesystem::directory_iterator(sim::DataDir() + "/nets")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("tactic-", 0) == 0 || name.rfind("ppq-", 0) == 0) continue;
    std::filesystem::copy_file(entry.path(), s.nets_dir + "/" + name);
  }
  std::vector<std::string> notes;
  s.threads = 1;
  const std::vector<AttackBenchRow> one = RunAttackBenchmark(s, &notes);
  s.threads = 2;
  const std::vector<AttackBenchRow> two = RunAttackBenchmark(s, &notes);
  // The baselines only (no tactic nets in that directory), against each defender style.
  ASSERT_EQ(one.size(), 9u);
  ASSERT_EQ(two.size(), 9u);
  const char* styles[] = {"chase", "guard", "mark"};
  const char* policies[] = {"greedy", "script", "rules"};
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].defenders, styles[i / 3]);
    EXPECT_EQ(one[i].policy, policies[i % 3]);
    EXPECT_EQ(one[i].summary, two[i].summary) << i;
    // Every row is paired against greedy under the same defenders.
    if (i % 3 != 0) {
      EXPECT_EQ(one[i].only_policy + one[i - i % 3].summary.successes - one[i].only_greedy,
                one[i].summary.successes);
    }
  }
  // Other defenders play other episodes.
  EXPECT_FALSE(one[0].summary == one[3].summary && one[0].summary == one[6].summary);
  const nlohmann::ordered_json j = report::RowJson(ResultRow(one[0]));
  for (const char* key : {"task", "defenders", "policy", "n", "successes", "rate", "ci95",
                          "mean_cycles", "p_mcnemar", "paper_rate"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["paper_rate"], 0.10);
  EXPECT_TRUE(report::RowJson(ResultRow(one[3]))["paper_rate"].is_null());
  EXPECT_FALSE(notes.empty());
  s.defenders = {"chase", "zonal"};
  EXPECT_THROW(RunAttackBenchmark(s, &notes), std::invalid_argument);
  s.defenders = {"chase"};
  s.allow_missing = false;
  EXPECT_THROW(RunAttackBenchmark(s, &notes), rl::FileError);
  std::filesystem::remove_all(s.nets_dir);
}

}  // namespace
}  // namespace stormer::tactics
