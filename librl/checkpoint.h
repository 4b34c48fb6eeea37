// Trainer checkpoints: everything a trainer (Rtdp, FittedValueIteration) needs to resume a run
// bit-identically — its value nets, optimiser states (Rprop step sizes and previous gradient
// signs, backprop momentum), counters (cycle / loop, updates) — in a versioned, checksummed file
// written atomically. All trainer randomness is derived from (seed, counters) with DeriveSeed, so
// the counters stand for the generator states. An interrupted run resumed from its checkpoint ends
// with exactly the weights of an uninterrupted one.
//
// Layout: container(magic "STRMCKP1", version kCheckpointVersion, payload) with payload =
//   string trainer, u64 settings_hash, u64 params_hash, u32 num_nets, nets (WriteNet),
//   string state (trainer-specific bytes), u32 num_metadata, (key, value) strings.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "librl/net.h"

namespace stormer::rl {

inline constexpr std::string_view kCheckpointMagic = "STRMCKP1";
inline constexpr uint32_t kCheckpointVersion = 1;

// A snapshot of a trainer.
struct TrainerCheckpoint {
  std::string trainer;         // Trainer kind, e.g. "rtdp", "fvi"; checked on restore.
  uint64_t settings_hash = 0;  // Fingerprint of the trainer settings; checked on restore.
  uint64_t params_hash = 0;    // Caller's hash of the simulator Params (opaque to librl).
  std::vector<Net> nets;       // The value nets.
  std::string state;           // Trainer-specific state bytes (counters, optimisers).
  std::vector<std::pair<std::string, std::string>> metadata;  // Free-form key/value pairs.
  std::string source = "<memory>";  // Where it was loaded from (for messages; not stored).
};

// Encodes / decodes a checkpoint (container included). Decode throws FileError(label, ...).
std::string EncodeCheckpoint(const TrainerCheckpoint& checkpoint);
TrainerCheckpoint DecodeCheckpoint(std::string_view bytes, const std::string& label);

// Atomic save; load throws FileError for a missing, empty, truncated, foreign, wrong-version,
// corrupted or malformed file.
void SaveCheckpoint(const std::string& path, const TrainerCheckpoint& checkpoint);
TrainerCheckpoint LoadCheckpoint(const std::string& path);

// A trainer's MakeCheckpoint written atomically to *path* with the caller's Params hash and
// metadata (what the trainers' SaveCheckpointFile do).
template <typename Trainer>
void SaveTrainerCheckpoint(const Trainer& trainer, const std::string& path, uint64_t params_hash,
                           std::vector<std::pair<std::string, std::string>> metadata) {
  TrainerCheckpoint checkpoint = trainer.MakeCheckpoint();
  checkpoint.params_hash = params_hash;
  checkpoint.metadata = std::move(metadata);
  SaveCheckpoint(path, checkpoint);
}

// LoadCheckpoint + the trainer's RestoreCheckpoint; returns the checkpoint (e.g. to check its
// params_hash).
template <typename Trainer>
TrainerCheckpoint LoadTrainerCheckpoint(Trainer* trainer, const std::string& path) {
  TrainerCheckpoint checkpoint = LoadCheckpoint(path);
  trainer->RestoreCheckpoint(checkpoint);
  return checkpoint;
}

// A fresh (not resumed) run must not overwrite the checkpoint of an earlier one, which may be
// all that is left of hours of training: throws FileError(path, "... pass --resume ... or remove
// the file ...") if anything exists at *path* (a file, a directory, a dangling link).
void RefuseExistingCheckpoint(const std::string& path);

// Throws FileError(checkpoint.source, ...) unless the checkpoint was written by trainer kind
// *trainer* with settings hash *settings_hash* and holds nets of the same topology as *nets*.
void CheckCheckpointCompatible(const TrainerCheckpoint& checkpoint, std::string_view trainer,
                               uint64_t settings_hash, const std::vector<Net>& nets);

}  // namespace stormer::rl
