// The corners of the parameters' valid ranges (params_table.h), for the tests that every
// computation stays finite and every loop bounded there (libsim's Step and .rcg writer, the
// moves' and the attack task's start samplers): every real or integer row with a finite range
// set to each end of it, one row at a time from the defaults. Where an end would put a
// STORMER_PARAM_ORDER pair out of order, the pair's other row moves to the same value.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "libsim/params.h"

namespace stormer::sim::testing {

/// One corner: its label ("ball_size = 10") and the Params.
struct ParamCorner {
  std::string label;
  Params params;
};

/// The end `hi` (or `lo`) of a finite range as conf text: the end itself when closed, the
/// nearest value inside when open (the next double, or the next integer for an Int row).
inline std::string RangeEndText(const ParamInfo& info, bool hi) {
  const ParamRange& r = info.range;
  double v = hi ? r.hi : r.lo;
  const bool open = hi ? r.hi_open : r.lo_open;
  if (info.kind == ParamKind::kInt) {
    long long i = static_cast<long long>(hi ? std::floor(v) : std::ceil(v));
    if (open && static_cast<double>(i) == v) i += hi ? -1 : 1;
    return std::to_string(i);
  }
  if (open) v = std::nextafter(v, hi ? r.lo : r.hi);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// Every corner (see the file comment), in table order, lower end first.
inline std::vector<ParamCorner> ParamCorners() {
  struct Pair {
    double Params::*lower;
    double Params::*upper;
  };
  static constexpr Pair kPairs[] = {
#define STORMER_CORNER_PAIR(lower, upper) {&Params::lower, &Params::upper},
      STORMER_PARAM_ORDER(STORMER_CORNER_PAIR)
#undef STORMER_CORNER_PAIR
  };
  std::vector<ParamCorner> corners;
  for (const ParamInfo& info : ParamTable()) {
    if (info.kind != ParamKind::kReal && info.kind != ParamKind::kInt) continue;
    if (!info.range.IsFinite()) continue;
    for (bool hi : {false, true}) {
      ParamCorner c;
      const std::string text = RangeEndText(info, hi);
      c.label = std::string(info.name) + " = " + text;
      std::string error;
      EXPECT_TRUE(SetParam(&c.params, info.name, text, &error)) << c.label << ": " << error;
      // Only the row just set differs from the (ordered) defaults, so a pair out of order has
      // it as one of its two rows: the other one follows it.
      for (const Pair& pair : kPairs) {
        double& lower = c.params.*pair.lower;
        double& upper = c.params.*pair.upper;
        if (lower <= upper) continue;
        if (lower != Params{}.*pair.lower) {
          upper = lower;
        } else {
          lower = upper;
        }
      }
      corners.push_back(std::move(c));
    }
  }
  return corners;
}

}  // namespace stormer::sim::testing
