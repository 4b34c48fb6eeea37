// Implementation of librl's binary encoding, containers and atomic writes (see binary_io.h).
#include "librl/binary_io.h"

#include <cerrno>
#include <cmath>
#include <cstring>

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

}  // namespace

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
double ByteReader::FiniteF64(const char* what) {
  const double v = F64();
  if (!std::isfinite(v)) Fail(std::string(what) + " is not finite");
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

std::string ReadFileBytes(const std::string& path, size_t max_bytes) {
  return io::ReadFile(path, max_bytes);
}

void WriteFileAtomic(const std::string& path, std::string_view bytes) {
  io::WriteFileAtomic(path, bytes);
}

}  // namespace stormer::rl
