// Fuzz target: learning-curve CSV through ParseCurveCsv (librl/learning_curve.h), the parser
// `--resume` runs on a checkpoint's curve. The first input byte picks the extra columns (even:
// none; odd: the two a skill's curve carries). A refused text must give one FileError line
// naming the label; an accepted curve must write (exact form) and read back to the same points.
#include <string>
#include <vector>

#include "librl/binary_io.h"
#include "librl/learning_curve.h"
#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {

void FuzzCurveCsv(std::string_view data) {
  if (data.empty()) return;
  const std::vector<std::string> extra =
      (data[0] & 1) ? std::vector<std::string>{"successes_observed", "rate_observed"}
                    : std::vector<std::string>{};
  std::vector<rl::CurvePoint> curve;
  try {
    curve = rl::ParseCurveCsv(std::string(data.substr(1)), extra, "fuzz.csv");
  } catch (const rl::FileError& e) {
    CheckOneLineError(e.what(), "fuzz.csv: ");
    return;
  }
  const std::string exact = rl::CurveCsv(curve, extra, /*exact=*/true);
  Check(rl::ParseCurveCsv(exact, extra, "exact") == curve,
        "an accepted curve does not read back from its exact CSV");
}

}  // namespace stormer::fuzz
