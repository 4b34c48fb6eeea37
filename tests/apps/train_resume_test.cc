// End-to-end tests of interrupted training runs through the built train-skill (README
// "train-skill", librl/training_run.h): Ctrl-C (SIGINT) at any moment, then the resume command
// the tool prints, ends with the net file an uninterrupted run writes; SIGKILL at any moment, in
// particular while a checkpoint, the net file or the curve is being written, leaves every file
// either absent or complete (it loads), never torn, and resuming from what is there again ends
// with that net; and a fresh run refuses to overwrite an existing checkpoint.
//
// Net files are compared byte for byte except for the value of their wall_seconds entry (the
// run's wall time; every other entry, the nets and the physics hash must be equal), learning
// curves ignoring their timing columns. The signals are sent at seeded pseudo-random moments and
// at moments picked by watching the run's files being created; every assertion holds whatever
// moment a signal actually arrives at (a loaded machine delays both sides).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "librl/checkpoint.h"
#include "librl/learning_curve.h"
#include "librl/net_file.h"
#include "tests/apps/tool_process.h"

namespace stormer::apps::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kCycles = 10;

// The cheap run every test repeats: the intercept move, 10 short learning cycles on one thread
// (about 0.5 s on an idle core), writing `out` and beside it out.ckpt, the curve CSV and SVG.
std::vector<std::string> TrainArgs(const std::string& out) { return QuickSkillRun(out, kCycles); }

// The curve CSV beside a net file (out minus ".net" plus ".csv").
std::string CsvOf(const std::string& net) { return net.substr(0, net.size() - 4) + ".csv"; }

class TrainResumeTest : public ::testing::Test {
 protected:
  // The uninterrupted reference run, once for the suite.
  static void SetUpTestSuite() {
    reference_dir_ = fs::temp_directory_path() /
                     ("stormer_apps_" + std::to_string(::getpid()) + "_train_resume_reference");
    fs::remove_all(reference_dir_);
    fs::create_directories(reference_dir_);
    const auto start = std::chrono::steady_clock::now();
    RunTool(TrainArgs(Reference()), (reference_dir_ / "run").string());
    run_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  static void TearDownTestSuite() { fs::remove_all(reference_dir_); }

  static std::string Reference() { return (reference_dir_ / "a.net").string(); }

  // Every file of the run writing `net` is absent or complete: it loads without error.
  static void ExpectAbsentOrComplete(const std::string& net, const std::string& when) {
    std::error_code ec;
    if (fs::exists(net + ".ckpt", ec)) {
      EXPECT_NO_THROW(rl::LoadCheckpoint(net + ".ckpt")) << when;
    }
    if (fs::exists(net, ec)) {
      EXPECT_NO_THROW(rl::LoadNetFile(net)) << when;
    }
    if (fs::exists(CsvOf(net), ec)) {
      EXPECT_NO_THROW(rl::ParseCurveCsv(ReadText(CsvOf(net)), {}, CsvOf(net))) << when;
    }
  }

  // Finishes the run writing `net` from whatever it left: resumed when its checkpoint exists,
  // else started afresh. Expects the reference net and curve, and no temporary file left.
  void FinishAndCompare(const std::string& net, const std::string& when) {
    std::vector<std::string> args = TrainArgs(net);
    if (fs::exists(net + ".ckpt")) args.push_back("--resume");
    RunTool(args, net + ".finish");
    ExpectSameNetFileButWallTime(Reference(), net);
    EXPECT_TRUE(rl::SameCurveIgnoringTiming(
        rl::ParseCurveCsv(ReadText(CsvOf(net)), {}, CsvOf(net)),
        rl::ParseCurveCsv(ReadText(CsvOf(Reference())), {}, "reference")))
        << when;
    for (const fs::directory_entry& e : fs::directory_iterator(fs::path(net).parent_path())) {
      EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos)
          << when << ": left behind " << e.path();
    }
  }

