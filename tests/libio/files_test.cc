// Tests of libio/files.cc: reading only regular files, under a size cap; the byte-order mark;
// cutting quoted text.
#include "libio/files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "tests/libio/io_test_util.h"

namespace stormer::io {
namespace {

using testing::Scratch;
using testing::WriteText;

std::string ErrorOf(const std::string& path, size_t cap) {
  try {
    ReadFile(path, cap);
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  ADD_FAILURE() << "no error reading " << path;
  return "";
}

TEST(ReadFileTest, ReadsAWholeRegularFileWithNulBytes) {
  const Scratch dir;
  const std::string bytes("one\0two\r\nthree", 14);
  WriteText(dir.File("a"), bytes);
  EXPECT_EQ(ReadFile(dir.File("a"), 14), bytes);
  WriteText(dir.File("empty"), "");
  EXPECT_EQ(ReadFile(dir.File("empty"), 0), "");
}

TEST(ReadFileTest, RefusesAFileOverTheCapNamingTheCap) {
  const Scratch dir;
  WriteText(dir.File("a"), std::string(1025, 'x'));
  EXPECT_EQ(ErrorOf(dir.File("a"), 1024),
            dir.File("a") + ": is larger than the 1.0 KiB such a file may have (1025 bytes)");
  EXPECT_EQ(ReadFile(dir.File("a"), 1025).size(), 1025u);
}

TEST(ReadFileTest, RefusesDirectoriesDevicesPipesAndMissingFilesBeforeReading) {
  const Scratch dir;
  EXPECT_EQ(ErrorOf(dir.path().string(), 100),
            dir.path().string() + ": is a directory, not a regular file");
  // /dev/zero never ends: refused without reading a byte.
  EXPECT_EQ(ErrorOf("/dev/zero", kMiB), "/dev/zero: is a character device, not a regular file");
  // A named pipe without a writer: the open must not block.
  ASSERT_EQ(::mkfifo(dir.File("fifo").c_str(), 0600), 0);
  EXPECT_EQ(ErrorOf(dir.File("fifo"), 100),
            dir.File("fifo") + ": is a named pipe (FIFO), not a regular file");
  EXPECT_EQ(ErrorOf(dir.File("missing"), 100),
            dir.File("missing") + ": cannot open for reading: No such file or directory");
  // A link to a regular file reads the file.
  WriteText(dir.File("target"), "t");
  std::filesystem::create_symlink(dir.File("target"), dir.File("link"));
  EXPECT_EQ(ReadFile(dir.File("link"), 10), "t");
}

TEST(SkipUtf8BomTest, SkipsOnlyALeadingMark) {
  EXPECT_EQ(SkipUtf8Bom("\xEF\xBB\xBF"
                        "a = 1"),
            "a = 1");
  EXPECT_EQ(SkipUtf8Bom("a = 1"), "a = 1");
  EXPECT_EQ(SkipUtf8Bom("\xEF\xBB"), "\xEF\xBB");
  EXPECT_EQ(SkipUtf8Bom("x\xEF\xBB\xBF"), "x\xEF\xBB\xBF");
  EXPECT_EQ(SkipUtf8Bom(""), "");
}

TEST(ClipTest, CutsLongTextAndHidesControlCharacters) {
  EXPECT_EQ(Clip("short"), "short");
  const std::string huge(10 * kMiB, 'v');  // a conf's 10 MB value
  const std::string clipped = Clip(huge);
  EXPECT_LT(clipped.size(), 100u);
  EXPECT_EQ(clipped, std::string(57, 'v') + "... (10485703 more bytes)");
  EXPECT_EQ(Clip("a\nb\tc\x7f"), "a?b?c?");
  EXPECT_EQ(Clip("abcdef", 4), "a... (5 more bytes)");
}

TEST(SizeTextTest, PicksAUnit) {
  EXPECT_EQ(SizeText(300), "300 bytes");
  EXPECT_EQ(SizeText(12 * kKiB), "12.0 KiB");
  EXPECT_EQ(SizeText(3 * kMiB / 2), "1.5 MiB");
}

}  // namespace
}  // namespace stormer::io
