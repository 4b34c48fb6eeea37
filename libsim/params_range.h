// The valid range of one parameter (the last column of params_table.h): an interval of the real
// line whose ends may be open, closed or infinite. Used to refuse physically impossible values
// (ball_speed_max = 0, a negative decay) when Params are loaded or validated (params.h).
#pragma once

#include <limits>

namespace stormer::sim {

/// An interval [lo, hi], (lo, hi], [lo, hi) or (lo, hi); infinite ends are always open.
struct ParamRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true;
  bool hi_open = true;

  /// Whether v lies in the range (NaN never does).
  constexpr bool Contains(double v) const {
    const bool above = lo_open ? v > lo : v >= lo;
    const bool below = hi_open ? v < hi : v <= hi;
    return above && below;
  }
  /// Whether the range is the whole real line (no restriction beyond finiteness).
  constexpr bool IsUnrestricted() const {
    return lo == -std::numeric_limits<double>::infinity() &&
           hi == std::numeric_limits<double>::infinity();
  }
  constexpr bool operator==(const ParamRange&) const = default;
};

/// Any finite value.
inline constexpr ParamRange kAnyValue{};
/// (0, inf).
inline constexpr ParamRange kPositive{0.0, std::numeric_limits<double>::infinity(), true, true};
/// [lo, inf).
constexpr ParamRange AtLeast(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, true};
}
/// [lo, hi].
constexpr ParamRange Closed(double lo, double hi) { return {lo, hi, false, false}; }
/// (lo, hi].
constexpr ParamRange OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }

}  // namespace stormer::sim
