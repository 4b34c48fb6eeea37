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

TEST(ClipTest, KeepsShortTextCutsLongTextEscapesControls) {
  EXPECT_EQ(Clip(""), "");
  EXPECT_EQ(Clip("0.94"), "0.94");
  EXPECT_EQ(Clip(std::string(40, 'x')), std::string(40, 'x'));
  EXPECT_EQ(Clip(std::string(41, 'x')), std::string(37, 'x') + "...");
  EXPECT_EQ(Clip(std::string(10u << 20, 'x')), std::string(37, 'x') + "...");
  EXPECT_EQ(Clip(std::string("a\nb\x7f\0c", 6)), "a\\x0ab\\x7f\\x00c");
  // Never cut inside a UTF-8 sequence or an escape.
  EXPECT_EQ(Clip(std::string(36, 'x') + "\xc3\xa9" + std::string(10, 'y')),
            std::string(36, 'x') + "...");
  EXPECT_EQ(Clip(std::string(35, 'x') + "\xe2\x82\xac" + std::string(10, 'y')),
            std::string(35, 'x') + "...");
  EXPECT_EQ(Clip(std::string(35, 'x') + "\n" + std::string(10, 'y')), std::string(35, 'x') + "...");
  EXPECT_EQ(Clip(std::string(30, 'x') + "\xc3\xa9"), std::string(30, 'x') + "\xc3\xa9");
}

TEST(ClipTest, TakesOtherLengths) {
  EXPECT_EQ(Clip("abcdef", 4), "a...");
  EXPECT_EQ(Clip("abcd", 4), "abcd");
  EXPECT_LT(Clip(std::string(10 * kMiB, 'v'), 120).size(), 121u);
}

TEST(SizeTextTest, PicksAUnit) {
  EXPECT_EQ(SizeText(300), "300 bytes");
  EXPECT_EQ(SizeText(12 * kKiB), "12.0 KiB");
  EXPECT_EQ(SizeText(3 * kMiB / 2), "1.5 MiB");
}

}  // namespace
}  // namespace stormer::io
