// End-to-end tests of the command-line tools' input checks (apps/cli.h): every bad flag value
// gives exit code 2 and exactly one line on stderr that names the flag (or the file), never a
// hang, a crash, an exception trace or an echo of a huge value.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

struct Run {
  int code = -1;
  std::string err;
};

// Runs `command` (a tool in the build's bin directory plus arguments) with a time limit that
// only guards against hangs; captures stderr.
Run Tool(const std::string& command) {
  const std::string err_path = std::filesystem::temp_directory_path().string() + "/cli_test_" +
                               std::to_string(::getpid()) + ".err";
  const std::string full =
      "timeout 60 " + std::string(STORMER_BIN_DIR) + "/" + command + " >/dev/null 2>" + err_path;
  const int status = std::system(full.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* f = std::fopen(err_path.c_str(), "r")) {
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) r.err.append(buf, n);
    std::fclose(f);
  }
  std::filesystem::remove(err_path);
  return r;
}

void ExpectBadInput(const std::string& command, const std::string& mention) {
  const Run r = Tool(command);
  EXPECT_EQ(r.code, 2) << command << "\n" << r.err;
  ASSERT_FALSE(r.err.empty()) << command;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << command << ": not one line:\n" << r.err;
  EXPECT_LT(r.err.size(), 400u) << command;
  EXPECT_NE(r.err.find(mention), std::string::npos) << command << "\n" << r.err;
}

TEST(CliTest, BenchmarkRejectsBadNumbers) {
  ExpectBadInput("benchmark --sim --seconds nan", "--seconds");
  ExpectBadInput("benchmark --sim --seconds -1", "--seconds");
  ExpectBadInput("benchmark --sim --threads 100000", "--threads");
  ExpectBadInput("benchmark --sim --batch-worlds 2000000000", "--batch-worlds");
  ExpectBadInput("benchmark --skill kick --episodes 0", "--episodes");
  ExpectBadInput("benchmark --train kick --seed -1", "--seed");
  ExpectBadInput("benchmark --skill nope", "--skill");
  ExpectBadInput("benchmark --bogus", "--bogus");
  ExpectBadInput("benchmark --skill kick --variants 1.7 --presets v19", "1.7");
  ExpectBadInput("benchmark --sim --preset /tmp", "/tmp");
}

TEST(CliTest, BenchmarkListFlagsRefuseEmptyAndRepeatedItems) {
  // An empty table with exit 0, or every row twice, used to be printed.
  ExpectBadInput("benchmark --tasks ''", "--tasks: empty list");
  ExpectBadInput("benchmark --tasks 2v1,2v1", "--tasks 2v1,2v1: 2v1 is given twice");
  ExpectBadInput("benchmark --tasks 2v1,,2v2", "an empty item");
  ExpectBadInput("benchmark --skill kick --variants 2.5,2.5", "2.5 is given twice");
  ExpectBadInput("benchmark --skill kick --presets ''", "--presets: empty list");
}

TEST(CliTest, TrainKickRejectsBadSettings) {
  ExpectBadInput("train-kick --lr abc", "--lr");
  ExpectBadInput("train-kick --lr nan", "--lr");
  ExpectBadInput("train-kick --lr 1e400", "--lr");
  ExpectBadInput("train-kick --encoding K3", "--encoding");
  ExpectBadInput("train-kick --seed -1", "--seed");
  ExpectBadInput("train-kick --threads 100000", "--threads");
  ExpectBadInput("train-kick --cycles 0", "--cycles");
  ExpectBadInput("train-kick --hidden 20,", "--hidden");
  ExpectBadInput("train-kick --class 7", "--class");
  ExpectBadInput("train-kick --trials " + std::string(100000, '9'), "--trials");
  ExpectBadInput("train-kick --preset /tmp --cycles 1", "/tmp");
  ExpectBadInput("train-skill --skill nope", "--skill");
}

TEST(CliTest, DemoRejectsBadFlags) {
  ExpectBadInput("demo --bogus", "--bogus");
  ExpectBadInput("demo --seed -1", "--seed");
  ExpectBadInput("demo --cycles 0", "--cycles");
}

}  // namespace

TEST(CliTest, TacticsToolsRejectBadInput) {
  ExpectBadInput("train-2v1 --learner sarsa", "--learner");
  ExpectBadInput("train-2v1 --episodes 0", "--episodes");
  ExpectBadInput("train-2v2 --threads 100000", "--threads");
  ExpectBadInput("train-2v2 --lr nan", "--lr");
  ExpectBadInput("train-2v1 --hidden 16,x", "--hidden");
  ExpectBadInput("train-2v1 --task 2v2", "--task");
  ExpectBadInput("train-2v1 --resume --checkpoint /nonexistent/x.ckpt", "/nonexistent/x.ckpt");
  ExpectBadInput("train-ppq --task 5v1", "--task");
  ExpectBadInput("train-attack --task 5v1", "--task");
  ExpectBadInput("train-attack --task 3v2 --learner sarsa", "--learner");
  ExpectBadInput("benchmark --tactics --tasks 2v1,5v1", "--tasks");
  ExpectBadInput("train-ppq --situations 1", "--situations");
  ExpectBadInput("benchmark --tactics --rcg-episodes -1", "--rcg-episodes");
  ExpectBadInput("benchmark --tactics --nets-dir /nonexistent", "/nonexistent");
}
