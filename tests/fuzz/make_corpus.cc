// Writes the valid seed inputs of tests/fuzz/corpus/ with the project's own writers
// (ParamsToConf's syntax, EncodeNetFile, EncodeCheckpoint, FormatCommand, RcgWriter, CurveCsv),
// each prefixed with the framing byte its target expects (fuzz_targets.h). The near-valid seeds
// (truncations, out-of-range values) and the trace-file lines are written by hand or cut from
// data/traces; see tests/fuzz/README.md. Usage: fuzz_make_corpus CORPUS_DIR (built by
// -DSTORMER_FUZZ=ON).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "librl/binary_io.h"
#include "librl/checkpoint.h"
#include "librl/learning_curve.h"
#include "librl/net_file.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/rcg_writer.h"
#include "libsim/scenario.h"
#include "libsim/step.h"

namespace {

namespace fs = std::filesystem;
using namespace stormer;

void Write(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary);
  out << bytes;
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

rl::Net SmallNet(int inputs) {
  rl::Net net = rl::Net::Mlp(inputs, {3}, 1, rl::Activation::kTanh, rl::Activation::kLogistic);
  for (int i = 0; i < net.num_params(); ++i) net.mutable_params()[i] = 0.25 * (i - 4);
  return net;
}

// The payload of a container (what the odd framing byte wraps).
std::string Payload(const std::string& file) {
  return file.substr(rl::kContainerHeaderBytes,
                     file.size() - rl::kContainerHeaderBytes - rl::kContainerTrailerBytes);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_corpus CORPUS_DIR\n");
    return 2;
  }
  const fs::path root = argv[1];

  // net_file: a two-net file with feature names and metadata, whole and as a payload.
  rl::NetFile nf;
  nf.nets = {SmallNet(2), SmallNet(2)};
  nf.feature_names = {"x", "y"};
  nf.params_hash = sim::ParamsHash(sim::Params{});
  nf.metadata = {{"task", "kick-2.5"}, {"seed", "1"}};
  const std::string net = rl::EncodeNetFile(nf);
  Write(root / "net_file", "valid_file", std::string(1, '\0') + net);
  Write(root / "net_file", "valid_payload", std::string(1, '\1') + Payload(net));
  Write(root / "net_file", "truncated", std::string(1, '\0') + net.substr(0, net.size() - 12));
  std::string flipped = net;
  flipped[40] ^= 0x10;  // a payload byte: the checksum no longer matches
  Write(root / "net_file", "bad_checksum", std::string(1, '\0') + flipped);

  // checkpoint: one net, trainer state bytes, metadata.
  rl::TrainerCheckpoint ck;
  ck.trainer = "rtdp";
  ck.settings_hash = 0x1234;
  ck.params_hash = nf.params_hash;
  ck.nets = {SmallNet(3)};
  ck.state = std::string("\x01\x00\x00\x00\x02\x00\x00\x00", 8);
  ck.metadata = {{"cycle", "1"}};
  const std::string ckpt = rl::EncodeCheckpoint(ck);
  Write(root / "checkpoint", "valid_file", std::string(1, '\0') + ckpt);
  Write(root / "checkpoint", "valid_payload", std::string(1, '\1') + Payload(ckpt));
  Write(root / "checkpoint", "truncated_payload",
        std::string(1, '\1') + Payload(ckpt).substr(0, Payload(ckpt).size() / 2));

  // command: every kind, as FormatCommand prints it.
  const sim::Command commands[] = {
      sim::Command::Kick(100, -30.5),
      sim::Command::Dash(80, 90),
      sim::Command::DashLegs({true, 100, 0}, {true, 50, -45}),
      sim::Command::Turn(30).WithTurnNeck(-10),
      sim::Command::Catch(45),
      sim::Command::Tackle(10, true),
      sim::Command::Move(-10, 5.5),
  };
  int k = 0;
  for (const sim::Command& c : commands) {
    Write(root / "command", "valid_" + std::to_string(k++), sim::FormatCommand(c));
  }

  // curve_csv: two points without and with the skills' extra columns, exact and readable.
  std::vector<rl::CurvePoint> curve(2);
  for (int i = 0; i < 2; ++i) {
    curve[i].cycle = i + 1;
    curve[i].updates = 1000 * (i + 1);
    curve[i].seconds = 0.5 * (i + 1);
    curve[i].cycle_seconds = 0.5;
    curve[i].progress = {300, 250 + 10 * i, (250.0 + 10 * i) / 300, {0.78, 0.9}, 4.25};
    curve[i].train_success = 0.7;
  }
  Write(root / "curve_csv", "plain_exact", std::string(1, '\0') + rl::CurveCsv(curve, {}, true));
  Write(root / "curve_csv", "plain_readable", std::string(1, '\0') + rl::CurveCsv(curve, {}));
  for (rl::CurvePoint& p : curve) p.extra = {240, 0.8};
  const std::vector<std::string> extra = {"successes_observed", "rate_observed"};
  const std::string with_extra = rl::CurveCsv(curve, extra, true);
  Write(root / "curve_csv", "extra_exact", "\1" + with_extra);
  Write(root / "curve_csv", "extra_short_line", "\1" + with_extra.substr(0, with_extra.size() - 9));

  // rcg: three cycles of a 1v0 world, as RcgWriter writes them.
  sim::Params params;
  params.player_types = 1;  // one player_type line keeps the seed small
  const fs::path tmp = fs::temp_directory_path() / "stormer_corpus.rcg";
  {
    sim::RcgSettings settings;
    settings.start_date = "202601010000";
    sim::RcgWriter writer(tmp.string(), params, settings);
    sim::WorldState s = sim::Make1v0World(params, 1);
    const sim::Command dash = sim::Command::Dash(100);
    for (int t = 0; t < 3; ++t) {
      writer.Write(s);
      sim::Step(params, &s, std::span<const sim::Command>(&dash, 1));
    }
    writer.Close();
  }
  const std::string rcg = ReadBytes(tmp);
  Write(root / "rcg", "valid_1v0", rcg);
  Write(root / "rcg", "header_only", rcg.substr(0, rcg.find('\n') + 1));
  Write(root / "rcg", "truncated", rcg.substr(0, 1000));
  fs::remove(tmp);
  return 0;
}
