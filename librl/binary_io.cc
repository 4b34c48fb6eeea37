// Implementation of librl's binary encoding, containers and atomic writes (see binary_io.h).
#include "librl/binary_io.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace stormer::rl {
namespace {

uint64_t LoadLe(std::string_view bytes, size_t pos, int n) {
  uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) {
    v = (v << 8) | static_cast<uint8_t>(bytes[pos + static_cast<size_t>(i)]);
  }
  return v;
}

void AppendLe(std::string* out, uint64_t v, int n) {
  for (int i = 0; i < n; ++i) {
    out->push_back(static_cast<char>(v & 0xFF));
    v >>= 8;
  }
}

std::string Printable(std::string_view magic) {
  std::string s;
  for (char c : magic) {
    const unsigned char u = static_cast<unsigned char>(c);
    s += (u >= 32 && u < 127) ? std::string(1, c) : "\\x" + std::to_string(u);
  }
  return s;
}

std::string DirectoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

FileError::FileError(const std::string& file, const std::string& what)
    : std::runtime_error(file + ": " + what), file_(file) {}

uint64_t Fnv1a64(std::string_view bytes, uint64_t seed_hash) {
  uint64_t h = seed_hash;
  for (char c : bytes) {
    h ^= static_cast<uint8_t>(c);
    h *= 0x100000001B3ULL;
  }
  return h;
}

