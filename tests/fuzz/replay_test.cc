// Replays every seed input (tests/fuzz/corpus/<target>/) and every input a fuzzing run ever
// flagged (tests/fuzz/regressions/<target>/) through the fuzz targets of fuzz_targets.h, in the
// normal build (no clang, no libFuzzer): each must run without a crash and without an exception
// other than the parser's documented one (which the target itself absorbs).
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = fs::path(STORMER_SOURCE_DIR) / "tests" / "fuzz";

// The regular files under dir, sorted; none if dir does not exist.
std::vector<fs::path> FilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file()) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs every file of `dir` through the target; returns how many ran.
int Replay(const FuzzTarget& target, const fs::path& dir) {
  int count = 0;
  for (const fs::path& file : FilesIn(dir)) {
    ++count;
    try {
      target.run(ReadBytes(file));
    } catch (const std::exception& e) {
      ADD_FAILURE() << file.string() << ": " << e.what();
    } catch (...) {
      ADD_FAILURE() << file.string() << ": a non-std exception";
    }
  }
  return count;
}

class FuzzReplayTest : public ::testing::TestWithParam<FuzzTarget> {};

}  // namespace

// Test names and messages show a target by its name.
void PrintTo(const FuzzTarget& target, std::ostream* os) { *os << target.name; }

namespace {

TEST_P(FuzzReplayTest, SeedCorpusRunsCleanly) {
  const int n = Replay(GetParam(), kFuzzDir / "corpus" / GetParam().name);
  EXPECT_GE(n, 3) << "the seed corpus of " << GetParam().name << " is missing or too small";
}

TEST_P(FuzzReplayTest, RegressionsRunCleanly) {
  Replay(GetParam(), kFuzzDir / "regressions" / GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(AllTargets, FuzzReplayTest, ::testing::ValuesIn(FuzzTargets()),
                         [](const ::testing::TestParamInfo<FuzzTarget>& info) {
                           return std::string(info.param.name);
                         });

// The target machinery itself flags what it should: a multi-line or misattributed error.
TEST(FuzzCheckTest, OneLineErrorCheck) {
  EXPECT_NO_THROW(CheckOneLineError("a.conf:3: bad value", "a.conf:"));
  EXPECT_THROW(CheckOneLineError("a.conf:3: bad\nvalue", "a.conf:"), FuzzFinding);
  EXPECT_THROW(CheckOneLineError("b.conf:3: bad value", "a.conf:"), FuzzFinding);
}

}  // namespace
}  // namespace stormer::fuzz
