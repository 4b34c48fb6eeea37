// Tests of libio/output_claim.cc: outputs checked up front, the same file under two names
// caught, inputs protected, one run per file (in this process, in another, after a SIGKILL).
#include "libio/output_claim.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "libio/files.h"
#include "tests/libio/io_test_util.h"

namespace stormer::io {
namespace {

using testing::FileType;
using testing::MakeCharDevice;
using testing::ReadText;
using testing::Scratch;
using testing::WriteText;

std::string ClaimError(const std::vector<RunFile>& outputs, const std::vector<RunFile>& inputs = {},
                       const std::vector<RunFolder>& folders = {}) {
  try {
    OutputClaim claim = OutputClaim::Claim(outputs, inputs, folders);
  } catch (const FileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "claimed";
  return "";
}

TEST(OutputClaimTest, TheSameFileUnderTwoNamesIsRefused) {
  const Scratch dir;
  const std::string net = dir.File("x.net");
  // Neither exists yet: compared by real folder and name.
  EXPECT_EQ(ClaimError({{"--out", net}, {"--curve-csv", dir.path().string() + "/./x.net"}}),
            dir.path().string() + "/./x.net: --out and --curve-csv are the same file ('" + net +
                "' and '" + dir.path().string() + "/./x.net'); give each output a file of its own");
  EXPECT_NE(ClaimError({{"--out", net}, {"--curve-csv", net}})
                .find(": --out and --curve-csv are the same file; give each"),
            std::string::npos);
  // Existing: by device and inode, so a link or a hard link is the same file too.
  WriteText(net, "trained for hours");
  std::filesystem::create_symlink(net, dir.File("link.net"));
  std::filesystem::create_hard_link(net, dir.File("hard.net"));
  EXPECT_NE(ClaimError({{"--out", dir.File("link.net")}, {"--checkpoint", net}})
                .find("--out and --checkpoint are the same file"),
            std::string::npos);
  EXPECT_NE(ClaimError({{"--out", dir.File("hard.net")}, {"--curve-svg", net}})
                .find("--out and --curve-svg are the same file"),
            std::string::npos);
  // Through a linked folder.
  std::filesystem::create_directory_symlink(dir.path(), dir.File("again"));
  EXPECT_NE(ClaimError({{"--out", net}, {"--curve-csv", dir.File("again/x.net")}})
                .find("are the same file"),
            std::string::npos);
  EXPECT_EQ(ReadText(net), "trained for hours");
  // Different files are fine.
  OutputClaim ok = OutputClaim::Claim({{"--out", net}, {"--curve-csv", dir.File("x.csv")}});
  EXPECT_EQ(ok.lock_files().size(), 2u);
}

TEST(OutputClaimTest, AnOutputThatIsAnInputIsRefused) {
  const Scratch dir;
  WriteText(dir.File("my.conf"), "ball_decay = 0.9\n");
  EXPECT_EQ(ClaimError({{"--out", dir.File("my.conf")}}, {{"--preset", dir.File("my.conf")}}),
            dir.File("my.conf") + ": --out is also this run's input --preset ('" +
                dir.File("my.conf") + "'); writing it would destroy what the run reads");
  // A missing input, or a preset given by name, is no file and never conflicts.
  OutputClaim ok = OutputClaim::Claim({{"--out", dir.File("a.net")}}, {{"--preset", "v19"}});
}

TEST(OutputClaimTest, UnwritableOutputsAreRefusedBeforeAnyWork) {
  const Scratch dir;
  std::filesystem::create_directory(dir.File("d"));
  EXPECT_NE(ClaimError({{"--out", dir.File("d")}}).find(": is a directory;"), std::string::npos);
  EXPECT_NE(ClaimError({{"--out", dir.File("missing/x.net")}}).find("' does not exist"),
            std::string::npos);
  ASSERT_EQ(::mkfifo(dir.File("fifo").c_str(), 0600), 0);
  EXPECT_NE(ClaimError({{"--out", dir.File("fifo")}}).find(": is a named pipe (FIFO);"),
            std::string::npos);
  if (MakeCharDevice(dir.File("dev"))) {
    EXPECT_NE(ClaimError({{"--out", dir.File("dev")}}).find(": is a character device;"),
              std::string::npos);
    EXPECT_EQ(FileType(dir.File("dev")), static_cast<unsigned>(S_IFCHR));
  }
  // Nothing was created: no lock files left behind by a refused claim.
  for (const std::string& name : dir.Names()) {
    EXPECT_EQ(name.find(".lock"), std::string::npos) << name;
  }
}

TEST(OutputClaimTest, ASecondClaimOnTheSameFileIsRefusedNamingTheHolder) {
  const Scratch dir;
  OutputClaim first = OutputClaim::Claim({{"--out", dir.File("a.net")}});
  ASSERT_EQ(first.lock_files().size(), 1u);
  const std::string lock = first.lock_files()[0];
  EXPECT_EQ(ReadText(lock), std::to_string(::getpid()) + "\n");
  // Through another name of the same file, in the same process.
  EXPECT_EQ(ClaimError({{"--checkpoint", dir.path().string() + "/./a.net"}}),
            dir.path().string() + "/./a.net: is in use by another run (process " +
                std::to_string(::getpid()) + " holds its lock '" + lock +
                "'); wait for that run to end, or give --checkpoint another path");
  // A refused claim releases what it took before the refusal.
  EXPECT_NE(ClaimError({{"--curve-csv", dir.File("b.csv")}, {"--out", dir.File("a.net")}})
                .find("is in use by another run"),
            std::string::npos);
  OutputClaim b = OutputClaim::Claim({{"--curve-csv", dir.File("b.csv")}});
  b.Release();
  first.Release();
  EXPECT_EQ(FileType(lock), 0u);  // the lock file is gone with the claim
  OutputClaim again = OutputClaim::Claim({{"--out", dir.File("a.net")}});
}

TEST(OutputClaimTest, AnotherProcessHoldingTheFileIsNamedAndItsDeathFreesIt) {
  const Scratch dir;
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(pipe_fds[0]);
    OutputClaim claim = OutputClaim::Claim({{"--out", dir.File("a.net")}});
    const char c = 'r';
    (void)::write(pipe_fds[1], &c, 1);
    for (;;) ::pause();
  }
  ::close(pipe_fds[1]);
  char c = 0;
  ASSERT_EQ(::read(pipe_fds[0], &c, 1), 1);
  ::close(pipe_fds[0]);
  EXPECT_NE(
      ClaimError({{"--out", dir.File("a.net")}})
          .find("is in use by another run (process " + std::to_string(child) + " holds its lock"),
      std::string::npos);
  // SIGKILL leaves the lock file, but the kernel released the lock: the next run takes over.
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_EQ(FileType(dir.File("a.net.lock")), static_cast<unsigned>(S_IFREG));
  {
    OutputClaim next = OutputClaim::Claim({{"--out", dir.File("a.net")}});
    EXPECT_EQ(ReadText(dir.File("a.net.lock")), std::to_string(::getpid()) + "\n");
  }
  EXPECT_EQ(FileType(dir.File("a.net.lock")), 0u);
}

TEST(OutputClaimTest, AFolderOfOutputsTakesOneLockAndChecksEveryFile) {
  const Scratch dir;
  std::filesystem::create_directory(dir.File("rcg"));
  const RunFolder logs{"--rcg-dir", dir.File("rcg"), {"2v1-greedy-0.rcg", "2v1-greedy-1.rcg"}};
  {
    OutputClaim claim = OutputClaim::Claim({}, {}, {logs});
    ASSERT_EQ(claim.lock_files().size(), 1u);
    EXPECT_EQ(claim.lock_files()[0],
              std::filesystem::canonical(dir.File("rcg")).string() + "/.lock");
    EXPECT_NE(ClaimError({}, {}, {logs}).find("is in use by another run"), std::string::npos);
  }
  std::filesystem::create_directory(dir.File("rcg/2v1-greedy-1.rcg"));
  EXPECT_NE(ClaimError({}, {}, {logs}).find("2v1-greedy-1.rcg: is a directory;"),
            std::string::npos);
  std::filesystem::remove(dir.File("rcg/2v1-greedy-1.rcg"));
  // A file output that is one of the folder's files.
  EXPECT_NE(ClaimError({{"--out", dir.File("rcg/2v1-greedy-0.rcg")}}, {}, {logs})
                .find("--out and --rcg-dir are the same file"),
            std::string::npos);
}

}  // namespace
}  // namespace stormer::io
