// Implementation of trainer checkpoint files (see checkpoint.h).
#include "librl/checkpoint.h"

#include <filesystem>
#include <system_error>

#include "librl/binary_io.h"
#include "librl/net_file.h"

namespace stormer::rl {

std::string EncodeCheckpoint(const TrainerCheckpoint& checkpoint) {
  ByteWriter out;
  out.String(checkpoint.trainer);
  out.U64(checkpoint.settings_hash);
  out.U64(checkpoint.params_hash);
  out.U32(static_cast<uint32_t>(checkpoint.nets.size()));
  for (const Net& net : checkpoint.nets) WriteNet(net, &out);
  out.String(checkpoint.state);
  out.U32(static_cast<uint32_t>(checkpoint.metadata.size()));
  for (const auto& [key, value] : checkpoint.metadata) {
    out.String(key);
    out.String(value);
  }
  return WrapContainer(kCheckpointMagic, kCheckpointVersion, out.bytes());
}

TrainerCheckpoint DecodeCheckpoint(std::string_view bytes, const std::string& label) {
  const std::string_view payload = UnwrapContainer(bytes, kCheckpointMagic, kCheckpointVersion,
                                                   "stormer trainer checkpoint", label);
  ByteReader in(payload, label);
  TrainerCheckpoint checkpoint;
  checkpoint.trainer = in.String();
  checkpoint.settings_hash = in.U64();
  checkpoint.params_hash = in.U64();
  const uint32_t nets = in.Count(1, 1u << 16, "net");
  checkpoint.nets.reserve(nets);
  for (uint32_t i = 0; i < nets; ++i) checkpoint.nets.push_back(ReadNet(&in));
  checkpoint.state = in.String();
  const uint32_t entries = in.Count(8, 1u << 20, "metadata entry");
  for (uint32_t i = 0; i < entries; ++i) {
    std::string key = in.String();
    std::string value = in.String();
    checkpoint.metadata.emplace_back(std::move(key), std::move(value));
  }
  in.ExpectEnd();
  checkpoint.source = label;
  return checkpoint;
}

void SaveCheckpoint(const std::string& path, const TrainerCheckpoint& checkpoint) {
  WriteFileAtomic(path, EncodeCheckpoint(checkpoint));
}

TrainerCheckpoint LoadCheckpoint(const std::string& path) {
  return DecodeCheckpoint(ReadFileBytes(path, kMaxCheckpointBytes), path);
}

void RefuseExistingCheckpoint(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::symlink_status(path, ec);
  if (ec || !std::filesystem::exists(status)) return;
  throw FileError(path,
                  "a checkpoint of an earlier run is there; pass --resume to continue that run, "
                  "or remove the file to start afresh");
}

void CheckCheckpointCompatible(const TrainerCheckpoint& checkpoint, std::string_view trainer,
                               uint64_t settings_hash, const std::vector<Net>& nets) {
  if (checkpoint.trainer != trainer) {
    throw FileError(checkpoint.source, "checkpoint of trainer \"" + checkpoint.trainer +
                                           "\", expected \"" + std::string(trainer) + "\"");
  }
  if (checkpoint.settings_hash != settings_hash) {
    throw FileError(checkpoint.source,
                    "checkpoint was written with different trainer settings (hash " +
                        std::to_string(checkpoint.settings_hash) + ", current " +
                        std::to_string(settings_hash) + ")");
  }
  if (checkpoint.nets.size() != nets.size()) {
    throw FileError(checkpoint.source, "checkpoint holds " +
                                           std::to_string(checkpoint.nets.size()) +
                                           " nets, the trainer has " + std::to_string(nets.size()));
  }
  for (size_t i = 0; i < nets.size(); ++i) {
    if (!checkpoint.nets[i].SameTopology(nets[i])) {
      throw FileError(checkpoint.source,
                      "checkpoint net " + std::to_string(i) + " has a different topology");
    }
  }
}

}  // namespace stormer::rl
