// Learning curves (METHODS.md 7: success vs updates): one point per learning cycle (an RTDP
// cycle, a fitted-iteration loop, a block of training episodes), measured with the greedy policy
// on a fixed held-out progress set, as CSV text (exact for checkpoints, readable for files) and as
// an SVG plot in the style of the paper's Fig. 1 (success rate against the training amount).
//
// A curve may carry extra named columns (e.g. the kick's successes on the observed velocity);
// their names are part of the CSV header, so a curve parses only with the names it was written
// with. The timing columns (seconds, cycle_seconds) are wall-clock measurements: they vary from
// run to run and never influence training; everything else is a deterministic function of the
// settings.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "librl/eval.h"

namespace stormer::rl {

// One learning-curve point, recorded after a learning cycle.
struct CurvePoint {
  int cycle = 0;               // Learning cycles completed (1-based).
  int64_t updates = 0;         // Training amount so far: backed-up states (RTDP), fitted
                               // patterns (fitted iteration), training episodes (tactics).
  double seconds = 0.0;        // Wall time of the whole run so far, across resumes, s [timing].
  double cycle_seconds = 0.0;  // Wall time of this cycle (train + eval + checkpoint), s [timing].
  SuccessSummary progress;     // The greedy policy on the progress set.
  double train_success = 0.0;  // Fraction of this cycle's training trials ending in S+.
  std::vector<double> extra;   // Extra columns, in the order of the curve's extra names.
  bool operator==(const CurvePoint&) const = default;
};

// The curve as CSV: a header line (cycle, updates, seconds, cycle_seconds, n, successes,
// success_rate, ci_low, ci_high, mean_steps, train_success, then the extra names), then one line
// per point. `exact` writes every double in its shortest round-trip form (for checkpoints:
// parsing gives back identical values); otherwise rates get 4 decimals, seconds 2, means 3.
std::string CurveCsv(const std::vector<CurvePoint>& curve,
                     const std::vector<std::string>& extra_names, bool exact = false);

// Parses CurveCsv output (either form) written with `extra_names`. Throws FileError(label,
// "line N: ...") on a wrong header, a wrong field count or a malformed or non-finite number.
std::vector<CurvePoint> ParseCurveCsv(const std::string& text,
                                      const std::vector<std::string>& extra_names,
                                      const std::string& label);

// True if two curves agree in every field except the timing columns.
bool SameCurveIgnoringTiming(const std::vector<CurvePoint>& a, const std::vector<CurvePoint>& b);

// A dashed horizontal reference line of a curve plot (e.g. the paper's 95 %).
struct ReferenceLine {
  double rate = 0.0;  // In (0, 1].
  std::string label;  // Drawn beside the line; "" = the rate as a percentage.
};

// How to draw a curve.
struct CurvePlot {
  std::string title;  // XML-escaped when drawn.
  std::string x_label = "updates (backed-up states)";
  std::vector<ReferenceLine> references;  // Drawn in order.
};

// An SVG plot (hand-written text, 720 x 440 px) of success rate (y, 0..1) against updates (x, 0
// to a rounded maximum): axes with ticks and labels, the Wilson 95 % band, the curve as a polyline
// with a dot per cycle, and the reference lines.
std::string CurveSvg(const std::vector<CurvePoint>& curve, const CurvePlot& plot);

}  // namespace stormer::rl
