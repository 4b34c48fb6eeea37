// The valid range of one parameter (the last column of params_table.h): an interval of the real
// line whose ends may be open, closed or infinite. Used to refuse physically impossible values
// (ball_speed_max = 0, a negative decay, a ball_size of 1e308) when Params are loaded or
// validated (params.h). The table's rows use Closed ranges (finite at both ends, see the rule
// in params_table.h) or kAnyValue; there is deliberately no helper for an open-ended range.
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
  /// Whether both ends are finite.
  constexpr bool IsFinite() const {
    return lo > -std::numeric_limits<double>::infinity() &&
           hi < std::numeric_limits<double>::infinity();
  }
  /// Whether the range is the whole real line (no restriction beyond finiteness).
  constexpr bool IsUnrestricted() const {
    return lo == -std::numeric_limits<double>::infinity() &&
           hi == std::numeric_limits<double>::infinity();
  }
  constexpr bool operator==(const ParamRange&) const = default;
};

/// Any finite value (booleans, strings and the rows not used by the physics).
inline constexpr ParamRange kAnyValue{};
/// [lo, hi].
constexpr ParamRange Closed(double lo, double hi) { return {lo, hi, false, false}; }
/// (lo, hi].
constexpr ParamRange OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }

}  // namespace stormer::sim