void ByteWriter::U8(uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
void ByteWriter::U32(uint32_t v) { AppendLe(&bytes_, v, 4); }
void ByteWriter::U64(uint64_t v) { AppendLe(&bytes_, v, 8); }
void ByteWriter::I64(int64_t v) { AppendLe(&bytes_, static_cast<uint64_t>(v), 8); }
void ByteWriter::F64(double v) {
  uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  AppendLe(&bytes_, bits, 8);
}
void ByteWriter::String(std::string_view s) {
  U32(static_cast<uint32_t>(s.size()));
  bytes_.append(s);
}
void ByteWriter::Raw(std::string_view bytes) { bytes_.append(bytes); }

ByteReader::ByteReader(std::string_view bytes, std::string label)
    : bytes_(bytes), label_(std::move(label)) {}

void ByteReader::Fail(const std::string& what) const {
  throw FileError(label_, "malformed payload at byte " + std::to_string(pos_) + ": " + what);
}

void ByteReader::Need(size_t n, const char* what) const {
  if (remaining() < n) {
    Fail(std::string("data ends while reading ") + what + " (" + std::to_string(n) +
         " bytes needed, " + std::to_string(remaining()) + " left)");
  }
}

uint8_t ByteReader::U8() {
  Need(1, "u8");
  return static_cast<uint8_t>(bytes_[pos_++]);
}
uint32_t ByteReader::U32() {
  Need(4, "u32");
  const uint64_t v = LoadLe(bytes_, pos_, 4);
  pos_ += 4;
  return static_cast<uint32_t>(v);
}
uint64_t ByteReader::U64() {
  Need(8, "u64");
  const uint64_t v = LoadLe(bytes_, pos_, 8);
  pos_ += 8;
  return v;
}
int64_t ByteReader::I64() { return static_cast<int64_t>(U64()); }
double ByteReader::F64() {
  const uint64_t bits = U64();
  double v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
std::string ByteReader::String() {
  const uint32_t n = U32();
  Need(n, "string bytes");
  std::string s(bytes_.substr(pos_, n));
  pos_ += n;
  return s;
}
uint32_t ByteReader::Count(uint32_t item_bytes, uint32_t max, const char* what) {
  const uint32_t n = U32();
  if (n > max) {
    Fail(std::string(what) + " count " + std::to_string(n) + " exceeds the limit " +
         std::to_string(max));
  }
  if (static_cast<uint64_t>(n) * item_bytes > remaining()) {
    Fail(std::string(what) + " count " + std::to_string(n) + " does not fit into the " +
         std::to_string(remaining()) + " remaining bytes");
  }
  return n;
}
void ByteReader::ExpectEnd() const {
  if (remaining() != 0) Fail(std::to_string(remaining()) + " unexpected trailing bytes");
}

std::string WrapContainer(std::string_view magic, uint32_t version, std::string_view payload) {
  std::string out;
  out.reserve(kContainerHeaderBytes + payload.size() + kContainerTrailerBytes);
  std::string m(magic.substr(0, 8));
  m.resize(8, '\0');
  out.append(m);
  AppendLe(&out, version, 4);
  AppendLe(&out, 0, 4);
  AppendLe(&out, payload.size(), 8);
  out.append(payload);
  AppendLe(&out, Fnv1a64(out), 8);
  return out;
}

std::string_view UnwrapContainer(std::string_view bytes, std::string_view magic, uint32_t version,
                                 std::string_view kind, const std::string& label) {
  const std::string k(kind);
  if (bytes.empty()) throw FileError(label, "empty file (expected a " + k + ")");
  if (bytes.size() < kContainerHeaderBytes + kContainerTrailerBytes) {
    throw FileError(label, "truncated: " + std::to_string(bytes.size()) + " bytes, a " + k +
                               " has at least " +
                               std::to_string(kContainerHeaderBytes + kContainerTrailerBytes));
  }
  std::string m(magic.substr(0, 8));
  m.resize(8, '\0');
  if (bytes.substr(0, 8) != m) {
    throw FileError(label, "not a " + k + " (bad magic \"" + Printable(bytes.substr(0, 8)) +
                               "\", expected \"" + Printable(m) + "\")");
  }
  const uint32_t file_version = static_cast<uint32_t>(LoadLe(bytes, 8, 4));
  if (file_version != version) {
    throw FileError(label, "unsupported " + k + " format version " + std::to_string(file_version) +
                               " (this build reads version " + std::to_string(version) + ")");
  }
  const uint64_t payload_size = LoadLe(bytes, 16, 8);
  const uint64_t body = bytes.size() - kContainerHeaderBytes - kContainerTrailerBytes;
  if (payload_size > body) {
    throw FileError(label, "truncated: header announces " + std::to_string(payload_size) +
                               " payload bytes, the file holds " + std::to_string(body));
  }
  if (payload_size < body) {
    throw FileError(label, "corrupted: " + std::to_string(body - payload_size) +
                               " trailing bytes after the payload");
  }
  const size_t checked = kContainerHeaderBytes + payload_size;
  const uint64_t stored = LoadLe(bytes, checked, 8);
  const uint64_t actual = Fnv1a64(bytes.substr(0, checked));
  if (stored != actual) {
    throw FileError(label, "corrupted: checksum mismatch (stored " + std::to_string(stored) +
                               ", computed " + std::to_string(actual) + ")");
  }
  return bytes.substr(kContainerHeaderBytes, payload_size);
}

std::string ReadFileBytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw FileError(path, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, std::string("cannot open for reading: ") + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw FileError(path, "read error");
  return bytes;
}

namespace {

// Removes temporary files "<path>.tmp.<pid>" that writers killed mid-write left behind (their
// process no longer exists); best effort, errors ignored.
void RemoveStaleTemporaries(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target(path);
  const std::string prefix = target.filename().string() + ".tmp.";
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::strtol(pid_text.c_str(), nullptr, 10);
    if (pid <= 0 || pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code remove_ec;
      fs::remove(it->path(), remove_ec);
    }
  }
}

}  // namespace

void WriteFileAtomic(const std::string& path, std::string_view bytes) {
  RemoveStaleTemporaries(path);
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw FileError(path, "cannot create temporary file " + tmp + ": " + std::strerror(errno));
  }
  auto fail = [&](const std::string& what) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    throw FileError(path, what + ": " + std::strerror(err));
  };
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write to " + tmp + " failed");
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) fail("fsync of " + tmp + " failed");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw FileError(path, "close of " + tmp + " failed: " + std::strerror(err));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw FileError(path, "rename from " + tmp + " failed: " + std::strerror(err));
  }
  // Make the rename itself durable; failure here does not undo the (already visible) file.
  const int dir = ::open(DirectoryOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace stormer::rl
