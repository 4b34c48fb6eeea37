// Tests of librl/net_file.cc: bit-exact round trips (memory and disk) and every way a net file
// can be broken: missing, empty, truncated at every length, any single byte flipped, wrong magic,
// wrong version, and a well-framed but malformed payload.
#include "librl/net_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "librl/binary_io.h"
#include "librl/rng.h"
#include "tests/librl/temp_path.h"

namespace stormer::rl {
namespace {

std::string TempPath(const std::string& name) { return testing::TempPath("net_file", name); }

void WriteRaw(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

NetFile SampleFile() {
  NetFile file;
  for (int k = 0; k < 2; ++k) {
    Net net = Net::Mlp(3, {4 + k}, 1, Activation::kTanh, Activation::kLogistic);
    Rng rng(10 + k);
    net.InitUniform(0.5, &rng);
    net.SetInputScale(0, 0.2, 0.3);
    net.SetInputScale(2, 2.0);
    // Values whose decimal printing would not round-trip.
    net.mutable_params()[0] = 0.1 + 0.2;
    net.mutable_params()[1] = std::numeric_limits<double>::denorm_min();
    net.mutable_params()[2] = -0.0;
    file.nets.push_back(net);
  }
  Net deep({3, 2, 2, 1}, {Activation::kLinear, Activation::kLogistic, Activation::kLinear});
  file.nets.push_back(deep);
  file.feature_names = {"ball_x", "ball_y", "speed"};
  file.params_hash = 0xFEEDFACECAFEBEEFULL;
  file.metadata = {{"skill", "kick"}, {"updates", "150000"}, {"note", std::string("a\0b", 3)}};
  return file;
}

void ExpectSame(const NetFile& a, const NetFile& b) {
  ASSERT_EQ(a.nets.size(), b.nets.size());
  for (size_t k = 0; k < a.nets.size(); ++k) {
    EXPECT_TRUE(a.nets[k] == b.nets[k]) << "net " << k;
    // Bit patterns too (== treats -0.0 == 0.0).
    for (int i = 0; i < a.nets[k].num_params(); ++i) {
      EXPECT_EQ(std::signbit(a.nets[k].params()[i]), std::signbit(b.nets[k].params()[i]));
    }
  }
  EXPECT_EQ(a.feature_names, b.feature_names);
  EXPECT_EQ(a.params_hash, b.params_hash);
  EXPECT_EQ(a.metadata, b.metadata);
}

// Expects DecodeNetFile(bytes) to throw a FileError whose message contains *label* and *what*.
void ExpectRejected(const std::string& bytes, const std::string& what, const std::string& label) {
  try {
    DecodeNetFile(bytes, label);
    FAIL() << "accepted; expected: " << what;
  } catch (const FileError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(label), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(NetFile, RoundTripInMemoryIsBitExact) {
  const NetFile file = SampleFile();
  const std::string bytes = EncodeNetFile(file);
  ExpectSame(DecodeNetFile(bytes, "mem"), file);
  EXPECT_EQ(EncodeNetFile(DecodeNetFile(bytes, "mem")), bytes);
  EXPECT_EQ(file.Metadata("updates"), "150000");
  EXPECT_EQ(file.Metadata("missing", "none"), "none");
}

TEST(NetFile, RoundTripOnDiskIsBitExact) {
  const std::string path = TempPath("round.net");
  const NetFile file = SampleFile();
  SaveNetFile(path, file);
  ExpectSame(LoadNetFile(path), file);
  EXPECT_EQ(ReadFileBytes(path), EncodeNetFile(file));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp." + std::to_string(::getpid())));
  // Saving again replaces the file atomically.
  NetFile other = file;
  other.params_hash = 1;
  SaveNetFile(path, other);
  EXPECT_EQ(LoadNetFile(path).params_hash, 1u);
  std::filesystem::remove(path);
}

TEST(NetFile, MissingFile) {
  const std::string path = TempPath("missing.net");
  try {
    LoadNetFile(path);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(NetFile, EmptyFile) {
  const std::string path = TempPath("empty.net");
  WriteRaw(path, "");
  try {
    LoadNetFile(path);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos);
  }
  std::filesystem::remove(path);
}

TEST(NetFile, TruncatedAtEveryLength) {
  const std::string bytes = EncodeNetFile(SampleFile());
  for (size_t n = 1; n < bytes.size(); ++n) {
    ExpectRejected(bytes.substr(0, n), "truncated", "cut.net");
  }
  // A few on disk, through LoadNetFile.
  for (size_t n : {size_t{5}, size_t{30}, bytes.size() / 2, bytes.size() - 1}) {
    const std::string path = TempPath("cut.net");
    WriteRaw(path, bytes.substr(0, n));
    EXPECT_THROW(LoadNetFile(path), FileError) << n;
    std::filesystem::remove(path);
  }
}

TEST(NetFile, AnyFlippedByteIsDetected) {
  const std::string bytes = EncodeNetFile(SampleFile());
  for (size_t i = 0; i < bytes.size(); ++i) {
    for (unsigned char mask : {0x01, 0x80}) {
      std::string flipped = bytes;
      flipped[i] = static_cast<char>(static_cast<unsigned char>(flipped[i]) ^ mask);
      EXPECT_THROW(DecodeNetFile(flipped, "flip.net"), FileError) << "byte " << i;
    }
  }
  // A flipped payload byte is reported as a checksum mismatch.
  std::string flipped = bytes;
  flipped[kContainerHeaderBytes + 40] ^= 0x10;
  ExpectRejected(flipped, "checksum", "flip.net");
}

TEST(NetFile, WrongMagic) {
  std::string bytes = EncodeNetFile(SampleFile());
  bytes.replace(0, 8, "PNG\r\n\x1a\n\0", 8);
  ExpectRejected(bytes, "bad magic", "image.png");
  ExpectRejected(std::string(100, 'x'), "bad magic", "text.txt");
}

TEST(NetFile, WrongVersion) {
  // A well-formed container (valid checksum) of a future version.
  ByteWriter payload;
  payload.U32(0);
  const std::string bytes = WrapContainer(kNetFileMagic, kNetFileVersion + 1, payload.bytes());
  ExpectRejected(bytes, "version " + std::to_string(kNetFileVersion + 1), "future.net");
}

TEST(NetFile, MalformedPayloadWithValidChecksum) {
  {  // No net at all.
    ByteWriter p;
    p.U32(0);
    ExpectRejected(WrapContainer(kNetFileMagic, kNetFileVersion, p.bytes()), "no net", "a.net");
  }
  {  // A parameter count that does not match the topology.
    ByteWriter p;
    p.U32(1);
    p.U32(2);
    p.U32(2);
    p.U32(1);
    p.U8(static_cast<uint8_t>(Activation::kLogistic));
    for (int i = 0; i < 4; ++i) p.F64(1.0);
    p.U32(2);  // should be 3
    p.F64(0.0);
    p.F64(0.0);
    p.U32(0);
    p.U64(0);
    p.U32(0);
    ExpectRejected(WrapContainer(kNetFileMagic, kNetFileVersion, p.bytes()), "parameter count",
                   "b.net");
  }
  {  // An unknown activation id.
    ByteWriter p;
    p.U32(1);
    p.U32(2);
    p.U32(1);
    p.U32(1);
    p.U8(9);
    ExpectRejected(WrapContainer(kNetFileMagic, kNetFileVersion, p.bytes()), "activation", "c.net");
  }
  {  // A huge layer count must not allocate, just fail.
    ByteWriter p;
    p.U32(1);
    p.U32(0xFFFFFFFF);
    ExpectRejected(WrapContainer(kNetFileMagic, kNetFileVersion, p.bytes()), "layer", "d.net");
  }
  {  // A small file whose topology claims two million weights: refused before allocating them.
    ByteWriter p;
    p.U32(1);
    p.U32(3);
    p.U32(1000);
    p.U32(1000);
    p.U32(1000);
    p.U8(static_cast<uint8_t>(Activation::kTanh));
    p.U8(static_cast<uint8_t>(Activation::kLogistic));
    ExpectRejected(WrapContainer(kNetFileMagic, kNetFileVersion, p.bytes()), "more bytes", "f.net");
  }
  {  // A non-finite weight.
    NetFile file = SampleFile();
    Eigen::VectorXd w = file.nets[0].params();
    w[1] = std::numeric_limits<double>::quiet_NaN();
    file.nets[0].set_params(w);
    ByteWriter p;
    p.U32(1);
    WriteNet(file.nets[0], &p);
    p.U32(0);
    p.U64(0);
    p.U32(0);
    ExpectRejected(WrapContainer(kNetFileMagic, kNetFileVersion, p.bytes()), "not finite", "g.net");
  }
  {  // Trailing garbage after a valid payload.
    const NetFile file = SampleFile();
    const std::string good = EncodeNetFile(file);
    std::string payload(good.substr(kContainerHeaderBytes,
                                    good.size() - kContainerHeaderBytes - kContainerTrailerBytes));
    payload += "junk";
    ExpectRejected(WrapContainer(kNetFileMagic, kNetFileVersion, payload), "trailing", "e.net");
  }
}

TEST(NetFile, EncodeRejectsInconsistentContents) {
  NetFile empty;
  EXPECT_THROW(EncodeNetFile(empty), std::invalid_argument);
  NetFile mixed = SampleFile();
  mixed.nets.push_back(Net::Mlp(2, {3}, 1, Activation::kTanh, Activation::kLogistic));
  EXPECT_THROW(EncodeNetFile(mixed), std::invalid_argument);
  NetFile names = SampleFile();
  names.feature_names.pop_back();
  EXPECT_THROW(EncodeNetFile(names), std::invalid_argument);
  // A diverged net is never written: the error names the file, and nothing is on disk.
  NetFile nan = SampleFile();
  Eigen::VectorXd w = nan.nets[0].params();
  w[0] = std::numeric_limits<double>::infinity();
  nan.nets[0].set_params(w);
  EXPECT_THROW(EncodeNetFile(nan), std::invalid_argument);
  const std::string path = TempPath("nan.net");
  try {
    SaveNetFile(path, nan);
    ADD_FAILURE() << "a net with an infinite weight was written";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace stormer::rl
