// Atomic output files (atomic_file.h).
#include "libio/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "libio/files.h"
#include "libio/removal.h"

namespace stormer::io {
namespace {

std::string DirName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string BaseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool NamesAFolder(const std::string& path) {
  const std::string base = BaseName(path);
  return base.empty() || base == "." || base == "..";
}

std::string ErrnoText(int err) { return std::strerror(err); }

// Syncs a folder so that a rename in it survives a crash; best effort (some file systems refuse
// fsync on folders).
void SyncFolder(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    (void)::fsync(fd);
    (void)::close(fd);
  }
}

// The process id in a temporary file's suffix "<pid>" or "<pid>.<n>", or 0.
long TemporaryOwner(const std::string& suffix) {
  const size_t dot = suffix.find('.');
  const std::string pid_text = suffix.substr(0, dot);
  const std::string rest = dot == std::string::npos ? "" : suffix.substr(dot + 1);
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 12 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!digits(pid_text) || (dot != std::string::npos && !digits(rest))) return 0;
  return std::strtol(pid_text.c_str(), nullptr, 10);
}

}  // namespace

std::string OutputRealPath(const std::string& path) {
  if (path.empty()) throw FileError("(empty path)", "an output needs a file name");
  if (NamesAFolder(path)) throw FileError(path, "names a folder, not a file");
  // Follow a symbolic link at the name itself to what it points at.
  std::string current = path;
  for (int hops = 0;; ++hops) {
    struct stat st {};
    if (::lstat(current.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) break;
    if (hops >= 40) throw FileError(path, "too many levels of symbolic links");
    char target[PATH_MAX];
    const ssize_t n = ::readlink(current.c_str(), target, sizeof target - 1);
    if (n <= 0) throw FileError(path, "cannot read the symbolic link: " + ErrnoText(errno));
    target[n] = '\0';
    current = target[0] == '/' ? std::string(target) : DirName(current) + "/" + target;
    if (NamesAFolder(current)) throw FileError(path, "is a link to a folder, not to a file");
  }
  const std::string dir = DirName(current);
  char* real = ::realpath(dir.c_str(), nullptr);
  if (real == nullptr) {
    const int err = errno;
    if (err == ENOENT) throw FileError(path, "its folder '" + Clip(dir, 200) + "' does not exist");
    if (err == ENOTDIR) throw FileError(path, "'" + Clip(dir, 200) + "' is not a folder");
    throw FileError(path, "its folder '" + Clip(dir, 200) + "': " + ErrnoText(err));
  }
  std::string real_dir(real);
  std::free(real);
  struct stat st {};
  if (::stat(real_dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw FileError(path, "'" + Clip(dir, 200) + "' is not a folder");
  }
  return (real_dir == "/" ? std::string() : real_dir) + "/" + BaseName(current);
}

std::string CheckOutputPath(const std::string& path) {
  const std::string real = OutputRealPath(path);
  struct stat st {};
  if (::stat(real.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) {
      throw FileError(path, "is " + DescribeFileType(st.st_mode) +
                                "; an output must be a regular file (it is replaced by renaming)");
    }
  } else if (errno != ENOENT) {
    throw FileError(path, "cannot check the output: " + ErrnoText(errno));
  }
  const std::string dir = DirName(real);
  if (::access(dir.c_str(), W_OK) != 0) {
    throw FileError(path,
                    "cannot write in its folder '" + Clip(dir, 200) + "': " + ErrnoText(errno));
  }
  return real;
}

int RemoveStaleTemporaries(const std::string& real_path) {
  const std::string dir = DirName(real_path);
  const std::string prefix = BaseName(real_path) + ".tmp.";
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return 0;
  int removed = 0;
  const long self = static_cast<long>(::getpid());
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = TemporaryOwner(name.substr(prefix.size()));
    if (pid <= 0 || pid == self) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      if (::unlink((dir + "/" + name).c_str()) == 0) ++removed;
    }
  }
  ::closedir(d);
  return removed;
}

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  real_ = CheckOutputPath(path);
  RemoveStaleTemporaries(real_);
  static std::atomic<unsigned long long> counter{0};
  int err = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    temp_ = real_ + ".tmp." + std::to_string(static_cast<long>(::getpid())) + "." +
            std::to_string(counter.fetch_add(1));
    // Registered before it exists: a signal between the creation and the registration must not
    // leave it behind (the name is this process's own, so removing it early harms nothing).
    slot_ = RegisterForRemoval(temp_);
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd_ >= 0) break;
    err = errno;
    UnregisterForRemoval(std::exchange(slot_, -1));
    if (err != EEXIST) break;
  }
  if (fd_ < 0) {
    const std::string tmp = temp_;
    temp_.clear();
    throw FileError(path_, "cannot create the temporary file '" + tmp + "': " + ErrnoText(err));
  }
  // A replaced file keeps its permissions.
  struct stat st {};
  if (::stat(real_.c_str(), &st) == 0) (void)::fchmod(fd_, st.st_mode & 07777);
}

AtomicFile::~AtomicFile() { Discard(); }

AtomicFile::AtomicFile(AtomicFile&& o) noexcept
    : path_(std::move(o.path_)),
      real_(std::move(o.real_)),
      temp_(std::exchange(o.temp_, std::string())),
      fd_(std::exchange(o.fd_, -1)),
      slot_(std::exchange(o.slot_, -1)) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& o) noexcept {
  if (this == &o) return *this;
  Discard();
  path_ = std::move(o.path_);
  real_ = std::move(o.real_);
  temp_ = std::exchange(o.temp_, std::string());
  fd_ = std::exchange(o.fd_, -1);
  slot_ = std::exchange(o.slot_, -1);
  return *this;
}

void AtomicFile::Fail(const std::string& what, int err) {
  const std::string tmp = temp_;
  Discard();
  throw FileError(path_, what + " (temporary file '" + tmp + "'): " + ErrnoText(err));
}

void AtomicFile::Write(std::string_view bytes) {
  if (fd_ < 0) throw FileError(path_, "written after it was committed or discarded");
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail("cannot write", errno);
    }
    done += static_cast<size_t>(n);
  }
}

void AtomicFile::Commit() {
  if (fd_ < 0) throw FileError(path_, "committed after it was committed or discarded");
  if (::fsync(fd_) != 0) Fail("cannot sync", errno);
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) Fail("cannot close", errno);
  // What was a regular file (or nothing) when the writer started may be something else now.
  struct stat st {};
  if (::stat(real_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    const std::string what = DescribeFileType(st.st_mode);
    Discard();
    throw FileError(path_, "is now " + what + "; an output must be a regular file (not replaced)");
  }
  if (::rename(temp_.c_str(), real_.c_str()) != 0) {
    Fail("cannot rename onto '" + real_ + "'", errno);
  }
  UnregisterForRemoval(std::exchange(slot_, -1));
  temp_.clear();
  SyncFolder(DirName(real_));
}

void AtomicFile::Discard() noexcept {
  if (fd_ >= 0) (void)::close(std::exchange(fd_, -1));
  if (!temp_.empty()) {
    (void)::unlink(temp_.c_str());
    temp_.clear();
  }
  UnregisterForRemoval(std::exchange(slot_, -1));
}

void WriteFileAtomic(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  file.Write(bytes);
  file.Commit();
}

}  // namespace stormer::io
