// Tests of skills/kick/kick_trainer.cc and learning_curve.cc on a tiny configuration (class 1.0,
// 50 trials per cycle, 20 progress states): resume identity, refusal of foreign checkpoints,
// net-file contents, atomic outputs, the stop flag, thread-count independence.
#include "skills/kick/kick_trainer.h"

#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "librl/binary_io.h"
#include "librl/checkpoint.h"
#include "librl/net_file.h"
#include "libsim/params.h"

namespace stormer::skills {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class KickTrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("stormer_kick_trainer_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The tiny configuration writing into dir_/name.net.
  KickTrainSettings Tiny(const std::string& name, int cycles = 2) const {
    KickTrainSettings s;
    s.speed_class = 0;
    s.cycles = cycles;
    s.trials_per_cycle = 50;
    s.eval_states = 20;
    s.out = (dir_ / (name + ".net")).string();
    return s;
  }

  // Every file name in dir_.
  std::vector<std::string> Files() const {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
      names.push_back(e.path().filename().string());
    }
    return names;
  }

  fs::path dir_;
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A curve CSV without its timing columns (seconds, cycle_seconds).
std::string WithoutTiming(const std::string& csv) {
  std::stringstream in(csv);
  std::string line;
  std::string out;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    int i = 0;
    while (std::getline(fields, field, ',')) {
      if (i != 2 && i != 3) out += field + ",";
      ++i;
    }
    out += "\n";
  }
  return out;
}

void ExpectSameNets(const std::vector<rl::Net>& a, const std::vector<rl::Net>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i].params() == b[i].params()) << "net " << i;
    EXPECT_TRUE(a[i] == b[i]) << "net " << i;
  }
}

TEST_F(KickTrainerTest, ResumedRunEqualsUninterruptedRunBitForBit) {
  const KickTrainResult straight = TrainKick(Tiny("straight", 4));
  EXPECT_FALSE(straight.stopped);
  EXPECT_EQ(straight.cycles_done, 4);
  ASSERT_EQ(straight.curve.size(), 4u);

  // 2 cycles, stop, then resume to 4.
  std::atomic<bool> stop{false};
  KickTrainCallbacks callbacks;
  callbacks.stop = &stop;
  callbacks.progress = [&stop](const KickCurvePoint& p) {
    if (p.cycle == 2) stop = true;
  };
  const KickTrainResult first = TrainKick(Tiny("resumed", 4), callbacks);
  EXPECT_TRUE(first.stopped);
  EXPECT_EQ(first.cycles_done, 2);
  KickTrainSettings again = Tiny("resumed", 4);
  again.resume = true;
  const KickTrainResult second = TrainKick(again);
  EXPECT_TRUE(second.resumed);
  EXPECT_FALSE(second.stopped);
  EXPECT_EQ(second.cycles_done, 4);
  EXPECT_EQ(second.updates, straight.updates);

  ExpectSameNets(second.nets, straight.nets);
  ExpectSameNets(rl::LoadNetFile(second.settings.out).nets,
                 rl::LoadNetFile(straight.settings.out).nets);
  EXPECT_TRUE(SameCurveIgnoringTiming(second.curve, straight.curve));
  EXPECT_EQ(WithoutTiming(ReadText(second.settings.curve_csv)),
            WithoutTiming(ReadText(straight.settings.curve_csv)));
  // Training changed the weights.
  const KickMdp mdp(sim::LoadPreset("v19"), KickTrainMdpSettings(Tiny("x")));
  EXPECT_FALSE(straight.nets[0] == MakeKickNets(mdp, 20, 0.5, 1)[0]);
}

TEST_F(KickTrainerTest, WeightsDoNotDependOnThreadCount) {
  const int saved = omp_get_max_threads();
  KickTrainSettings one = Tiny("one");
  one.threads = 1;
  KickTrainSettings two = Tiny("two");
  two.threads = 2;
  const KickTrainResult a = TrainKick(one);
  const KickTrainResult b = TrainKick(two);
  omp_set_num_threads(saved);
  ExpectSameNets(a.nets, b.nets);
  EXPECT_TRUE(SameCurveIgnoringTiming(a.curve, b.curve));
}

