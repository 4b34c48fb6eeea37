// Tests of librl/checkpoint.cc: round trip, every corruption case, the compatibility check, and
// the refusal of a fresh run to overwrite an existing checkpoint.
#include "librl/checkpoint.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "librl/binary_io.h"
#include "librl/rng.h"
#include "tests/librl/temp_path.h"

namespace stormer::rl {
namespace {

std::string TempPath(const std::string& name) { return testing::TempPath("checkpoint", name); }

TrainerCheckpoint Sample() {
  TrainerCheckpoint c;
  c.trainer = "rtdp";
  c.settings_hash = 123;
  c.params_hash = 456;
  for (int k = 0; k < 2; ++k) {
    Net net = Net::Mlp(2, {3}, 1, Activation::kTanh, Activation::kLogistic);
    Rng rng(k);
    net.InitUniform(0.5, &rng);
    c.nets.push_back(net);
  }
  c.state = std::string("\x01\x02\x00\x03", 4);
  c.metadata = {{"cycle", "2"}};
  return c;
}

TEST(Checkpoint, RoundTrip) {
  const TrainerCheckpoint c = Sample();
  const std::string path = TempPath("a.ckpt");
  SaveCheckpoint(path, c);
  const TrainerCheckpoint d = LoadCheckpoint(path);
  EXPECT_EQ(d.trainer, c.trainer);
  EXPECT_EQ(d.settings_hash, c.settings_hash);
  EXPECT_EQ(d.params_hash, c.params_hash);
  ASSERT_EQ(d.nets.size(), 2u);
  EXPECT_TRUE(d.nets[0] == c.nets[0]);
  EXPECT_TRUE(d.nets[1] == c.nets[1]);
  EXPECT_EQ(d.state, c.state);
  EXPECT_EQ(d.metadata, c.metadata);
  EXPECT_EQ(d.source, path);
  std::filesystem::remove(path);
}

TEST(Checkpoint, EveryCorruptionIsRejected) {
  const std::string bytes = EncodeCheckpoint(Sample());
  EXPECT_THROW(DecodeCheckpoint("", "x"), FileError);
  for (size_t n = 1; n < bytes.size(); ++n) {
    EXPECT_THROW(DecodeCheckpoint(bytes.substr(0, n), "x"), FileError) << n;
  }
  for (size_t i = 0; i < bytes.size(); ++i) {
    std::string flipped = bytes;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x04);
    EXPECT_THROW(DecodeCheckpoint(flipped, "x"), FileError) << i;
  }
  // A net file is not a checkpoint.
  std::string foreign = bytes;
  foreign.replace(0, 8, "STRMNET1");
  try {
    DecodeCheckpoint(foreign, "model.net");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("model.net"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("bad magic"), std::string::npos);
  }
  const std::string future = WrapContainer(kCheckpointMagic, kCheckpointVersion + 1, "");
  EXPECT_THROW(DecodeCheckpoint(future, "x"), FileError);
  EXPECT_THROW(LoadCheckpoint(TempPath("missing.ckpt")), FileError);
}

TEST(Checkpoint, CompatibilityCheck) {
  const TrainerCheckpoint c = Sample();
  EXPECT_NO_THROW(CheckCheckpointCompatible(c, "rtdp", 123, c.nets));
  EXPECT_THROW(CheckCheckpointCompatible(c, "fvi", 123, c.nets), FileError);
  EXPECT_THROW(CheckCheckpointCompatible(c, "rtdp", 124, c.nets), FileError);
  std::vector<Net> fewer{c.nets[0]};
  EXPECT_THROW(CheckCheckpointCompatible(c, "rtdp", 123, fewer), FileError);
  std::vector<Net> other{c.nets[0], Net::Mlp(2, {4}, 1, Activation::kTanh, Activation::kLogistic)};
  EXPECT_THROW(CheckCheckpointCompatible(c, "rtdp", 123, other), FileError);
}

TEST(Checkpoint, AnExistingCheckpointIsRefusedNamingTheFileAndTheWayOut) {
  const std::string path = TempPath("earlier.ckpt");
  std::filesystem::remove_all(path);
  EXPECT_NO_THROW(RefuseExistingCheckpoint(path));  // nothing there: a fresh run may start
  SaveCheckpoint(path, Sample());
  try {
    RefuseExistingCheckpoint(path);
    FAIL() << "existing checkpoint accepted";
  } catch (const FileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_NE(what.find("--resume"), std::string::npos) << what;
    EXPECT_NE(what.find("remove"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  // The file is untouched.
  EXPECT_EQ(LoadCheckpoint(path).state, Sample().state);
  std::filesystem::remove(path);
  // Whatever sits at the path counts: an empty file, a directory.
  std::ofstream(path).close();
  EXPECT_THROW(RefuseExistingCheckpoint(path), FileError);
  std::filesystem::remove(path);
  std::filesystem::create_directory(path);
  EXPECT_THROW(RefuseExistingCheckpoint(path), FileError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace stormer::rl
