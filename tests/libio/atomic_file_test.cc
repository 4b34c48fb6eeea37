// Tests of libio/atomic_file.cc and removal.cc: atomic replacement, only of regular files, links
// followed, stale temporaries of dead writers removed, temporaries removed at a fatal signal.
#include "libio/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "libio/files.h"
#include "libio/removal.h"
#include "tests/libio/io_test_util.h"

namespace stormer::io {
namespace {

using testing::FileType;
using testing::MakeCharDevice;
using testing::ReadText;
using testing::Scratch;
using testing::WriteText;

std::string ErrorOf(const std::string& path) {
  try {
    WriteFileAtomic(path, "new");
  } catch (const FileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error writing " << path;
  return "";
}

TEST(AtomicFileTest, WritesAndReplacesLeavingNoTemporaryFile) {
  const Scratch dir;
  WriteFileAtomic(dir.File("a.net"), "first");
  EXPECT_EQ(ReadText(dir.File("a.net")), "first");
  ::chmod(dir.File("a.net").c_str(), 0600);
  WriteFileAtomic(dir.File("a.net"), "second");
  EXPECT_EQ(ReadText(dir.File("a.net")), "second");
  struct stat st {};
  ASSERT_EQ(::stat(dir.File("a.net").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);  // a replaced file keeps its permissions
  EXPECT_EQ(dir.Names(), std::vector<std::string>{"a.net"});
}

TEST(AtomicFileTest, UncommittedOrDiscardedWritersLeaveTheTargetUntouched) {
  const Scratch dir;
  WriteText(dir.File("a"), "old");
  {
    AtomicFile f(dir.File("a"));
    f.Write("half");
    EXPECT_EQ(FileType(f.temp_path()), static_cast<unsigned>(S_IFREG));
    EXPECT_EQ(f.temp_path().rfind(dir.File("a") + ".tmp." + std::to_string(::getpid()) + ".", 0),
              0u);
  }
  EXPECT_EQ(ReadText(dir.File("a")), "old");
  AtomicFile g(dir.File("a"));
  g.Write("x");
  g.Discard();
  EXPECT_THROW(g.Write("y"), FileError);
  EXPECT_EQ(dir.Names(), std::vector<std::string>{"a"});
}

TEST(AtomicFileTest, RefusesFoldersPipesDevicesAndMissingFoldersWithoutReplacingThem) {
  const Scratch dir;
  std::filesystem::create_directory(dir.File("d.net"));
  EXPECT_EQ(ErrorOf(dir.File("d.net")),
            dir.File("d.net") +
                ": is a directory; an output must be a regular file (it is replaced by renaming)");
  ASSERT_EQ(::mkfifo(dir.File("p.net").c_str(), 0600), 0);
  EXPECT_NE(ErrorOf(dir.File("p.net")).find(": is a named pipe (FIFO); an output must be"),
            std::string::npos);
  EXPECT_EQ(FileType(dir.File("p.net")), static_cast<unsigned>(S_IFIFO));
  // A link to the system's /dev/null: followed, so refused as a character device; the link and
  // /dev/null stay as they are.
  std::filesystem::create_symlink("/dev/null", dir.File("null.net"));
  EXPECT_NE(ErrorOf(dir.File("null.net")).find(": is a character device;"), std::string::npos);
  EXPECT_EQ(FileType(dir.File("null.net")), static_cast<unsigned>(S_IFLNK));
  EXPECT_EQ(FileType("/dev/null"), static_cast<unsigned>(S_IFCHR));
  if (MakeCharDevice(dir.File("dev.net"))) {  // a device of our own, named directly
    EXPECT_NE(ErrorOf(dir.File("dev.net")).find(": is a character device;"), std::string::npos);
    EXPECT_EQ(FileType(dir.File("dev.net")), static_cast<unsigned>(S_IFCHR));
  }
  EXPECT_EQ(ErrorOf(dir.File("missing/x.net")), dir.File("missing/x.net") + ": its folder '" +
                                                    dir.File("missing") + "' does not exist");
  WriteText(dir.File("plain"), "p");
  EXPECT_EQ(ErrorOf(dir.File("plain/x.net")),
            dir.File("plain/x.net") + ": '" + dir.File("plain") + "' is not a folder");
  EXPECT_EQ(ErrorOf(dir.File("sub/")), dir.File("sub/") + ": names a folder, not a file");
  EXPECT_EQ(ErrorOf(""), "(empty path): an output needs a file name");
  EXPECT_EQ(ReadText(dir.File("plain")), "p");
}

TEST(AtomicFileTest, ATargetThatBecomesAFolderIsNotReplaced) {
  const Scratch dir;
  AtomicFile f(dir.File("a"));
  f.Write("bytes");
  const std::string tmp = f.temp_path();
  std::filesystem::create_directory(dir.File("a"));
  EXPECT_THROW(f.Commit(), FileError);
  EXPECT_EQ(FileType(dir.File("a")), static_cast<unsigned>(S_IFDIR));
  EXPECT_EQ(FileType(tmp), 0u);
}

TEST(AtomicFileTest, ASymbolicLinkIsFollowedAndKept) {
  const Scratch dir;
  std::filesystem::create_directory(dir.File("store"));
  WriteText(dir.File("store/real.net"), "old");
  std::filesystem::create_symlink("store/real.net", dir.File("link.net"));
  EXPECT_EQ(OutputRealPath(dir.File("link.net")),
            std::filesystem::canonical(dir.path()).string() + "/store/real.net");
  WriteFileAtomic(dir.File("link.net"), "new");
  EXPECT_EQ(FileType(dir.File("link.net")), static_cast<unsigned>(S_IFLNK));
  EXPECT_EQ(ReadText(dir.File("store/real.net")), "new");
  // A dangling link writes its target.
  std::filesystem::create_symlink("store/later.net", dir.File("dangling.net"));
  WriteFileAtomic(dir.File("dangling.net"), "made");
  EXPECT_EQ(ReadText(dir.File("store/later.net")), "made");
}

TEST(AtomicFileTest, StaleTemporariesOfDeadWritersAreRemovedByTheNextWriter) {
  const Scratch dir;
  // A process id that is certainly dead: a child that has been reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const std::string dead = std::to_string(child);
  const std::string alive = std::to_string(::getppid());
  for (const std::string& suffix :
       {dead, dead + ".7", alive + ".1", dead + ".x", std::string("12a")}) {
    WriteText(dir.File("a.net.tmp." + suffix), "torn");
  }
  WriteText(dir.File("b.net.tmp." + dead), "another target's");
  WriteFileAtomic(dir.File("a.net"), "whole");
  std::vector<std::string> kept = {"a.net", "a.net.tmp." + dead + ".x", "a.net.tmp." + alive + ".1",
                                   "a.net.tmp.12a", "b.net.tmp." + dead};
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(dir.Names(), kept);
}

// In a child: writes half a file, tells the parent, waits to be killed by `sig`.
void ChildWritesThenWaits(const std::string& path, bool also_sigint, int ready_fd) {
  InstallRemovalOnFatalSignals(also_sigint);
  AtomicFile f(path);
  f.Write("half");
  const char c = 'r';
  (void)::write(ready_fd, &c, 1);
  for (;;) ::pause();
}

TEST(RemovalTest, AFatalSignalRemovesTheTemporaryFileAndStillEndsTheProcessByIt) {
  for (const int sig : {SIGTERM, SIGHUP, SIGINT}) {
    const Scratch dir;
    WriteText(dir.File("a.rcg"), "old");
    int pipe_fds[2];
    ASSERT_EQ(::pipe(pipe_fds), 0);
    const pid_t child = ::fork();
    if (child == 0) {
      ::close(pipe_fds[0]);
      ChildWritesThenWaits(dir.File("a.rcg"), /*also_sigint=*/true, pipe_fds[1]);
      ::_exit(3);
    }
    ::close(pipe_fds[1]);
    char c = 0;
    ASSERT_EQ(::read(pipe_fds[0], &c, 1), 1);
    ::close(pipe_fds[0]);
    EXPECT_EQ(dir.Names().size(), 2u);  // a.rcg and its temporary file
    ::kill(child, sig);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "signal " << sig;
    EXPECT_EQ(dir.Names(), std::vector<std::string>{"a.rcg"}) << "signal " << sig;
    EXPECT_EQ(ReadText(dir.File("a.rcg")), "old");
  }
}

TEST(RemovalTest, RegistrationIsBoundedAndUnregisteredFilesAreKept) {
  const Scratch dir;
  WriteText(dir.File("keep"), "k");
  WriteText(dir.File("drop"), "d");
  const int keep = RegisterForRemoval(dir.File("keep"));
  const int drop = RegisterForRemoval(dir.File("drop"));
  ASSERT_GE(keep, 0);
  ASSERT_GE(drop, 0);
  UnregisterForRemoval(keep);
  RemoveRegisteredFiles();
  UnregisterForRemoval(drop);
  EXPECT_EQ(dir.Names(), std::vector<std::string>{"keep"});
  EXPECT_EQ(RegisterForRemoval(std::string(5000, 'x')), -1);  // too long: not registered
  EXPECT_EQ(RegisterForRemoval(""), -1);
}

}  // namespace
}  // namespace stormer::io