TEST_F(KickTrainerTest, EvaluationDoesNotPerturbTraining) {
  KickTrainSettings few = Tiny("few");
  few.eval_states = 1;
  ExpectSameNets(TrainKick(few).nets, TrainKick(Tiny("many")).nets);
}

TEST_F(KickTrainerTest, CheckpointFromOtherSettingsOrPhysicsIsRefused) {
  const KickTrainResult base = TrainKick(Tiny("run", 1));
  const std::string ckpt = base.settings.checkpoint;
  const auto expect_refused = [&](KickTrainSettings s, const std::string& what) {
    s.resume = true;
    try {
      TrainKick(s);
      ADD_FAILURE() << "resume with other " << what << " was accepted";
    } catch (const KickTrainError& e) {
      EXPECT_NE(std::string(e.what()).find(ckpt), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  KickTrainSettings s = Tiny("run", 2);
  s.seed = 2;
  expect_refused(s, "seed");
  s = Tiny("run", 2);
  s.trials_per_cycle = 60;
  expect_refused(s, "trials_per_cycle");
  s = Tiny("run", 2);
  s.learning_rate = 0.1;
  expect_refused(s, "learning_rate");
  s = Tiny("run", 2);
  s.preset = "paper";
  expect_refused(s, "physics");
  // The same class under another name of the same checkpoint: refused by task.
  s = Tiny("run", 2);
  s.speed_class = 1;
  expect_refused(s, "task");

  // A corrupt checkpoint is a FileError naming it.
  std::string bytes = rl::ReadFileBytes(ckpt);
  bytes[bytes.size() / 2] ^= 0x5A;
  rl::WriteFileAtomic(ckpt, bytes);
  s = Tiny("run", 2);
  s.resume = true;
  try {
    TrainKick(s);
    ADD_FAILURE() << "corrupt checkpoint accepted";
  } catch (const rl::FileError& e) {
    EXPECT_EQ(e.file(), ckpt);
  }
  // A missing one too.
  s = Tiny("nothing", 2);
  s.resume = true;
  EXPECT_THROW(TrainKick(s), rl::FileError);
}

TEST_F(KickTrainerTest, WritesNetFileCurveAndPlotAtomically) {
  const KickTrainResult r = TrainKick(Tiny("kick"));
  const rl::NetFile file = rl::LoadNetFile(r.settings.out);
  const sim::Params params = sim::LoadPreset("v19");
  const KickMdp mdp(params, KickTrainMdpSettings(r.settings));
  EXPECT_EQ(file.feature_names, mdp.FeatureNames());
  EXPECT_EQ(file.params_hash, sim::ParamsHash(params));
  ExpectSameNets(file.nets, r.nets);
  EXPECT_EQ(file.Metadata("task"), "kick-1.0");
  EXPECT_EQ(file.Metadata("preset"), "v19");
  EXPECT_EQ(file.Metadata("seed"), "1");
  EXPECT_EQ(file.Metadata("cycles"), "2");
  EXPECT_EQ(file.Metadata("updates"), std::to_string(r.updates));
  EXPECT_EQ(file.Metadata("trials_per_cycle"), "50");
  EXPECT_EQ(file.Metadata("learning_rate"), "0.3");
  EXPECT_EQ(file.Metadata("encoding"), "K5");
  EXPECT_EQ(file.Metadata("status"), "complete");
  EXPECT_NE(file.Metadata("final_progress_success"), "");
  EXPECT_NE(file.Metadata("wall_seconds"), "");
  EXPECT_NE(file.Metadata("stormer_version"), "");
  // Input scaling: positions x1, velocities x0.5, the angle x 1/pi.
  const Eigen::VectorXd& scale = file.nets[0].input_scale_pos();
  ASSERT_EQ(scale.size(), 5);
  EXPECT_EQ(scale[0], 1.0);
  EXPECT_EQ(scale[2], 0.5);
  EXPECT_DOUBLE_EQ(scale[4], 1.0 / 3.141592653589793);

  // Default paths derived from out; nothing temporary left behind.
  EXPECT_EQ(r.settings.checkpoint, (dir_ / "kick.net.ckpt").string());
  EXPECT_EQ(r.settings.curve_csv, (dir_ / "kick.csv").string());
  EXPECT_EQ(r.settings.curve_svg, (dir_ / "kick.svg").string());
  std::vector<std::string> files = Files();
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"kick.csv", "kick.net", "kick.net.ckpt", "kick.svg"}));

  const std::vector<KickCurvePoint> csv =
      ParseKickCurveCsv(ReadText(r.settings.curve_csv), r.settings.curve_csv);
  ASSERT_EQ(csv.size(), 2u);
  EXPECT_EQ(csv[1].cycle, 2);
  EXPECT_EQ(csv[1].updates, r.updates);
  EXPECT_EQ(csv[1].n, 20);
  const std::string svg = ReadText(r.settings.curve_svg);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("kick-1.0 (v19): success on held-out starts vs updates"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);

  // The checkpoint carries the curve exactly.
  const rl::TrainerCheckpoint ckpt = rl::LoadCheckpoint(r.settings.checkpoint);
  EXPECT_EQ(ckpt.params_hash, sim::ParamsHash(params));
  std::string curve_text;
  for (const auto& [k, v] : ckpt.metadata) {
    if (k == "curve") curve_text = v;
  }
  EXPECT_EQ(ParseKickCurveCsv(curve_text, "ckpt"), r.curve);
}

