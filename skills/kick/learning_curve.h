// The kick trainer's learning curve (METHODS.md §7: success vs updates): one point per learning
// cycle, measured with the greedy learned policy on the fixed held-out progress set (set 0), as
// CSV text (exact for checkpoints, readable for files) and as an SVG plot in the style of the
// paper's Fig. 1 (success rate against the number of updates, i.e. backed-up states).
//
// The timing columns (seconds, cycle_seconds) are wall-clock measurements: they vary from run to
// run and never influence training; everything else is a deterministic function of the settings.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace stormer::skills {

/// One learning-curve point, recorded after a learning cycle.
struct KickCurvePoint {
  int cycle = 0;               // learning cycles completed (1-based)
  int64_t updates = 0;         // states backed up so far (the paper's "updates")
  double seconds = 0.0;        // wall time of the whole run so far, across resumes, s [timing]
  double cycle_seconds = 0.0;  // wall time of this cycle (train + eval + checkpoint), s [timing]
  int n = 0;                   // progress-set episodes
  int successes = 0;           // ... reaching S+ (departure velocity)
  int successes_observed = 0;  // ... with S+ also on the observed velocity / ball_decay
  double success_rate = 0.0;   // successes / n
  double ci_low = 0.0;         // Wilson 95% interval of success_rate
  double ci_high = 0.0;
  double mean_kicks = 0.0;     // mean commands of the successful progress episodes
  double train_success = 0.0;  // fraction of this cycle's training trials ending in S+
  bool operator==(const KickCurvePoint&) const = default;
};

/// The curve as CSV, one header line then one line per point. `exact` writes every double in
/// its shortest round-trip form (for checkpoints: parsing gives back identical values);
/// otherwise rates get 4 decimals and seconds 2 (for people and plotting tools).
std::string KickCurveCsv(const std::vector<KickCurvePoint>& curve, bool exact = false);

/// Parses KickCurveCsv output (either form). Throws rl::FileError(label, "line N: ...") on a
/// wrong header, a wrong field count or a malformed number.
std::vector<KickCurvePoint> ParseKickCurveCsv(const std::string& text, const std::string& label);

/// True if two curves agree in every field except the timing columns.
bool SameCurveIgnoringTiming(const std::vector<KickCurvePoint>& a,
                             const std::vector<KickCurvePoint>& b);

/// An SVG plot (hand-written text, 720 x 440 px) of success rate (y, 0..1) against updates (x,
/// 0 to a rounded maximum): axes with ticks and labels, the Wilson 95% band, the curve as a
/// polyline with a dot per cycle, and a dashed reference line at `reference_rate` (the paper's
/// 95% for the 2.5 kick; <= 0 draws none). `title` is XML-escaped.
std::string KickCurveSvg(const std::vector<KickCurvePoint>& curve, const std::string& title,
                         double reference_rate = 0.95);

}  // namespace stormer::skills
