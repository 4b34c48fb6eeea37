// End-to-end tests that no run of a tool can destroy a file (issue "Reliability, round two";
// libio/output_claim.h, libio/atomic_file.h): every tool refuses, before any work and with one
// line, two outputs that are the same file, an output that is a folder, a device, a named pipe or
// in a missing folder, and a second run on files another run holds; every trainer's printed
// resume command runs and ends where an uninterrupted run ends; an interrupted writer leaves the
// old file and no temporary or lock file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "librl/net_file.h"
#include "tests/apps/tool_process.h"

namespace stormer::apps::testing {
namespace {

namespace fs = std::filesystem;

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The file type bits of `path` (lstat), 0 if absent.
unsigned TypeOf(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 ? (st.st_mode & S_IFMT) : 0u;
}

// Names in `dir` that a run must not leave behind: temporary and lock files.
std::vector<std::string> Leftovers(const ScratchDir& dir) {
  std::vector<std::string> left;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos || name.find(".lock") != std::string::npos) {
      left.push_back(name);
    }
  }
  return left;
}

// Runs a tool that must refuse its input: exit 2, one line on stderr containing `mention`, no
// progress line on stdout (refused before any work).
void ExpectRefused(const ScratchDir& dir, const std::vector<std::string>& argv,
                   const std::string& mention, bool another_run_holds_files = false) {
  ToolProcess p(argv, dir.File("run.out"), dir.File("run.err"));
  const ExitStatus status = p.Wait(120.0);
  std::string command;
  for (const std::string& a : argv) command += a + " ";
  EXPECT_TRUE(status.exited && status.code == 2) << command << "\n" << p.Stderr();
  const std::string err = p.Stderr();
  EXPECT_EQ(err.find('\n'), err.size() - 1) << command << ": not one line:\n" << err;
  EXPECT_NE(err.find(mention), std::string::npos) << command << "\n" << err;
  for (const char* progress : {"cycle 1/", "scoring ", "situations collected", "demo: preset"}) {
    EXPECT_EQ(p.Stdout().find(progress), std::string::npos)
        << command << ": work was done before the refusal:\n"
        << p.Stdout();
  }
  if (!another_run_holds_files) {
    EXPECT_TRUE(Leftovers(dir).empty()) << command << ": left " << Leftovers(dir)[0];
  }
}

// The quick runs of each trainer, writing `out` (and, from it, the other outputs).
std::vector<std::string> KickRun(const std::string& out, int cycles) {
  return {ToolPath("train-kick"),
          "--class",
          "1.0",
          "--cycles",
          std::to_string(cycles),
          "--trials",
          "20",
          "--eval-states",
          "20",
          "--threads",
          "1",
          "--out",
          out};
}
std::vector<std::string> AttackRun(const std::string& tool, const std::string& out, int episodes) {
  return {ToolPath(tool),
          "--episodes",
          std::to_string(episodes),
          "--eval-every",
          "50",
          "--batch",
          "10",
          "--eval-episodes",
          "10",
          "--threads",
          "1",
          "--out",
          out};
}

std::vector<std::string> With(std::vector<std::string> argv, const std::vector<std::string>& more) {
  argv.insert(argv.end(), more.begin(), more.end());
  return argv;
}

TEST(OutputSafetyTest, TwoOutputsThatAreTheSameFileAreRefusedAndTheFileKept) {
  const ScratchDir dir;
  const std::string net = dir.File("a.net");
  WriteTextFile(net, "hours of training");
  fs::create_symlink(net, dir.File("link.net"));
  const std::string same = dir.path().string() + "/./a.net";
  ExpectRefused(dir, With(QuickSkillRun(net, 1), {"--curve-csv", same}),
                "--out and --curve-csv are the same file");
  ExpectRefused(dir, With(KickRun(net, 1), {"--checkpoint", dir.File("link.net")}),
                "--out and --checkpoint are the same file");
  ExpectRefused(dir, With(AttackRun("train-2v1", net, 50), {"--curve-csv", net}),
                "--out and --curve-csv are the same file");
  ExpectRefused(dir, With(AttackRun("train-2v2", net, 50), {"--curve-svg", dir.File("link.net")}),
                "--out and --curve-svg are the same file");
  // An output derived from another: --out x.csv makes the curve x.csv too.
  ExpectRefused(dir, AttackRun("train-2v1", dir.File("x.csv"), 50),
                "--out and --curve-csv are the same file");
  EXPECT_EQ(ReadText(net), "hours of training");
}

