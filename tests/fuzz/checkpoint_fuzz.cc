// Fuzz target: trainer checkpoints through DecodeCheckpoint (librl/checkpoint.h), with the
// framing choice of net_file_fuzz.cc (first byte even = whole file, odd = payload framed with a
// valid container). A refused checkpoint must give one FileError line naming the label; an
// accepted one must hold only finite net numbers and encode to bytes that decode and encode to
// the same bytes again.
#include <string>

#include "librl/binary_io.h"
#include "librl/checkpoint.h"
#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {

void FuzzCheckpoint(std::string_view data) {
  if (data.empty()) return;
  const std::string bytes =
      (data[0] & 1)
          ? rl::WrapContainer(rl::kCheckpointMagic, rl::kCheckpointVersion, data.substr(1))
          : std::string(data.substr(1));
  rl::TrainerCheckpoint checkpoint;
  try {
    checkpoint = rl::DecodeCheckpoint(bytes, "fuzz.ckpt");
  } catch (const rl::FileError& e) {
    CheckOneLineError(e.what(), "fuzz.ckpt: ");
    return;
  }
  for (const rl::Net& net : checkpoint.nets) {
    Check(net.params().allFinite() && net.input_scale_pos().allFinite() &&
              net.input_scale_neg().allFinite(),
          "an accepted checkpoint holds a non-finite number");
  }
  const std::string encoded = rl::EncodeCheckpoint(checkpoint);
  Check(rl::EncodeCheckpoint(rl::DecodeCheckpoint(encoded, "re-encoded")) == encoded,
        "a re-encoded checkpoint does not read back to the same bytes");
}

}  // namespace stormer::fuzz
