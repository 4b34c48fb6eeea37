// Printing conformance reports (conformance.h) as text tables and as JSON, for trace-check.
//
// The text form opens with the file and the effective settings, then one table row per
// scenario category (max absolute error of each quantity, the worst error in print units, the
// count of discrete mismatches), a line per failed episode (all episodes with verbose), and
// ends with the summary line, e.g.
//   trace-check: 63 episodes, 0 failed, max position error 4.99e-06 m
// The JSON form carries the same numbers (nlohmann::json; infinities print as null).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "libsim/trace/conformance.h"

namespace stormer::sim::trace {

/// The last line of a noise-free report:
/// "trace-check: N episodes, F failed, max position error X m".
std::string SummaryLine(const ConformanceReport& report);

/// The last line of a noisy report:
/// "trace-check: S scenarios, F failed, Q of N numbers with |z| >= Z".
std::string SummaryLine(const NoisyReport& report);

/// The text report (settings, per-category table, failed or all episodes, summary line last).
/// Every line ends in '\n'.
std::string FormatReport(const ConformanceReport& report, bool verbose);

/// The text report of a noisy check: settings, one row per compared number with both sides
/// and z, summary line last.
std::string FormatReport(const NoisyReport& report, bool verbose);

/// The same reports as JSON (with a "summary" member holding the summary line).
nlohmann::json ToJson(const ConformanceReport& report);
nlohmann::json ToJson(const NoisyReport& report);

}  // namespace stormer::sim::trace