TEST(OutputSafetyTest, FoldersPipesDevicesAndMissingFoldersAreRefusedAndNeverReplaced) {
  const ScratchDir dir;
  fs::create_directory(dir.File("folder.out"));
  ASSERT_EQ(::mkfifo(dir.File("fifo.out").c_str(), 0600), 0);
  std::vector<std::pair<std::string, std::string>> bad = {
      {dir.File("folder.out"), "is a directory"},
      {dir.File("fifo.out"), "is a named pipe (FIFO)"},
      {dir.File("missing/x.out"), "' does not exist"}};
  // A device of our own (/dev/null's numbers), so that a broken tool could never replace the
  // system's /dev/null.
  if (::mknod(dir.File("dev.out").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
    bad.emplace_back(dir.File("dev.out"), "is a character device");
  } else {
    std::printf("(no device case: mknod is not allowed here)\n");
  }
  for (const auto& [path, mention] : bad) {
    ExpectRefused(dir, {ToolPath("demo"), "--out", path}, mention);
    ExpectRefused(dir, {ToolPath("train-ppq"), "--situations", "10", "--out", path}, mention);
    ExpectRefused(dir, QuickSkillRun(path, 1), mention);
    ExpectRefused(dir, With(AttackRun("train-2v1", dir.File("ok.net"), 50), {"--checkpoint", path}),
                  mention);
  }
  EXPECT_EQ(TypeOf(dir.File("folder.out")), static_cast<unsigned>(S_IFDIR));
  EXPECT_EQ(TypeOf(dir.File("fifo.out")), static_cast<unsigned>(S_IFIFO));
  if (fs::exists(dir.File("dev.out"))) {
    EXPECT_EQ(TypeOf(dir.File("dev.out")), static_cast<unsigned>(S_IFCHR));
  }
  // One of the benchmark's logs is a pipe: refused before the first evaluation.
  fs::create_directory(dir.File("rcg"));
  ASSERT_EQ(::mkfifo(dir.File("rcg/2v1-ppq-0.rcg").c_str(), 0600), 0);
  ExpectRefused(
      dir,
      {ToolPath("benchmark"), "--tasks", "2v1", "--episodes", "2", "--rcg-dir", dir.File("rcg")},
      "2v1-ppq-0.rcg: is a named pipe (FIFO)");
}

TEST(OutputSafetyTest, ASecondRunOnFilesAnotherRunHoldsIsRefusedNamingIt) {
  const ScratchDir dir;
  const std::string net = dir.File("a.net");
  ToolProcess first(QuickSkillRun(net, 100000), dir.File("first.out"), dir.File("first.err"));
  ASSERT_TRUE(first.WaitForOutput("cycle 1/")) << first.Stderr();
  const std::string holder = "process " + std::to_string(first.pid());
  ExpectRefused(dir, QuickSkillRun(net, 1), holder, true);  // the same --out
  ExpectRefused(dir, With(QuickSkillRun(dir.File("b.net"), 1), {"--checkpoint", net + ".ckpt"}),
                holder,
                true);  // another --out, the same checkpoint
  ExpectRefused(
      dir, With(AttackRun("train-2v1", dir.File("c.net"), 50), {"--curve-csv", dir.File("a.csv")}),
      holder, true);  // its curve
  first.Kill(SIGINT);
  const ExitStatus status = first.Wait();
  EXPECT_TRUE(status.exited && status.code == 130) << first.Stderr();
  EXPECT_EQ(rl::LoadNetFile(net).Metadata("status"), "interrupted");
  EXPECT_TRUE(Leftovers(dir).empty());
  // The attack trainers too, on their checkpoint.
  ToolProcess attack(AttackRun("train-2v1", dir.File("t.net"), 100000), dir.File("t.out"),
                     dir.File("t.err"));
  ASSERT_TRUE(attack.WaitForOutput("episodes 50/")) << attack.Stderr();
  ExpectRefused(
      dir,
      With(AttackRun("train-2v2", dir.File("u.net"), 50), {"--checkpoint", dir.File("t.ckpt")}),
      "process " + std::to_string(attack.pid()), true);
  attack.Kill(SIGINT);
  EXPECT_EQ(attack.Wait().code, 130) << attack.Stderr();
  EXPECT_TRUE(Leftovers(dir).empty());
}

// Interrupts `argv` (writing `net`) after its first progress line, runs the resume command it
// printed and expects the net file of the uninterrupted run at `reference`.
void InterruptAndResume(const ScratchDir& dir, const std::vector<std::string>& argv,
                        const std::string& net, const std::string& progress,
                        const std::string& reference, bool has_wall_time) {
  ToolProcess p(argv, net + ".out", net + ".err");
  ASSERT_TRUE(p.WaitForOutput(progress)) << p.Stderr();
  p.Kill(SIGINT);
  const ExitStatus status = p.Wait();
  ASSERT_TRUE(status.exited && status.code == 130) << p.Stdout() << p.Stderr();
  const std::string command = ResumeCommand(p.Stdout());
  ASSERT_FALSE(command.empty()) << p.Stdout();
  EXPECT_NE(command.find(" --resume"), std::string::npos) << command;
  ToolProcess resumed(
      {"/bin/sh", "-c", "cd " + dir.path().string() + " && exec " + ToolPath(command)},
      net + ".resume.out", net + ".resume.err");
  const ExitStatus r = resumed.Wait();
  ASSERT_TRUE(r.exited && r.code == 0) << command << "\n" << resumed.Stderr();
  if (has_wall_time) {
    ExpectSameNetFileButWallTime(reference, net);
  } else {
    EXPECT_EQ(ReadText(net), ReadText(reference)) << command;
  }
  EXPECT_TRUE(Leftovers(dir).empty());
}

TEST(OutputSafetyTest, ThePrintedResumeCommandOfEveryTrainerRunsToTheUninterruptedNet) {
  // (train-skill: tests/apps/train_resume_test.cc.)
  const ScratchDir dir;
  RunTool(KickRun(dir.File("kick-ref.net"), 60), dir.File("kick-ref"));
  InterruptAndResume(dir, KickRun(dir.File("kick.net"), 60), dir.File("kick.net"), "cycle 1/",
                     dir.File("kick-ref.net"), /*has_wall_time=*/true);
  for (const std::string tool : {"train-2v1", "train-2v2"}) {
    const std::string ref = dir.File(tool + "-ref.net");
    RunTool(AttackRun(tool, ref, 400), ref);
    InterruptAndResume(dir, AttackRun(tool, dir.File(tool + ".net"), 400), dir.File(tool + ".net"),
                       "episodes 50/", ref, /*has_wall_time=*/false);
  }
}

// The benchmark writes files only where asked: run in an empty folder without --rcg-dir (it used
// to make rcg/ in whatever folder the user stood in), it leaves the folder empty.
TEST(OutputSafetyTest, TheBenchmarkWritesNoFileUnlessAsked) {
  const ScratchDir dir;
  const std::string folder = dir.File("cwd");
  std::filesystem::create_directories(folder);
  RunTool({"/bin/sh", "-c",
           "cd '" + folder + "' && exec '" + ToolPath("benchmark") +
               "' --tactics --tasks 2v1 --episodes 3 --threads 1"},
          dir.File("bench"));
  EXPECT_TRUE(std::filesystem::is_empty(folder));
}

TEST(OutputSafetyTest, AnInterruptedDemoLeavesTheOldLogAndNoTemporaryFile) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const ScratchDir dir;
    const std::string log = dir.File("demo.rcg");
    WriteTextFile(log, "the old log");
    CreationWatch watch(dir.path().string());
    ToolProcess p({ToolPath("demo"), "--cycles", "10000000", "--out", log}, dir.File("d.out"),
                  dir.File("d.err"));
    // Wait until the log's temporary file exists: the writer is writing.
    bool writing = false;
    for (int i = 0; i < 3000 && !writing && !p.Done(); ++i) {
      for (const std::string& name : watch.Next(10)) {
        writing = writing || name.find("demo.rcg.tmp.") == 0;
      }
    }
    ASSERT_TRUE(writing) << p.Stderr();
    p.Kill(sig);
    const ExitStatus status = p.Wait();
    EXPECT_EQ(status.signal, sig) << status.code << p.Stderr();
    EXPECT_EQ(ReadText(log), "the old log");
    EXPECT_TRUE(Leftovers(dir).empty()) << "signal " << sig << ": left " << Leftovers(dir)[0];
  }
}

}  // namespace
}  // namespace stormer::apps::testing
