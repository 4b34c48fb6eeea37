// Implementation of net file encoding, decoding, saving and loading (see net_file.h).
#include "librl/net_file.h"

#include <cmath>
#include <stdexcept>

namespace stormer::rl {
namespace {

constexpr uint32_t kMaxLayers = 64;
constexpr uint32_t kMaxUnits = 1u << 20;
constexpr uint32_t kMaxNets = 1u << 16;
constexpr uint32_t kMaxStrings = 1u << 20;

}  // namespace

std::string NetFile::Metadata(std::string_view key, std::string_view fallback) const {
  for (const auto& [k, v] : metadata) {
    if (k == key) return v;
  }
  return std::string(fallback);
}

void WriteNet(const Net& net, ByteWriter* out) {
  out->U32(static_cast<uint32_t>(net.sizes().size()));
  for (int s : net.sizes()) out->U32(static_cast<uint32_t>(s));
  for (Activation a : net.activations()) out->U8(static_cast<uint8_t>(a));
  for (int i = 0; i < net.num_inputs(); ++i) out->F64(net.input_scale_pos()[i]);
  for (int i = 0; i < net.num_inputs(); ++i) out->F64(net.input_scale_neg()[i]);
  out->U32(static_cast<uint32_t>(net.num_params()));
  for (int i = 0; i < net.num_params(); ++i) out->F64(net.params()[i]);
}

Net ReadNet(ByteReader* in) {
  const uint32_t layers = in->Count(4, kMaxLayers, "layer");
  if (layers < 2) in->Fail("a net needs at least 2 layers, found " + std::to_string(layers));
  std::vector<int> sizes(layers);
  uint64_t params = 0;
  for (uint32_t l = 0; l < layers; ++l) {
    const uint32_t s = in->U32();
    if (s < 1 || s > kMaxUnits)
      in->Fail("layer " + std::to_string(l) + " has " + std::to_string(s) + " units");
    sizes[l] = static_cast<int>(s);
    if (l > 0)
      params += static_cast<uint64_t>(sizes[l]) * (static_cast<uint64_t>(sizes[l - 1]) + 1);
  }
  if (params > (1u << 30)) in->Fail("implausible parameter count " + std::to_string(params));
  std::vector<Activation> activations(layers - 1);
  for (uint32_t l = 0; l + 1 < layers; ++l) {
    const uint8_t a = in->U8();
    if (a > static_cast<uint8_t>(Activation::kLogistic)) {
      in->Fail("unknown activation id " + std::to_string(a) + " in layer " + std::to_string(l + 1));
    }
    activations[l] = static_cast<Activation>(a);
  }
  // The data must be there before anything is allocated for it: the input scaling, the
  // parameter count and the parameters.
  const uint64_t needed = 16 * static_cast<uint64_t>(sizes[0]) + 4 + 8 * params;
  if (in->remaining() < needed) {
    in->Fail("the topology needs " + std::to_string(needed) + " more bytes, the data ends after " +
             std::to_string(in->remaining()));
  }
  Net net(sizes, activations);
  if (in->remaining() < static_cast<size_t>(2 * 8) * static_cast<size_t>(net.num_inputs())) {
    in->Fail("data ends inside the input scaling");
  }
  std::vector<double> pos(static_cast<size_t>(net.num_inputs()));
  for (double& p : pos) p = in->F64();
  for (int i = 0; i < net.num_inputs(); ++i) net.SetInputScale(i, pos[i], in->F64());
  const uint32_t n = in->Count(8, 1u << 30, "parameter");
  if (n != static_cast<uint32_t>(net.num_params())) {
    in->Fail("parameter count " + std::to_string(n) + " does not match the topology (" +
             std::to_string(net.num_params()) + ")");
  }
  Eigen::Ref<Eigen::VectorXd> p = net.mutable_params();
  for (uint32_t i = 0; i < n; ++i) {
    p[i] = in->F64();
    if (!std::isfinite(p[i])) in->Fail("weight " + std::to_string(i) + " is not finite");
  }
  for (int i = 0; i < net.num_inputs(); ++i) {
    if (!std::isfinite(net.input_scale_pos()[i]) || !std::isfinite(net.input_scale_neg()[i])) {
      in->Fail("input scale " + std::to_string(i) + " is not finite");
    }
  }
  return net;
}

std::string EncodeNetFile(const NetFile& file) {
  if (file.nets.empty()) throw std::invalid_argument("EncodeNetFile: no net");
  const int inputs = file.nets.front().num_inputs();
  for (const Net& net : file.nets) {
    if (net.num_inputs() != inputs || net.num_layers() < 1) {
      throw std::invalid_argument("EncodeNetFile: all nets need the same number of inputs");
    }
  }
  for (size_t k = 0; k < file.nets.size(); ++k) {
    const Net& net = file.nets[k];
    if (!net.params().allFinite() || !net.input_scale_pos().allFinite() ||
        !net.input_scale_neg().allFinite()) {
      throw std::invalid_argument("EncodeNetFile: net " + std::to_string(k) +
                                  " has a non-finite weight or input scale (diverged training?)");
    }
  }
  if (!file.feature_names.empty() && static_cast<int>(file.feature_names.size()) != inputs) {
    throw std::invalid_argument("EncodeNetFile: " + std::to_string(file.feature_names.size()) +
                                " feature names for " + std::to_string(inputs) + " inputs");
  }
  ByteWriter out;
  out.U32(static_cast<uint32_t>(file.nets.size()));
  for (const Net& net : file.nets) WriteNet(net, &out);
  out.U32(static_cast<uint32_t>(file.feature_names.size()));
  for (const std::string& name : file.feature_names) out.String(name);
  out.U64(file.params_hash);
  out.U32(static_cast<uint32_t>(file.metadata.size()));
  for (const auto& [key, value] : file.metadata) {
    out.String(key);
    out.String(value);
  }
  return WrapContainer(kNetFileMagic, kNetFileVersion, out.bytes());
}

NetFile DecodeNetFile(std::string_view bytes, const std::string& label) {
  const std::string_view payload =
      UnwrapContainer(bytes, kNetFileMagic, kNetFileVersion, "stormer net file", label);
  ByteReader in(payload, label);
  NetFile file;
  const uint32_t nets = in.Count(1, kMaxNets, "net");
  if (nets == 0) in.Fail("the file holds no net");
  file.nets.reserve(nets);
  for (uint32_t i = 0; i < nets; ++i) {
    file.nets.push_back(ReadNet(&in));
    if (file.nets.back().num_inputs() != file.nets.front().num_inputs()) {
      in.Fail("net " + std::to_string(i) + " has a different number of inputs");
    }
  }
  const uint32_t names = in.Count(4, kMaxStrings, "feature name");
  if (names != 0 && static_cast<int>(names) != file.nets.front().num_inputs()) {
    in.Fail(std::to_string(names) + " feature names for " +
            std::to_string(file.nets.front().num_inputs()) + " inputs");
  }
  file.feature_names.reserve(names);
  for (uint32_t i = 0; i < names; ++i) file.feature_names.push_back(in.String());
  file.params_hash = in.U64();
  const uint32_t entries = in.Count(8, kMaxStrings, "metadata entry");
  file.metadata.reserve(entries);
  for (uint32_t i = 0; i < entries; ++i) {
    std::string key = in.String();
    std::string value = in.String();
    file.metadata.emplace_back(std::move(key), std::move(value));
  }
  in.ExpectEnd();
  return file;
}

void SaveNetFile(const std::string& path, const NetFile& file) {
  std::string bytes;
  try {
    bytes = EncodeNetFile(file);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, std::string("not written: ") + e.what());
  }
  WriteFileAtomic(path, bytes);
}

NetFile LoadNetFile(const std::string& path) { return DecodeNetFile(ReadFileBytes(path), path); }

}  // namespace stormer::rl
