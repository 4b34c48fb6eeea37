// A run's claim on its output files, taken before any work: every output is checked (it may be
// written, atomic_file.h: its folder exists, it is absent or a regular file), no two outputs are
// the same file (compared by device and inode, or by real folder and name for files that do not
// exist yet, so `x.net` and `./x.net`, a link and its target, or a hard link are caught), no
// output is one of the run's inputs, and each output is locked for the run's life.
//
// The lock: an exclusive flock(2) on the lock file `<real path>.lock` (for a folder of many
// outputs, `<folder>/.lock`), which holds the process
// id of its owner. A second run on the same file (another process, or another claim in this one)
// is refused at once, naming the file and the process that holds it. The kernel releases a lock
// when its process ends in any way, so a killed run never blocks the next; the lock file itself is
// removed when the claim ends (also at a fatal signal, removal.h) or, after SIGKILL, taken over
// by the next run. Lock files are safe against a release racing a new claim: after locking, the
// claim checks that the file it locked is still the one at the lock path, and else retries.
#pragma once

#include <string>
#include <vector>

namespace stormer::io {

/// A file of a run and what it is to the user: the flag or role that named it ("--out").
struct RunFile {
  std::string role;
  std::string path;
};

/// A folder of many outputs (a benchmark's .rcg logs): every file `dir/name` is checked like an
/// output, but the folder takes one lock (`dir/.lock`) instead of one per file.
struct RunFolder {
  std::string role;
  std::string dir;
  std::vector<std::string> names;
};

/// The locks of one run's outputs; see the file comment. Movable, not copyable; the destructor
/// releases the locks and removes the lock files.
class OutputClaim {
 public:
  OutputClaim() = default;
  ~OutputClaim();
  OutputClaim(OutputClaim&& other) noexcept;
  OutputClaim& operator=(OutputClaim&& other) noexcept;
  OutputClaim(const OutputClaim&) = delete;
  OutputClaim& operator=(const OutputClaim&) = delete;

  /// Checks and locks *outputs* (empty paths are skipped); *inputs* that exist must not be any
  /// output. Throws FileError naming the file: one that cannot be written, two roles naming the
  /// same file, an output that is an input, or a file locked by another run (with its pid).
  static OutputClaim Claim(const std::vector<RunFile>& outputs,
                           const std::vector<RunFile>& inputs = {},
                           const std::vector<RunFolder>& folders = {});

  /// Releases every lock now (what the destructor does).
  void Release() noexcept;

  /// The lock files held (for tests).
  std::vector<std::string> lock_files() const;

 private:
  struct Lock {
    std::string path;  // the lock file
    int fd = -1;
    int slot = -1;  // its removal-registry slot
  };
  std::vector<Lock> locks_;
};

}  // namespace stormer::io
