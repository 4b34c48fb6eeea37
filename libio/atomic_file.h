// Writing an output file so that nothing on disk is ever lost or half-written: the bytes go to a
// temporary file beside the target (`<target>.tmp.<pid>.<n>`, registered for removal at a fatal
// signal, removal.h), which is flushed to disk (fsync) and then renamed onto the target (POSIX
// rename is atomic: a reader sees the old or the new complete file), and the folder is synced so
// the rename survives a crash. On any failure, or when the writer is destroyed uncommitted, the
// temporary file is removed and the target is untouched.
//
// Only regular files are ever replaced: an output that is (or becomes, before the rename) a
// directory, a device (/dev/null!), a named pipe or a socket is refused, so that no device node
// or folder can be replaced by a file. A symbolic link is followed: its target is written and the
// link kept. Temporary files of this target that an earlier, killed writer left behind (their
// process no longer exists) are removed when the next writer of the same target starts.
#pragma once

#include <string>
#include <string_view>

namespace stormer::io {

/// Where an output named *path* is written: the real folder (symbolic links resolved) and file
/// name, with a symbolic link at *path* followed to its target. Throws FileError(path, ...) if
/// the folder does not exist or is not a folder, or the name is a folder ("out/", "..").
std::string OutputRealPath(const std::string& path);

/// Throws FileError(path, ...) unless an output at *path* may be written: its folder exists and
/// can be written in, and *path* is absent or a regular file (a symbolic link to one). Nothing is
/// created. Returns OutputRealPath(path).
std::string CheckOutputPath(const std::string& path);

/// One output file being written; see the file comment. Not copyable; movable.
class AtomicFile {
 public:
  /// A writer of nothing (not open); assign one made from a path.
  AtomicFile() = default;
  /// Checks *path* (CheckOutputPath), removes stale temporaries of it and creates a new,
  /// registered temporary file. Throws FileError naming *path*.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends *bytes* to the temporary file; on failure discards it and throws FileError.
  void Write(std::string_view bytes);
  /// Syncs, checks the target is still replaceable, renames the temporary file onto it and syncs
  /// the folder; on failure discards and throws FileError. The writer is done afterwards.
  void Commit();
  /// Removes the temporary file (nothing is written); safe to call at any time.
  void Discard() noexcept;

  /// The path as given, the path written (real), and the temporary file ("" when none).
  const std::string& path() const { return path_; }
  const std::string& real_path() const { return real_; }
  const std::string& temp_path() const { return temp_; }
  bool open() const { return fd_ >= 0; }

 private:
  [[noreturn]] void Fail(const std::string& what, int err);
  std::string path_;
  std::string real_;
  std::string temp_;
  int fd_ = -1;
  int slot_ = -1;  // the removal registry's slot of temp_
};

/// Writes *bytes* to *path* through an AtomicFile.
void WriteFileAtomic(const std::string& path, std::string_view bytes);

/// Removes the temporary files `<real_path>.tmp.<pid>[.<n>]` whose process no longer exists;
/// best effort (errors are ignored). Returns how many were removed.
int RemoveStaleTemporaries(const std::string& real_path);

}  // namespace stormer::io