TEST_F(KickTrainerTest, StopFlagEndsTheRunAfterOneCycle) {
  std::atomic<bool> stop{true};
  KickTrainCallbacks callbacks;
  callbacks.stop = &stop;
  int calls = 0;
  callbacks.progress = [&calls](const KickCurvePoint&) { ++calls; };
  const KickTrainResult r = TrainKick(Tiny("stopped", 5), callbacks);
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.cycles_done, 1);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(rl::LoadNetFile(r.settings.out).Metadata("status"), "interrupted");
  EXPECT_TRUE(fs::exists(r.settings.checkpoint));
  EXPECT_TRUE(fs::exists(r.settings.curve_svg));
}

TEST(KickCurveTest, ExactCsvRoundTripsAndTimingIsIgnoredInComparisons) {
  KickCurvePoint p;
  p.cycle = 3;
  p.updates = 12345;
  p.seconds = 1.0 / 3.0;
  p.cycle_seconds = 0.1;
  p.n = 300;
  p.successes = 274;
  p.successes_observed = 260;
  p.success_rate = 274.0 / 300.0;
  p.ci_low = 0.876543210123;
  p.ci_high = 0.94;
  p.mean_kicks = 3.4 + 1e-12;
  p.train_success = 0.71;
  const std::vector<KickCurvePoint> curve = {p, p};
  EXPECT_EQ(ParseKickCurveCsv(KickCurveCsv(curve, true), "x"), curve);
  std::vector<KickCurvePoint> other = curve;
  other[1].seconds = 99.0;
  other[1].cycle_seconds = 9.0;
  EXPECT_TRUE(SameCurveIgnoringTiming(curve, other));
  other[1].successes = 1;
  EXPECT_FALSE(SameCurveIgnoringTiming(curve, other));
  EXPECT_THROW(ParseKickCurveCsv("bad header\n", "x"), rl::FileError);
  EXPECT_THROW(ParseKickCurveCsv(KickCurveCsv({}) + "1,2,3\n", "x"), rl::FileError);
}

