// Versioned, checksummed binary files holding one or several value nets plus what is needed to
// use them correctly: feature names, the 64-bit hash of the simulator Params the nets were trained
// under (opaque to librl), and free-form training metadata (key/value strings).
//
// Layout (all little-endian, see binary_io.h for the container framing):
//   container(magic "STRMNET1", version kNetFileVersion, payload)
//   payload = u32 num_nets, then per net: u32 num_layer_sizes, u32 sizes[], u8 activations[],
//             f64 input_scale_pos[inputs], f64 input_scale_neg[inputs], u32 num_params,
//             f64 params[];
//             u32 num_feature_names, strings; u64 params_hash; u32 num_metadata, (key, value).
// Several nets share one file when an MDP selects among them by state (e.g. one kick net per
// target-direction sector, Mdp::NetIndex); they must all have the same number of inputs.
// Loading is all-or-nothing: any problem throws FileError naming the file and the problem, and no
// partially read net is ever returned. Saving is atomic (WriteFileAtomic).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "librl/binary_io.h"
#include "librl/net.h"

namespace stormer::rl {

// Magic and format version of net files.
inline constexpr std::string_view kNetFileMagic = "STRMNET1";
inline constexpr uint32_t kNetFileVersion = 1;

// The contents of a net file.
struct NetFile {
  std::vector<Net> nets;                   // At least one net; all with the same inputs.
  std::vector<std::string> feature_names;  // Empty, or one name per net input.
  uint64_t params_hash = 0;                // Hash of the simulator Params used in training.
  std::vector<std::pair<std::string, std::string>> metadata;  // Ordered key/value pairs.

  // The value for *key* in metadata, or *fallback* if absent (first match wins).
  std::string Metadata(std::string_view key, std::string_view fallback = "") const;
};

// Encodes *file* as bytes (container included). Throws std::invalid_argument if it holds no net,
// nets with different input counts, a non-finite weight or input scale, or a feature-name count
// that is neither 0 nor the input count.
std::string EncodeNetFile(const NetFile& file);

// Decodes bytes produced by EncodeNetFile; *label* names the source in error messages.
// Throws FileError on any framing, checksum or content problem.
NetFile DecodeNetFile(std::string_view bytes, const std::string& label);

// Writes *file* to *path* atomically. Throws FileError naming the path for what EncodeNetFile
// refuses (then nothing is written) and for I/O errors.
void SaveNetFile(const std::string& path, const NetFile& file);

// Reads a net file. Throws FileError if the file is missing, empty, truncated, foreign (bad
// magic), of another format version, corrupted (checksum) or malformed (a topology the data
// does not hold, checked before anything is allocated for it; a non-finite weight).
NetFile LoadNetFile(const std::string& path);

// Low-level pieces shared with the checkpoint format: one net's topology, scaling and weights.
void WriteNet(const Net& net, ByteWriter* out);
Net ReadNet(ByteReader* in);

}  // namespace stormer::rl
