// Tests of skills/kick/kick_def.cc, and through it of the generic skill drivers
// (skills/common/skill_def.cc, skill_train.h, skill_bench.h): training runs (determinism across
// thread counts, bit-identical resume, refused checkpoints, flags reaching the MDP), the skill
// benchmark (paired rows, McNemar, missing / mismatched nets, held-out sets) and the
// training-speed benchmark.
#include "skills/kick/kick_def.h"

#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "librl/checkpoint.h"
#include "librl/net_file.h"
#include "libsim/params.h"
#include "skills/common/move_policy.h"
#include "skills/common/skill_def.h"
#include "skills/common/skill_nets.h"

namespace stormer::skills {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class KickDefTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("stormer_kick_def_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The tiny configuration writing into dir_/name.net.
  SkillTrainSettings Tiny(const std::string& name, int cycles = 2) const {
    SkillTrainSettings s = SkillDefaults(KickSkillDef());
    s.variant = "1.0";
    s.cycles = cycles;
    s.trials_per_cycle = 50;
    s.eval_states = 20;
    s.out = (dir_ / (name + ".net")).string();
    return s;
  }

  // Writes an (untrained) class net file for `physics` under the name of `name_preset`.
  std::string WriteNet(int c, const std::string& name_preset, const std::string& physics) {
    const sim::Params params = sim::LoadPreset(physics);
    const KickMdp mdp(params, KickClassMdpSettings(c, KickEncoding::kK5));
    rl::NetFile file;
    file.nets = MakeValueNets(mdp, {20}, 0.5, 7);
    file.feature_names = mdp.FeatureNames();
    file.params_hash = sim::ParamsHash(params);
    file.metadata = {
        {"task", KickTaskName(c)}, {"preset", physics}, {"encoding", "K5"}, {"trainer", "rtdp"}};
    const std::string path = SkillNetPath(dir_.string(), KickTaskName(c), name_preset);
    rl::SaveNetFile(path, file);
    return path;
  }

  SkillBenchSettings Small() const {
    SkillBenchSettings s;
    s.variants = {"1.0"};
    s.presets = {"v19"};
    s.episodes = 20;
    s.nets_dir = dir_.string();
    return s;
  }

  fs::path dir_;
};

void ExpectSameNets(const std::vector<rl::Net>& a, const std::vector<rl::Net>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i] == b[i]) << "net " << i;
}

TEST(KickDefParseTest, ParsesSpeedClasses) {
  EXPECT_EQ(ParseKickSpeedClass("2.5"), 2);
  EXPECT_EQ(ParseKickSpeedClass("2.50"), 2);
  EXPECT_EQ(ParseKickSpeedClass("3"), 3);
  EXPECT_EQ(ParseKickSpeedClass("3.0"), 3);
  EXPECT_EQ(ParseKickSpeedClass("1.5"), std::nullopt);
  EXPECT_EQ(ParseKickSpeedClass("4"), std::nullopt);
  EXPECT_EQ(ParseKickSpeedClass(""), std::nullopt);
  EXPECT_EQ(ParseKickSpeedClass("2.5x"), std::nullopt);
  EXPECT_EQ(KickSkillDef().parse_variant("2.50"), "2.5");
  EXPECT_EQ(KickSkillDef().task("2"), "kick-2.5");
}

TEST_F(KickDefTest, ResumedRunEqualsUninterruptedRunBitForBit) {
  const SkillTrainResult straight = TrainSkill(KickSkillDef(), Tiny("straight", 4));
  EXPECT_FALSE(straight.run.stopped);
  EXPECT_EQ(straight.run.cycles_done, 4);
  ASSERT_EQ(straight.run.curve.size(), 4u);
  std::atomic<bool> stop{false};
  rl::TrainingCallbacks callbacks;
  callbacks.stop = &stop;
  callbacks.progress = [&stop](const rl::CurvePoint& p) {
    if (p.cycle == 2) stop = true;
  };
  const SkillTrainResult first = TrainSkill(KickSkillDef(), Tiny("resumed", 4), callbacks);
  EXPECT_TRUE(first.run.stopped);
  EXPECT_EQ(first.run.cycles_done, 2);
  EXPECT_EQ(rl::LoadNetFile(first.settings.out).Metadata("status"), "interrupted");
  SkillTrainSettings again = Tiny("resumed", 4);
  again.resume = true;
  const SkillTrainResult second = TrainSkill(KickSkillDef(), again);
  EXPECT_TRUE(second.run.resumed);
  EXPECT_EQ(second.run.cycles_done, 4);
  EXPECT_EQ(second.run.updates, straight.run.updates);
  ExpectSameNets(second.nets, straight.nets);
  ExpectSameNets(rl::LoadNetFile(second.settings.out).nets,
                 rl::LoadNetFile(straight.settings.out).nets);
  EXPECT_TRUE(rl::SameCurveIgnoringTiming(second.run.curve, straight.run.curve));
  EXPECT_EQ(rl::LoadNetFile(second.settings.out).Metadata("status"), "complete");
  // Training changed the weights.
  const KickMdp mdp(sim::LoadPreset("v19"), KickClassMdpSettings(0, KickEncoding::kK5));
  EXPECT_FALSE(straight.nets[0] == MakeValueNets(mdp, {20}, 0.5, 1)[0]);
}

