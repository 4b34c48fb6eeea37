// Reading the project's input files safely, and the error every file problem is reported with.
// Shared by libsim (conf files, traces, .rcg logs) and librl (net files, checkpoints); standard
// library and POSIX only, nothing about soccer or learning.
//
// A file is read only if it is a regular file (a directory, a device such as /dev/zero, a named
// pipe or a socket is refused before anything is read, so that nothing can block or grow without
// end) and only up to a size cap given by the caller: a larger file is refused naming its size.
// Text files may start with a UTF-8 byte-order mark, which some editors write.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace stormer::io {

/// A file that cannot be used: what() is one line, "FILE: what is wrong".
class FileError : public std::runtime_error {
 public:
  FileError(const std::string& file, const std::string& what);
  /// The file (or the caller's label for in-memory data) the error is about.
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

inline constexpr size_t kKiB = size_t{1} << 10;
inline constexpr size_t kMiB = size_t{1} << 20;

/// The whole content of the regular file *path*; throws FileError if it is missing, is not a
/// regular file (naming what it is), cannot be read, or holds more than *max_bytes* bytes.
std::string ReadFile(const std::string& path, size_t max_bytes);

/// *text* without a leading UTF-8 byte-order mark (EF BB BF), if it has one.
std::string_view SkipUtf8Bom(std::string_view text);

/// *text* made safe and short for quoting in a one-line message: control bytes escaped as \xNN,
/// and a text longer than *max_chars* bytes cut at a UTF-8 character boundary to at most
/// max_chars - 3 bytes followed by "..." (so a conf's 10 MB value gives 40 characters).
std::string Clip(std::string_view text, size_t max_chars = 40);

/// What the file-system object *mode* (a stat st_mode) is, for messages: "a directory", "a
/// character device", "a named pipe (FIFO)", ... ("a regular file" for one).
std::string DescribeFileType(unsigned mode);

/// "1.5 MiB", "12 KiB", "300 bytes": a size for messages.
std::string SizeText(size_t bytes);

}  // namespace stormer::io