TEST(KickTrainSettingsTest, ParsesSpeedClasses) {
  EXPECT_EQ(ParseKickSpeedClass("1.0"), 0);
  EXPECT_EQ(ParseKickSpeedClass("2.0"), 1);
  EXPECT_EQ(ParseKickSpeedClass("2.5"), 2);
  EXPECT_EQ(ParseKickSpeedClass("2.50"), 2);
  EXPECT_EQ(ParseKickSpeedClass("3.0"), 3);
  EXPECT_EQ(ParseKickSpeedClass("0"), 0);
  EXPECT_EQ(ParseKickSpeedClass("3"), 3);
  EXPECT_EQ(ParseKickSpeedClass("4"), std::nullopt);
  EXPECT_EQ(ParseKickSpeedClass("2.2"), std::nullopt);
  EXPECT_EQ(ParseKickSpeedClass("-1"), std::nullopt);
  EXPECT_EQ(ParseKickSpeedClass("2.5x"), std::nullopt);
  EXPECT_EQ(ParseKickSpeedClass(""), std::nullopt);
}

TEST(KickTrainSettingsTest, ResolvesDefaultsAndRejectsBadValues) {
  KickTrainSettings s;
  const KickTrainSettings r = ResolveKickTrainSettings(s);
  EXPECT_EQ(r.out, "kick-2.5-v19.net");
  EXPECT_EQ(r.checkpoint, "kick-2.5-v19.net.ckpt");
  EXPECT_EQ(r.curve_csv, "kick-2.5-v19.csv");
  EXPECT_EQ(r.curve_svg, "kick-2.5-v19.svg");
  s.preset = "/some/dir/old.conf";
  EXPECT_EQ(ResolveKickTrainSettings(s).out, "kick-2.5-old.net");
  s = KickTrainSettings{};
  s.cycles = 0;
  EXPECT_THROW(ResolveKickTrainSettings(s), KickTrainError);
  s = KickTrainSettings{};
  s.speed_class = 4;
  EXPECT_THROW(ResolveKickTrainSettings(s), KickTrainError);
  s = KickTrainSettings{};
  s.out = "a.net";
  s.curve_csv = "a.net";
  EXPECT_THROW(ResolveKickTrainSettings(s), KickTrainError);
  s = KickTrainSettings{};
  s.timeout_target = 1.5;
  EXPECT_THROW(ResolveKickTrainSettings(s), KickTrainError);
  s.timeout_target = std::nan("");
  EXPECT_THROW(ResolveKickTrainSettings(s), KickTrainError);
  s.timeout_target = -1.0;  // off
  EXPECT_NO_THROW(ResolveKickTrainSettings(s));
  // ball_speed_max 2.7 under paper: the 3.0 class cannot be trained.
  s = KickTrainSettings{};
  s.speed_class = 3;
  s.preset = "paper";
  EXPECT_THROW(TrainKick(s), KickTrainError);
  EXPECT_FALSE(KickClassFeasible(sim::LoadPreset("paper"), 3));
  EXPECT_TRUE(KickClassFeasible(sim::LoadPreset("v19"), 3));
  // A bad preset is a ParamsError.
  s = KickTrainSettings{};
  s.preset = "no-such-preset";
  EXPECT_THROW(TrainKick(s), sim::ParamsError);
}

TEST(KickTrainSettingsTest, InputScalesFollowTheFeatureNames) {
  const sim::Params params = sim::LoadPreset("v19");
  KickMdpSettings m;
  EXPECT_EQ(KickInputScales(KickMdp(params, m)),
            (std::vector<double>{1.0, 1.0, 0.5, 0.5, 1.0 / 3.141592653589793}));
  m.encoding = KickEncoding::kK4;
  EXPECT_EQ(KickInputScales(KickMdp(params, m)), (std::vector<double>{1.0, 1.0, 0.5, 0.5}));
}

}  // namespace
}  // namespace stormer::skills