TEST_F(KickDefTest, SameWeightsForAnyThreadCountAndBothTrainers) {
  for (const std::string trainer : {"rtdp", "fvi"}) {
    SkillTrainSettings a = Tiny("one_" + trainer), b = Tiny("two_" + trainer);
    a.trainer = b.trainer = trainer;
    a.threads = 1;
    b.threads = 2;
    const SkillTrainResult one = TrainSkill(KickSkillDef(), a);
    const SkillTrainResult two = TrainSkill(KickSkillDef(), b);
    ExpectSameNets(one.nets, two.nets);
    EXPECT_TRUE(rl::SameCurveIgnoringTiming(one.run.curve, two.run.curve)) << trainer;
    EXPECT_EQ(rl::LoadNetFile(one.settings.out).Metadata("trainer"), trainer);
  }
  omp_set_num_threads(omp_get_num_procs());
}

TEST_F(KickDefTest, KeepBestWritesTheBestCycleAndResumesBitForBit) {
  SkillTrainSettings s = Tiny("best", 4);
  s.variant = "2.5";  // a class whose progress rate moves between cycles
  s.keep_best = true;
  const SkillTrainResult straight = TrainSkill(KickSkillDef(), s);
  int best = 1;
  for (const rl::CurvePoint& p : straight.run.curve) {
    if (p.progress.rate > straight.run.curve[best - 1].progress.rate) best = p.cycle;
  }
  EXPECT_EQ(straight.run.selected_cycle, best);
  const rl::NetFile file = rl::LoadNetFile(s.out);
  EXPECT_EQ(file.Metadata("selected_cycle"), std::to_string(best));
  // The nets of that cycle: a plain run stopped there has them.
  SkillTrainSettings plain = Tiny("plain", best);
  plain.variant = "2.5";
  ExpectSameNets(file.nets, TrainSkill(KickSkillDef(), plain).nets);
  // Interrupted after every cycle and resumed each time: the same file (the best cycle, wherever
  // it falls, is carried through the checkpoints).
  std::atomic<bool> stop{false};
  rl::TrainingCallbacks callbacks;
  callbacks.stop = &stop;
  callbacks.progress = [&stop](const rl::CurvePoint&) { stop = true; };
  SkillTrainSettings again = s;
  again.out = (dir_ / "again.net").string();
  SkillTrainResult step = TrainSkill(KickSkillDef(), again, callbacks);
  again.resume = true;
  while (step.run.stopped) {
    stop = false;
    step = TrainSkill(KickSkillDef(), again, callbacks);
  }
  EXPECT_EQ(step.run.cycles_done, 4);
  EXPECT_EQ(step.run.selected_cycle, best);
  ExpectSameNets(rl::LoadNetFile(again.out).nets, file.nets);
}