  // After a Ctrl-C: resumes with the printed command (exit 130), or accepts a run that had
  // already finished (exit 0: the signal came during the last cycle or later), or restarts a
  // run the signal ended before the tool handled it (nothing written yet). Then compares.
  void ResumeAfterCtrlC(ToolProcess* p, const ExitStatus& status, const std::string& net,
                        std::map<std::string, int>* outcomes) {
    const std::string when = "SIGINT, then: " + p->Stdout();
    if (status.exited && status.code == 130) {
      (*outcomes)["stopped, resumed"]++;
      EXPECT_EQ(rl::LoadNetFile(net).Metadata("status"), "interrupted") << when;
      ExpectAbsentOrComplete(net, when);
      const std::string command = ResumeCommand(p->Stdout());
      ASSERT_EQ(command.rfind("train-skill ", 0), 0u) << when;
      EXPECT_NE(command.find(" --resume"), std::string::npos) << command;
      ToolProcess resumed({"/bin/sh", "-c", "exec " + ToolPath(command)}, net + ".resume.out",
                          net + ".resume.err");
      const ExitStatus r = resumed.Wait();
      ASSERT_TRUE(r.exited && r.code == 0) << command << "\n" << resumed.Stderr();
      ExpectSameNetFileButWallTime(Reference(), net);
      return;
    }
    if (status.exited && status.code == 0) {
      (*outcomes)["had finished"]++;
      ExpectSameNetFileButWallTime(Reference(), net);
      return;
    }
    ASSERT_EQ(status.signal, SIGINT) << when << p->Stderr();
    (*outcomes)["ended before the handler"]++;
    EXPECT_FALSE(fs::exists(net + ".ckpt")) << when;
    FinishAndCompare(net, when);
  }

  // Runs the training writing dir/name and SIGKILLs it as soon as the `k`-th file whose name
  // starts with `prefix` (relative to the directory) is created; returns whether that file was
  // still there after the kill (the kill landed before its rename: a torn temporary).
  bool KillAtCreation(const ScratchDir& dir, const std::string& net, const std::string& prefix,
                      int k) {
    CreationWatch watch(dir.path().string());
    ToolProcess p(TrainArgs(net), net + ".out", net + ".err");
    int seen = 0;
    std::string victim;
    while (!p.Done() && victim.empty()) {
      for (const std::string& name : watch.Next(20)) {
        if (name.rfind(prefix, 0) == 0 && ++seen == k) {
          p.Kill(SIGKILL);
          victim = dir.File(name);
          break;
        }
      }
    }
    const ExitStatus status = p.Wait();
    EXPECT_TRUE(status.signal == SIGKILL || (status.exited && status.code == 0)) << p.Stderr();
    return !victim.empty() && fs::exists(victim);
  }

  static fs::path reference_dir_;
  static double run_seconds_;
};

fs::path TrainResumeTest::reference_dir_;
double TrainResumeTest::run_seconds_ = 0.0;

TEST_F(TrainResumeTest, ReferenceRunIsComplete) {
  const rl::NetFile a = rl::LoadNetFile(Reference());
  EXPECT_EQ(a.Metadata("status"), "complete");
  EXPECT_EQ(a.Metadata("cycles_done"), std::to_string(kCycles));
  EXPECT_FALSE(a.Metadata("wall_seconds").empty());
  // A second uninterrupted run writes the same bytes but for the wall time.
  const ScratchDir dir;
  RunTool(TrainArgs(dir.File("b.net")), dir.File("b"));
  ExpectSameNetFileButWallTime(Reference(), dir.File("b.net"));
}

TEST_F(TrainResumeTest, CtrlCAfterACycleThenThePrintedResumeCommandGivesTheSameNet) {
  const ScratchDir dir;
  const std::string net = dir.File("x.net");
  ToolProcess p(TrainArgs(net), net + ".out", net + ".err");
  // After the first progress line the handler is installed and most cycles are still to come:
  // the run stops after cycle 1 or 2, whatever the delays.
  ASSERT_TRUE(p.WaitForOutput("cycle 1/")) << p.Stderr();
  p.Kill(SIGINT);
  const ExitStatus status = p.Wait();
  ASSERT_TRUE(status.exited && status.code == 130) << p.Stdout() << p.Stderr();
  EXPECT_NE(p.Stdout().find("stopped after cycle "), std::string::npos) << p.Stdout();
  const rl::NetFile stopped = rl::LoadNetFile(net);
  EXPECT_LT(std::stoi(stopped.Metadata("cycles_done")), kCycles);
  std::map<std::string, int> outcomes;
  ResumeAfterCtrlC(&p, status, net, &outcomes);
  EXPECT_EQ(outcomes["stopped, resumed"], 1);
}

