// Tests of librl/binary_io.cc: FNV-1a known answers, encoding round trips, bounds checks,
// container framing and atomic writes.
#include "librl/binary_io.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "tests/librl/temp_path.h"

namespace stormer::rl {
namespace {

std::string TempPath(const std::string& name) { return testing::TempPath("binary_io", name); }

TEST(Fnv1a64, KnownAnswers) {
  // Reference values of the FNV-1a 64-bit hash.
  EXPECT_EQ(Fnv1a64(""), 0xCBF29CE484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xAF63DC4C8601EC8CULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171F73967E8ULL);
}

TEST(ByteIo, RoundTripIsBitExact) {
  ByteWriter w;
  w.U8(0xAB);
  w.U32(0xDEADBEEF);
  w.U64(0x0123456789ABCDEFULL);
  w.I64(-5);
  w.F64(-0.0);
  w.F64(std::numeric_limits<double>::quiet_NaN());
  w.F64(0.1);
  w.String("hello");
  w.String("");
  ByteReader r(w.bytes(), "mem");
  EXPECT_EQ(r.U8(), 0xAB);
  EXPECT_EQ(r.U32(), 0xDEADBEEFu);
  EXPECT_EQ(r.U64(), 0x0123456789ABCDEFULL);
  EXPECT_EQ(r.I64(), -5);
  const double neg_zero = r.F64();
  EXPECT_EQ(neg_zero, 0.0);
  EXPECT_TRUE(std::signbit(neg_zero));
  EXPECT_TRUE(std::isnan(r.F64()));
  EXPECT_EQ(r.F64(), 0.1);
  EXPECT_EQ(r.String(), "hello");
  EXPECT_EQ(r.String(), "");
  EXPECT_NO_THROW(r.ExpectEnd());
  // Little-endian layout.
  ByteWriter le;
  le.U32(0x01020304);
  EXPECT_EQ(le.bytes(), std::string("\x04\x03\x02\x01", 4));
}

TEST(ByteIo, ReadsPastTheEndThrow) {
  ByteWriter w;
  w.U32(100);  // a string length larger than the data
  ByteReader r(w.bytes(), "label.bin");
  try {
    r.String();
    FAIL() << "no exception";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("label.bin"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), "label.bin");
  }
  ByteReader r2(std::string("\x01\x02", 2), "x");
  EXPECT_THROW(r2.U32(), FileError);
  ByteWriter counts;
  counts.U32(1000);
  ByteReader r3(counts.bytes(), "x");
  EXPECT_THROW(r3.Count(8, 1u << 20, "thing"), FileError);  // 8000 bytes do not fit
  ByteReader r4(counts.bytes(), "x");
  EXPECT_THROW(r4.Count(0, 10, "thing"), FileError);  // over the limit
}

TEST(Container, RoundTripAndChecks) {
  const std::string c = WrapContainer("TESTMAG1", 3, "payload");
  EXPECT_EQ(c.size(), kContainerHeaderBytes + 7 + kContainerTrailerBytes);
  EXPECT_EQ(UnwrapContainer(c, "TESTMAG1", 3, "test file", "f"), "payload");
  EXPECT_THROW(UnwrapContainer(c, "OTHERMAG", 3, "test file", "f"), FileError);
  EXPECT_THROW(UnwrapContainer(c, "TESTMAG1", 4, "test file", "f"), FileError);
  EXPECT_THROW(UnwrapContainer("", "TESTMAG1", 3, "test file", "f"), FileError);
  for (size_t i = 0; i < c.size(); ++i) {
    std::string flipped = c;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x01);
    EXPECT_THROW(UnwrapContainer(flipped, "TESTMAG1", 3, "test file", "f"), FileError)
        << "byte " << i;
    EXPECT_THROW(UnwrapContainer(c.substr(0, i), "TESTMAG1", 3, "test file", "f"), FileError)
        << "length " << i;
  }
  EXPECT_THROW(UnwrapContainer(c + "x", "TESTMAG1", 3, "test file", "f"), FileError);
}

TEST(ReadFileBytes, DirectoryIsAnErrorNamingIt) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    ReadFileBytes(dir);
    ADD_FAILURE() << "a directory was read";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
}

TEST(WriteFileAtomic, WritesReplacesAndLeavesNoTemporary) {
  const std::string path = TempPath("atomic.bin");
  WriteFileAtomic(path, "first");
  EXPECT_EQ(ReadFileBytes(path), "first");
  WriteFileAtomic(path, std::string("second\0with nul", 15));
  EXPECT_EQ(ReadFileBytes(path), std::string("second\0with nul", 15));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp." + std::to_string(::getpid())));
  std::filesystem::remove(path);
  EXPECT_THROW(ReadFileBytes(path), FileError);
  EXPECT_THROW(WriteFileAtomic("/nonexistent-dir-librl/x.bin", "data"), FileError);
}

TEST(WriteFileAtomic, RemovesTemporariesOfKilledWritersOnly) {
  const std::string path = TempPath("stale.bin");
  // A writer that died: a child process that has exited (its pid is not reused at once).
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  int status = 0;
  ::waitpid(child, &status, 0);
  const std::string dead = path + ".tmp." + std::to_string(child);
  const std::string alive = path + ".tmp.1";  // pid 1 always exists
  WriteFileAtomic(dead, "torn");
  WriteFileAtomic(alive, "in progress");
  WriteFileAtomic(path, "new");
  EXPECT_FALSE(std::filesystem::exists(dead));
  EXPECT_TRUE(std::filesystem::exists(alive));
  EXPECT_EQ(ReadFileBytes(path), "new");
  std::filesystem::remove(alive);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace stormer::rl