TEST_F(KickDefTest, CheckpointOfOtherSettingsIsRefusedNamingTheFile) {
  TrainSkill(KickSkillDef(), Tiny("a", 1));
  SkillTrainSettings other = Tiny("a", 2);
  other.learning_rate = 0.2;
  other.resume = true;
  try {
    TrainSkill(KickSkillDef(), other);
    ADD_FAILURE() << "resumed with another learning rate";
  } catch (const rl::SettingError& e) {
    EXPECT_NE(std::string(e.what()).find(other.out + ".ckpt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("learning_rate"), std::string::npos) << e.what();
  }
  SkillTrainSettings paper = Tiny("a", 2);
  paper.preset = "paper";
  paper.resume = true;
  EXPECT_THROW(TrainSkill(KickSkillDef(), paper), rl::TrainingRunError);
}

TEST_F(KickDefTest, FreshRunRefusesToOverwriteACheckpointBeforeAnyTraining) {
  const SkillTrainResult first = TrainSkill(KickSkillDef(), Tiny("a", 1));
  const std::string checkpoint = first.settings.checkpoint;
  const rl::NetFile net = rl::LoadNetFile(first.settings.out);
  const rl::TrainerCheckpoint ckpt = rl::LoadCheckpoint(checkpoint);
  int cycles_run = 0;
  rl::TrainingCallbacks callbacks;
  callbacks.progress = [&cycles_run](const rl::CurvePoint&) { ++cycles_run; };
  SkillTrainSettings again = Tiny("a", 2);
  again.seed = 2;  // another run altogether: it must not replace the first one's files
  try {
    TrainSkill(KickSkillDef(), again, callbacks);
    ADD_FAILURE() << "a fresh run overwrote " << checkpoint;
  } catch (const rl::FileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(checkpoint + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
  EXPECT_EQ(cycles_run, 0);
  // Both files are exactly as the first run left them.
  EXPECT_EQ(rl::EncodeNetFile(rl::LoadNetFile(first.settings.out)), rl::EncodeNetFile(net));
  EXPECT_EQ(rl::EncodeCheckpoint(rl::LoadCheckpoint(checkpoint)), rl::EncodeCheckpoint(ckpt));
  // Removing the checkpoint (or resuming it) is the way on.
  fs::remove(checkpoint);
  EXPECT_EQ(TrainSkill(KickSkillDef(), again).run.cycles_done, 2);
}

TEST_F(KickDefTest, EncodingReachesTheMdp) {
  SkillTrainSettings s = Tiny("k4", 1);
  s.encoding = "K4";
  const SkillTrainResult r = TrainSkill(KickSkillDef(), s);
  EXPECT_EQ(r.nets.size(), static_cast<size_t>(KickMdp::kK4Sectors));
  EXPECT_EQ(rl::LoadNetFile(r.settings.out).Metadata("encoding"), "K4");
}

TEST_F(KickDefTest, UnreachableClassAndUnknownVariantAreErrors) {
  SkillTrainSettings s = Tiny("x", 1);
  s.variant = "3.0";
  s.preset = "paper";
  EXPECT_THROW(TrainSkill(KickSkillDef(), s), SkillError);
  s.variant = "1.7";
  EXPECT_THROW(TrainSkill(KickSkillDef(), s), SkillError);
}

TEST_F(KickDefTest, SettingsTableDrivesFlagsMetadataAndTheResumeCommand) {
  SkillTrainSettings s = Tiny("t", 3);
  const rl::SettingsTable<SkillTrainSettings> table = SkillTable(KickSkillDef(), s);
  const std::string command = rl::SettingsCommandLine("train-kick", table, s, "--resume");
  for (const char* flag : {"--class 1.0", "--encoding K5", "--eval-states 20", "--timeout-target 1",
                           "--trials 50", "--cycles 3", "--trainer rtdp", "--hidden 20"}) {
    EXPECT_NE(command.find(flag), std::string::npos) << flag << " missing in " << command;
  }
  EXPECT_EQ(command.substr(command.size() - 9), " --resume");
  EXPECT_THROW(rl::FindSetting(table, "encoding").set(&s, "K3"), rl::SettingError);
  EXPECT_THROW(rl::FindSetting(table, "variant").set(&s, "1.7"), rl::SettingError);
  rl::FindSetting(table, "learning_rate").set(&s, "0.125");
  EXPECT_EQ(s.learning_rate, 0.125);
}

TEST_F(KickDefTest, BenchmarkPairsLearnedAndBaselineWithMcNemar) {
  WriteNet(0, "v19", "v19");
  const SkillBenchReport report = RunSkillBenchmark(KickSkillDef(), Small());
  ASSERT_EQ(report.rows.size(), 2u);
  EXPECT_TRUE(report.notes.empty());
  EXPECT_EQ(report.rows[0].policy, "learned");
  EXPECT_EQ(report.rows[1].policy, "baseline");
  EXPECT_TRUE(report.rows[0].p_mcnemar.has_value());
  EXPECT_FALSE(report.rows[1].p_mcnemar.has_value());
  const std::string json = report::RowJson(ResultRow(report.rows[0])).dump();
  EXPECT_EQ(json.rfind("{\"task\":\"kick-1.0\",\"policy\":\"learned\",\"preset\":\"v19\",\"n\":20,"
                       "\"successes\":",
                       0),
            0u)
      << json;
  EXPECT_NE(json.find("\"rate_observed\":"), std::string::npos);
  EXPECT_LT(json.find("\"mean_cycles\":"), json.find("\"p_mcnemar\":"));
  for (const SkillBenchRow& r : report.rows) {
    EXPECT_EQ(r.summary.n, 20);
    EXPECT_LE(r.summary.ci95.lo, r.summary.rate);
    EXPECT_GE(r.summary.ci95.hi, r.summary.rate);
  }
  // Another held-out set gives other episodes (same n).
  SkillBenchSettings fresh = Small();
  fresh.test_set = 7;
  fresh.episodes = 200;
  SkillBenchSettings usual = Small();
  usual.episodes = 200;
  EXPECT_NE(RunSkillBenchmark(KickSkillDef(), fresh).rows[1].summary.mean_steps,
            RunSkillBenchmark(KickSkillDef(), usual).rows[1].summary.mean_steps);
}

TEST_F(KickDefTest, MismatchedOrMissingNetsAreErrorsNamingTheFile) {
  const std::string path = WriteNet(0, "paper", "v19");  // v19 physics under paper's name
  SkillBenchSettings s = Small();
  s.presets = {"paper"};
  try {
    RunSkillBenchmark(KickSkillDef(), s);
    ADD_FAILURE() << "mismatched net accepted";
  } catch (const SkillError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("physics"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadSkillNetFile(path, sim::LoadPreset("v19"), "kick-2.0"), SkillError);
  s = Small();
  const std::string missing = SkillNetPath(dir_.string(), "kick-1.0", "v19");
  try {
    RunSkillBenchmark(KickSkillDef(), s);
    ADD_FAILURE() << "missing net accepted";
  } catch (const SkillError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  s.allow_missing = true;
  const SkillBenchReport report = RunSkillBenchmark(KickSkillDef(), s);
  ASSERT_EQ(report.rows.size(), 1u);
  EXPECT_EQ(report.rows[0].policy, "baseline");
  ASSERT_EQ(report.notes.size(), 1u);
  s.variants = {"3.0"};
  s.presets = {"paper"};
  const SkillBenchReport skipped = RunSkillBenchmark(KickSkillDef(), s);
  EXPECT_TRUE(skipped.rows.empty());
  ASSERT_EQ(skipped.notes.size(), 1u);
  EXPECT_NE(skipped.notes[0].find("kick-3.0"), std::string::npos);
}

TEST_F(KickDefTest, DecideRowsTimeTheShippedNets) {
  SkillBenchSettings s;
  s.variants = {"2.5"};
  s.presets = {"v19"};
  std::vector<std::string> notes;
  const std::vector<DecideRow> rows = RunDecideBenchmark(KickSkillDef(), s, 0.01, &notes);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].task, "decide-kick-2.5");
  EXPECT_EQ(rows[0].threads, 1);
  EXPECT_GT(rows[0].decisions, 0);
  EXPECT_GT(rows[0].decisions_per_s, 0.0);
  EXPECT_EQ(report::RowJson(ResultRow(rows[0]))
                .dump()
                .rfind("{\"task\":\"decide-kick-2.5\",\"preset\":", 0),
            0u);
  // No net: nothing to time (a note with allow_missing).
  s.nets_dir = dir_.string();
  s.allow_missing = true;
  EXPECT_TRUE(RunDecideBenchmark(KickSkillDef(), s, 0.01, &notes).empty());
  EXPECT_FALSE(notes.empty());
}

TEST_F(KickDefTest, TrainBenchmarkIsThreadIndependentAndCleansUp) {
  TrainBenchSettings s;
  s.variants = {"1.0"};
  s.target = 0.5;
  s.max_cycles = 1;
  s.threads = 1;
  const std::vector<TrainBenchRow> one = RunTrainBenchmark(KickSkillDef(), s);
  s.threads = 2;
  const std::vector<TrainBenchRow> two = RunTrainBenchmark(KickSkillDef(), s);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(one.size(), 2u);  // the class and the total
  EXPECT_EQ(one[0].task, "train-kick-1.0");
  EXPECT_EQ(one[1].task, "train-kick-all");
  EXPECT_EQ(one[0].cycles, two[0].cycles);
  EXPECT_EQ(one[0].updates, two[0].updates);
  EXPECT_EQ(one[0].progress, two[0].progress);
  EXPECT_TRUE(one[0].reached);
  const std::string json = report::RowJson(ResultRow(one[0])).dump();
  EXPECT_EQ(json.rfind("{\"task\":\"train-kick-1.0\",\"preset\":\"v19\",\"threads\":1,", 0), 0u)
      << json;
  s.scratch_dir = (dir_ / "scratch").string();
  RunTrainBenchmark(KickSkillDef(), s);
  EXPECT_TRUE(fs::exists(dir_ / "scratch" / "kick-1.0-v19.net"));
  s.max_cycles = 0;
  EXPECT_THROW(RunTrainBenchmark(KickSkillDef(), s), SkillError);
}

}  // namespace
}  // namespace stormer::skills
