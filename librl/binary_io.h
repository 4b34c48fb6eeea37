// Little-endian binary encoding, checksummed file containers and atomic file writes for librl's
// net files and trainer checkpoints.
//
// A container is   magic (8 bytes) | format version (u32) | reserved (u32, 0) |
//                  payload size (u64) | payload | FNV-1a 64 checksum (u64) of all preceding bytes.
// Reading checks, in this order: size >= header, magic, version, exact total size, checksum; only
// then is the payload handed to the format-specific decoder (which bounds-checks every read). So a
// truncated, foreign, wrong-version or corrupted file is refused before anything is built.
// FNV-1a: Fowler, Noll & Vo (IETF draft-eastlake-fnv); any single changed byte changes the hash.
// Files are read and written through libio: reading refuses anything but a regular file and
// caps the size; writing is atomic (temporary file, fsync, rename over `path`, fsync of the
// folder: a reader sees either the old or the new complete file) and never replaces anything but
// a regular file (libio/atomic_file.h).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "libio/atomic_file.h"
#include "libio/files.h"

namespace stormer::rl {

// Error reading or writing a librl file (net file, checkpoint): libio's, whose message always
// starts with the file name (or the caller's label for in-memory data) followed by what is wrong.
using FileError = io::FileError;

// FNV-1a 64-bit hash of bytes, continuing from *seed_hash* (the FNV offset basis by default).
uint64_t Fnv1a64(std::string_view bytes, uint64_t seed_hash = 0xCBF29CE484222325ULL);

// Appends little-endian binary values to an in-memory byte string.
class ByteWriter {
 public:
  void U8(uint8_t v);
  void U32(uint32_t v);
  void U64(uint64_t v);
  void I64(int64_t v);
  // IEEE-754 binary64 bit pattern, so doubles round-trip bit-exactly (NaN payloads included).
  void F64(double v);
  // u32 length then the raw bytes.
  void String(std::string_view s);
  // Raw bytes without a length prefix.
  void Raw(std::string_view bytes);
  const std::string& bytes() const { return bytes_; }
  std::string&& Take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

// Reads what ByteWriter wrote; every read is bounds-checked and throws FileError(label, ...)
// naming the offset when the data ends early or a length is implausible.
class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string label);
  uint8_t U8();
  uint32_t U32();
  uint64_t U64();
  int64_t I64();
  double F64();
  // An F64 that must be finite: throws FileError naming *what* for a NaN or an infinity (every
  // number read back from a checkpoint, unless NaN is a documented marker).
  double FiniteF64(const char* what);
  std::string String();
  // A count of items of *item_bytes* bytes each that must still fit into the remaining data
  // (checked before the caller allocates anything); *max* bounds it further.
  uint32_t Count(uint32_t item_bytes, uint32_t max, const char* what);
  size_t remaining() const { return bytes_.size() - pos_; }
  size_t position() const { return pos_; }
  // Throws unless all bytes were consumed.
  void ExpectEnd() const;
  // Throws FileError(label, "malformed payload at byte N: what").
  [[noreturn]] void Fail(const std::string& what) const;
  const std::string& label() const { return label_; }

 private:
  void Need(size_t n, const char* what) const;
  std::string_view bytes_;
  std::string label_;
  size_t pos_ = 0;
};

// Total size of the container framing around the payload.
inline constexpr size_t kContainerHeaderBytes = 24;
inline constexpr size_t kContainerTrailerBytes = 8;

// Frames *payload* as a container with the 8-byte *magic* and *version*.
std::string WrapContainer(std::string_view magic, uint32_t version, std::string_view payload);

// Checks framing, magic, version and checksum of *bytes* and returns a view of the payload.
// *kind* names the expected format in messages (e.g. "stormer net file"); *label* is the file.
std::string_view UnwrapContainer(std::string_view bytes, std::string_view magic, uint32_t version,
                                 std::string_view kind, const std::string& label);

// The size caps of the files librl reads: net files (the shipped ones are under 300 KiB) and
// checkpoints (an NFQ checkpoint holds every transition seen, about 10 KiB per training episode).
inline constexpr size_t kMaxNetFileBytes = 256 * io::kMiB;
inline constexpr size_t kMaxCheckpointBytes = size_t{8} << 30;

// Reads a whole regular file of at most *max_bytes*; throws FileError if it cannot be opened or
// read, is not a regular file or is larger.
std::string ReadFileBytes(const std::string& path, size_t max_bytes = kMaxNetFileBytes);

// Writes *bytes* to *path* atomically (libio/atomic_file.h). On failure the temporary file is
// removed, *path* is untouched and FileError thrown.
void WriteFileAtomic(const std::string& path, std::string_view bytes);

}  // namespace stormer::rl