TEST_F(TrainResumeTest, CtrlCAtRandomMomentsThenResumeGivesTheSameNet) {
  uint64_t rng = 20240611;
  std::map<std::string, int> outcomes;
  for (int trial = 0; trial < 4; ++trial) {
    const ScratchDir dir;
    const std::string net = dir.File("x" + std::to_string(trial) + ".net");
    const double delay = Uniform01(&rng) * 1.1 * run_seconds_;
    ToolProcess p(TrainArgs(net), net + ".out", net + ".err");
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    p.Kill(SIGINT);
    const ExitStatus status = p.Wait();
    SCOPED_TRACE("trial " + std::to_string(trial) + ", SIGINT after " + std::to_string(delay) +
                 " s");
    ResumeAfterCtrlC(&p, status, net, &outcomes);
  }
  for (const auto& [what, n] : outcomes) std::printf("  %s: %d\n", what.c_str(), n);
}

TEST_F(TrainResumeTest, SigkillWhileWritingLeavesCompleteFilesAndResumesToTheSameNet) {
  // The k-th creation of the checkpoint's temporary is the k-th checkpoint write (one per
  // cycle); then the final net file and the curve CSV.
  struct Point {
    std::string file;  // the file being written: ckpt, net or csv
    int k;
  };
  const Point points[] = {{"ckpt", 1}, {"ckpt", 4}, {"ckpt", kCycles}, {"net", 1}, {"csv", 1}};
  int torn = 0;
  for (const Point& at : points) {
    const ScratchDir dir;
    const std::string net = dir.File("x.net");
    const std::string prefix = at.file == "ckpt"  ? "x.net.ckpt.tmp."
                               : at.file == "net" ? "x.net.tmp."
                                                  : "x.csv.tmp.";
    const std::string when = "SIGKILL at the creation of " + prefix + " #" + std::to_string(at.k);
    SCOPED_TRACE(when);
    if (KillAtCreation(dir, net, prefix, at.k)) ++torn;
    ExpectAbsentOrComplete(net, when);
    FinishAndCompare(net, when);
  }
  std::printf("  kills that left a torn temporary beside complete files: %d of %zu\n", torn,
              std::size(points));
}

TEST_F(TrainResumeTest, SigkillAtRandomMomentsLeavesCompleteFilesAndResumesToTheSameNet) {
  uint64_t rng = 77;
  for (int trial = 0; trial < 3; ++trial) {
    const ScratchDir dir;
    const std::string net = dir.File("x.net");
    const double delay = Uniform01(&rng) * 1.1 * run_seconds_;
    const std::string when = "SIGKILL after " + std::to_string(delay) + " s";
    SCOPED_TRACE(when);
    {
      ToolProcess p(TrainArgs(net), net + ".out", net + ".err");
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
      p.Kill(SIGKILL);
      p.Wait();
    }
    ExpectAbsentOrComplete(net, when);
    FinishAndCompare(net, when);
  }
}

TEST_F(TrainResumeTest, FreshRunRefusesToOverwriteACheckpoint) {
  const ScratchDir dir;
  const std::string net = dir.File("x.net");
  fs::copy_file(Reference() + ".ckpt", net + ".ckpt");
  ToolProcess p(TrainArgs(net), net + ".out", net + ".err");
  const ExitStatus status = p.Wait();
  EXPECT_TRUE(status.exited && status.code == 2) << p.Stderr();
  const std::string err = p.Stderr();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(net + ".ckpt"), std::string::npos) << err;
  EXPECT_NE(err.find("--resume"), std::string::npos) << err;
  EXPECT_EQ(p.Stdout().find("cycle 1/"), std::string::npos) << "trained before refusing";
  EXPECT_FALSE(fs::exists(net));
  EXPECT_EQ(ReadText(net + ".ckpt"), ReadText(Reference() + ".ckpt"));
  // With --resume the same command continues it (here: nothing left to do but the files).
  std::vector<std::string> args = TrainArgs(net);
  args.push_back("--resume");
  RunTool(args, net + ".resume");
  ExpectSameNetFileButWallTime(Reference(), net);
}

}  // namespace
}  // namespace stormer::apps::testing
