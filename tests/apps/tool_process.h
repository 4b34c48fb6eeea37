// Running the built command-line tools as child processes for the end-to-end tests: start one
// (posix_spawn, stdout and stderr to files), wait for it with a time limit that only guards
// against hangs, send it signals, watch the files it creates (inotify), and read or compare the
// files it writes (a net file compared byte for byte but for its wall time). Everything here is
// for tests/apps/ only.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "librl/net_file.h"

extern char** environ;

namespace stormer::apps::testing {

/// A tool's path in the build's bin directory.
inline std::string ToolPath(const std::string& tool) {
  return std::string(STORMER_BIN_DIR) + "/" + tool;
}

/// The whole content of a file ("" when it cannot be read).
inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// How a child ended.
struct ExitStatus {
  bool exited = false;  // ended by exit(): `code` holds the status
  int code = -1;
  int signal = 0;          // ended by this signal (0 when it exited)
  bool timed_out = false;  // still running at the limit: killed with SIGKILL
};

/// A running tool whose stdout and stderr go to files.
class ToolProcess {
 public:
  /// Starts argv[0] (a path) with the arguments argv[1..]; stdout to `out_path`, stderr to
  /// `err_path` (both truncated). Fails the test if the process cannot be started.
  ToolProcess(const std::vector<std::string>& argv, std::string out_path, std::string err_path)
      : out_path_(std::move(out_path)), err_path_(std::move(err_path)) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int rc = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      ADD_FAILURE() << "cannot start " << argv[0] << ": " << std::strerror(rc);
      pid_ = -1;
    }
  }
  ~ToolProcess() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  ToolProcess(const ToolProcess&) = delete;
  ToolProcess& operator=(const ToolProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// Sends `signal` (a no-op once the child is reaped).
  void Kill(int signal) const {
    if (pid_ > 0 && !reaped_) ::kill(pid_, signal);
  }
  /// Whether the child has ended (reaping it if so).
  bool Done() {
    if (pid_ <= 0 || reaped_) return true;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    Record(status);
    return true;
  }
  /// Waits for the end; after `limit_s` seconds the child is killed (timed_out set).
  ExitStatus Wait(double limit_s = 300.0) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
    while (!Done()) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        int status = 0;
        ::waitpid(pid_, &status, 0);
        Record(status);
        status_.timed_out = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return status_;
  }
  /// Waits until stdout contains `text` or the child ends; true if the text appeared.
  bool WaitForOutput(const std::string& text, double limit_s = 300.0) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
    while (std::chrono::steady_clock::now() < deadline) {
      if (Stdout().find(text) != std::string::npos) return true;
      if (Done()) return Stdout().find(text) != std::string::npos;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  }
  std::string Stdout() const { return ReadText(out_path_); }
  std::string Stderr() const { return ReadText(err_path_); }

 private:
  void Record(int status) {
    reaped_ = true;
    status_.exited = WIFEXITED(status);
    status_.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    status_.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  }

  std::string out_path_, err_path_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  ExitStatus status_;
};

/// Watches a directory for files being created (inotify IN_CREATE), from construction on.
class CreationWatch {
 public:
  explicit CreationWatch(const std::string& dir) {
    fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd_ < 0 || inotify_add_watch(fd_, dir.c_str(), IN_CREATE) < 0) {
      ADD_FAILURE() << "inotify on " << dir << ": " << std::strerror(errno);
    }
  }
  ~CreationWatch() {
    if (fd_ >= 0) ::close(fd_);
  }
  CreationWatch(const CreationWatch&) = delete;
  CreationWatch& operator=(const CreationWatch&) = delete;

  /// Waits up to `timeout_ms` for creations; returns the names created since the last call.
  std::vector<std::string> Next(int timeout_ms) {
    std::vector<std::string> names;
    pollfd p{fd_, POLLIN, 0};
    if (fd_ < 0 || ::poll(&p, 1, timeout_ms) <= 0) return names;
    alignas(inotify_event) char buf[8192];
    for (;;) {
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) break;
      for (ssize_t off = 0; off < n;) {
        const auto* e = reinterpret_cast<const inotify_event*>(buf + off);
        if (e->len > 0) names.emplace_back(e->name);
        off += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
      }
    }
    return names;
  }

 private:
  int fd_ = -1;
};

/// A fresh directory per test (named after the test and the process), removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("stormer_apps_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" +
             info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  /// A path inside the directory.
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The cheap training run the apps tests repeat: the intercept move, `cycles` short learning
/// cycles on one thread, writing `out` and beside it out.ckpt, the curve CSV and SVG.
inline std::vector<std::string> QuickSkillRun(const std::string& out, int cycles) {
  return {ToolPath("train-skill"),
          "--skill",
          "intercept",
          "--cycles",
          std::to_string(cycles),
          "--trials",
          "40",
          "--eval-states",
          "20",
          "--threads",
          "1",
          "--out",
          out};
}

/// The command line a stopped trainer printed after "resume with:" (the line below it), or "".
inline std::string ResumeCommand(const std::string& out) {
  const std::string marker = "resume with:\n";
  const size_t at = out.find(marker);
  if (at == std::string::npos) return "";
  const size_t start = out.find_first_not_of(' ', at + marker.size());
  const size_t end = out.find('\n', start);
  return out.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

/// Runs a tool to its end (stdout and stderr to files beside `log_stem`); returns how it ended.
inline ExitStatus RunTool(const std::vector<std::string>& argv, const std::string& log_stem,
                          std::string* out = nullptr) {
  ToolProcess p(argv, log_stem + ".out", log_stem + ".err");
  const ExitStatus status = p.Wait();
  if (out != nullptr) *out = p.Stdout();
  if (!status.exited || status.code != 0) {
    ADD_FAILURE() << argv[0] << " ended with code " << status.code << " signal " << status.signal
                  << (status.timed_out ? " (timed out)" : "") << ":\n"
                  << p.Stderr();
  }
  return status;
}

/// splitmix64: the seeded pseudo-random numbers of the tests (signal times, kill points).
inline uint64_t SplitMix64(uint64_t* state) {
  uint64_t z = (*state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1) from splitmix64.
inline double Uniform01(uint64_t* state) {
  return static_cast<double>(SplitMix64(state) >> 11) * 0x1.0p-53;
}

/// Expects the net file at `path` to be the one at `reference` byte for byte, except for the
/// value of its wall_seconds entry (the run's wall time, the only thing a repeated run cannot
/// repeat): the same nets, feature names, physics hash and every other metadata entry in the
/// same order, and, once that one value is set to the reference's, the same bytes.
inline void ExpectSameNetFileButWallTime(const std::string& reference, const std::string& path) {
  const rl::NetFile a = rl::LoadNetFile(reference);
  rl::NetFile b = rl::LoadNetFile(path);
  ASSERT_EQ(a.metadata.size(), b.metadata.size()) << path;
  for (size_t i = 0; i < a.metadata.size(); ++i) {
    ASSERT_EQ(a.metadata[i].first, b.metadata[i].first) << path;
    if (a.metadata[i].first == "wall_seconds") {
      b.metadata[i].second = a.metadata[i].second;
    } else {
      EXPECT_EQ(a.metadata[i].second, b.metadata[i].second) << path << ": " << a.metadata[i].first;
    }
  }
  EXPECT_EQ(rl::EncodeNetFile(b), ReadText(reference)) << path << " differs from " << reference;
}

}  // namespace stormer::apps::testing
