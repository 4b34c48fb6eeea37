// Fuzz target: net files through DecodeNetFile (librl/net_file.h). The first input byte picks
// the framing: even = the rest is the whole file (container, checksum and payload as given);
// odd = the rest is the payload, framed with a valid container and checksum, so that mutations
// reach the payload decoder instead of stopping at the checksum. A refused file must give one
// FileError line naming the label; an accepted one must hold only finite numbers and encode to
// bytes that decode and encode to the same bytes again.
#include <cmath>
#include <string>

#include "librl/binary_io.h"
#include "librl/net_file.h"
#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {

void FuzzNetFile(std::string_view data) {
  if (data.empty()) return;
  const std::string bytes =
      (data[0] & 1) ? rl::WrapContainer(rl::kNetFileMagic, rl::kNetFileVersion, data.substr(1))
                    : std::string(data.substr(1));
  rl::NetFile file;
  try {
    file = rl::DecodeNetFile(bytes, "fuzz.net");
  } catch (const rl::FileError& e) {
    CheckOneLineError(e.what(), "fuzz.net: ");
    return;
  }
  Check(!file.nets.empty(), "an accepted net file holds no net");
  for (const rl::Net& net : file.nets) {
    Check(net.params().allFinite() && net.input_scale_pos().allFinite() &&
              net.input_scale_neg().allFinite(),
          "an accepted net file holds a non-finite number");
  }
  const std::string encoded = rl::EncodeNetFile(file);
  Check(rl::EncodeNetFile(rl::DecodeNetFile(encoded, "re-encoded")) == encoded,
        "a re-encoded net file does not read back to the same bytes");
}

}  // namespace stormer::fuzz
