// Reading input files with a type check and a size cap (files.h).
#include "libio/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace stormer::io {

FileError::FileError(const std::string& file, const std::string& what)
    : std::runtime_error(file + ": " + what), file_(file) {}

std::string DescribeFileType(unsigned mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

std::string SizeText(size_t bytes) {
  char buf[64];
  if (bytes >= kMiB) {
    std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / kMiB);
  } else if (bytes >= kKiB) {
    std::snprintf(buf, sizeof buf, "%.1f KiB", static_cast<double>(bytes) / kKiB);
  } else {
    std::snprintf(buf, sizeof buf, "%zu bytes", bytes);
  }
  return buf;
}

std::string ReadFile(const std::string& path, size_t max_bytes) {
  if (path.empty()) throw FileError("(empty path)", "no file name given");
  // O_NONBLOCK: opening a named pipe without a writer must not block before the type check.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    throw FileError(path, std::string("cannot open for reading: ") + std::strerror(errno));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0)
    throw FileError(path, std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    throw FileError(path, "is " + DescribeFileType(st.st_mode) + ", not a regular file");
  }
  const size_t size = static_cast<size_t>(st.st_size);
  if (size > max_bytes) {
    throw FileError(path, "is larger than the " + SizeText(max_bytes) + " such a file may have (" +
                              std::to_string(size) + " bytes)");
  }
  std::string bytes;
  bytes.resize(size);
  size_t done = 0;
  // Read until the end of file, whatever fstat said (a file may grow while it is read), but
  // never beyond the cap.
  for (;;) {
    if (done == bytes.size()) {
      if (bytes.size() >= max_bytes + 1) break;
      bytes.resize(std::min(max_bytes + 1, bytes.size() + 64 * kKiB));
    }
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileError(path, std::string("read error: ") + std::strerror(errno));
    }
    if (n == 0) break;
    done += static_cast<size_t>(n);
  }
  if (done > max_bytes) {
    throw FileError(path, "is larger than the " + SizeText(max_bytes) + " such a file may have");
  }
  bytes.resize(done);
  return bytes;
}

std::string_view SkipUtf8Bom(std::string_view text) {
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.remove_prefix(3);
  return text;
}

std::string Clip(std::string_view text, size_t max_chars) {
  const size_t keep = max_chars > 3 ? max_chars - 3 : 0;  // a cut text keeps this much, then "..."
  std::string out;
  size_t cut = 0;  // the longest prefix of out ending at a character boundary, <= keep
  for (size_t i = 0; i < text.size();) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u < 0x20 || u == 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
      ++i;
    } else {
      // A byte with the UTF-8 continuation bytes that follow it (at most 3).
      size_t n = 1;
      if (u >= 0xC0) {
        while (n < 4 && i + n < text.size() &&
               (static_cast<unsigned char>(text[i + n]) & 0xC0) == 0x80) {
          ++n;
        }
      }
      out.append(text.substr(i, n));
      i += n;
    }
    if (out.size() <= keep) cut = out.size();
    if (out.size() > max_chars) {
      out.resize(cut);
      return out + "...";
    }
  }
  return out;
}

}  // namespace stormer::io
