// Output claims: checks, identity comparison and flock(2) lock files (output_claim.h).
#include "libio/output_claim.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "libio/atomic_file.h"
#include "libio/files.h"
#include "libio/removal.h"

namespace stormer::io {
namespace {

// What a file is, whether it exists yet or not: its device and inode, or for a file still to be
// made its folder's device and inode and its name.
struct Identity {
  dev_t dev = 0;
  ino_t ino = 0;
  std::string name;
  bool operator==(const Identity& o) const {
    return dev == o.dev && ino == o.ino && name == o.name;
  }
};

std::string DirOf(const std::string& real) {
  const size_t slash = real.find_last_of('/');
  return slash == 0 ? "/" : real.substr(0, slash);
}

Identity IdentityOfOutput(const std::string& real) {
  struct stat st {};
  if (::stat(real.c_str(), &st) == 0) return {st.st_dev, st.st_ino, ""};
  struct stat dir {};
  (void)::stat(DirOf(real).c_str(), &dir);
  return {dir.st_dev, dir.st_ino, real.substr(real.find_last_of('/') + 1)};
}

// The process id written in a lock file, as text for a message.
std::string LockHolder(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string text(buf, n > 0 ? static_cast<size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
    return "another process";
  }
  return "process " + text;
}

}  // namespace

OutputClaim::~OutputClaim() { Release(); }

OutputClaim::OutputClaim(OutputClaim&& other) noexcept : locks_(std::exchange(other.locks_, {})) {}

OutputClaim& OutputClaim::operator=(OutputClaim&& other) noexcept {
  if (this != &other) {
    Release();
    locks_ = std::exchange(other.locks_, {});
  }
  return *this;
}

void OutputClaim::Release() noexcept {
  for (Lock& lock : locks_) {
    // Forget the path before removing it: a signal must never remove another run's new lock.
    UnregisterForRemoval(std::exchange(lock.slot, -1));
    (void)::unlink(lock.path.c_str());
    if (lock.fd >= 0) (void)::close(std::exchange(lock.fd, -1));
  }
  locks_.clear();
}

std::vector<std::string> OutputClaim::lock_files() const {
  std::vector<std::string> files;
  for (const Lock& lock : locks_) files.push_back(lock.path);
  return files;
}

OutputClaim OutputClaim::Claim(const std::vector<RunFile>& outputs,
                               const std::vector<RunFile>& inputs,
                               const std::vector<RunFolder>& folders) {
  std::vector<RunFile> folder_files;  // every file of the folders, as an output of its own
  for (const RunFolder& folder : folders) {
    for (const std::string& name : folder.names) {
      folder_files.push_back({folder.role, folder.dir + "/" + name});
    }
  }
  std::vector<const RunFile*> files;
  std::vector<std::string> reals;
  std::vector<Identity> ids;
  std::vector<bool> own_lock;  // a file of its own, not one of a folder's
  const std::vector<RunFile>* lists[] = {&outputs, &folder_files};
  for (const std::vector<RunFile>* list : lists) {
    for (const RunFile& f : *list) {
      if (f.path.empty()) continue;
      files.push_back(&f);
      reals.push_back(CheckOutputPath(f.path));
      ids.push_back(IdentityOfOutput(reals.back()));
      own_lock.push_back(list == &outputs);
    }
  }
  for (size_t j = 0; j < files.size(); ++j) {
    for (size_t i = 0; i < j; ++i) {
      if (!(ids[i] == ids[j])) continue;
      const std::string both =
          files[i]->path == files[j]->path
              ? ""
              : " ('" + Clip(files[i]->path, 120) + "' and '" + Clip(files[j]->path, 120) + "')";
      throw FileError(files[j]->path, files[i]->role + " and " + files[j]->role +
                                          " are the same file" + both +
                                          "; give each output a file of its own");
    }
  }
  for (const RunFile& in : inputs) {
    struct stat st {};
    if (in.path.empty() || ::stat(in.path.c_str(), &st) != 0) continue;
    const Identity id{st.st_dev, st.st_ino, ""};
    for (size_t i = 0; i < files.size(); ++i) {
      if (!(ids[i] == id)) continue;
      throw FileError(files[i]->path, files[i]->role + " is also this run's input " + in.role +
                                          " ('" + Clip(in.path, 120) +
                                          "'); writing it would destroy what the run reads");
    }
  }

  // One lock per file of its own, one per folder (checked like a file: "dir/.lock").
  std::vector<std::pair<const RunFile*, std::string>> to_lock;
  for (size_t i = 0; i < files.size(); ++i) {
    if (own_lock[i]) to_lock.emplace_back(files[i], reals[i] + ".lock");
  }
  std::vector<RunFile> folder_locks;
  folder_locks.reserve(folders.size());
  for (const RunFolder& folder : folders) {
    folder_locks.push_back({folder.role, folder.dir + "/.lock"});
    to_lock.emplace_back(&folder_locks.back(), CheckOutputPath(folder_locks.back().path));
  }
  OutputClaim claim;
  for (const auto& [file, lock_path] : to_lock) {
    bool locked = false;
    for (int attempt = 0; attempt < 100 && !locked; ++attempt) {
      const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
      if (fd < 0) {
        throw FileError(file->path,
                        "cannot create its lock file '" + lock_path + "': " + std::strerror(errno));
      }
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        const std::string holder = LockHolder(fd);
        ::close(fd);
        if (err == EWOULDBLOCK) {
          throw FileError(file->path, "is in use by another run (" + holder + " holds its lock '" +
                                          lock_path + "'); wait for that run to end, or give " +
                                          file->role + " another path");
        }
        throw FileError(file->path, "cannot lock '" + lock_path + "': " + std::strerror(err));
      }
      // The previous owner may have removed the file between our open and our lock: then we
      // hold a lock on a file nobody else sees, and must lock the one at the path instead.
      struct stat held {
      }, at_path{};
      if (::fstat(fd, &held) == 0 && ::lstat(lock_path.c_str(), &at_path) == 0 &&
          held.st_dev == at_path.st_dev && held.st_ino == at_path.st_ino) {
        const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
        if (::ftruncate(fd, 0) == 0) (void)::pwrite(fd, pid.data(), pid.size(), 0);
        claim.locks_.push_back({lock_path, fd, RegisterForRemoval(lock_path)});
        locked = true;
      } else {
        ::close(fd);
      }
    }
    if (!locked) {
      throw FileError(file->path, "cannot take its lock '" + lock_path + "' (it keeps changing)");
    }
  }
  return claim;
}

}  // namespace stormer::io
