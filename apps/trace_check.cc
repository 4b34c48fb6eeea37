// trace-check: conformance of the simulator with rcssserver 19 ground-truth traces
// (data/traces/rcssserver-19/README.md, PHYSICS.md §16).
//
//   trace-check FILE [--tolerance-units K] [--verbose] [--json]
//       replays every noise-free episode of FILE free-running from its exact start state with
//       its recorded commands and compares every record; exit 0 iff all are within K print
//       units (default 1: the 6th significant digit the server prints).
//   trace-check --noisy FILE [--seed N] [--verbose] [--json]
//       runs the noisy-statistics file instead: as many noisy repeats per scenario as
//       recorded, compared with the server's as two samples (pass iff |z| < 3.3).
//
// Exit codes: 0 all pass, 1 some check failed, 2 unusable input (bad file or flags).
// Thin app: flags -> settings -> one library call (libsim/trace) -> output.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>

#include "libsim/trace/conformance.h"
#include "libsim/trace/report.h"
#include "libsim/trace/trace_file.h"

namespace {

namespace tr = stormer::sim::trace;

// Everything the command line decides.
struct Settings {
  std::string traces_file;  // noise-free traces (positional)
  std::string noisy_file;   // --noisy
  bool json = false;
  bool verbose = false;
  tr::CheckSettings check;
  tr::NoisySettings noisy;
};

// CLI11 validators: "" if the text is acceptable, else the reason (one line).
std::string PositiveNumber(std::string& text) {
  try {
    size_t used = 0;
    const double k = std::stod(text, &used);
    if (used == text.size() && k > 0.0 && std::isfinite(k)) return {};
  } catch (const std::exception&) {
  }
  std::string error = "must be a positive number, got ";
  error += text;
  return error;
}

std::string Count(std::string& text) {
  try {
    if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) {
      std::stoull(text);
      return {};
    }
  } catch (const std::exception&) {
  }
  std::string error = "must be a non-negative integer, got ";
  error += text;
  return error;
}

int Run(const Settings& s) {
  if (!s.noisy_file.empty()) {
    const auto episodes = tr::ReadTraceFile(s.noisy_file);
    const tr::NoisyReport report = tr::CheckNoisy(episodes, s.noisy, s.noisy_file);
    if (s.json) {
      std::cout << tr::ToJson(report).dump(2) << "\n";
    } else {
      std::cout << tr::FormatReport(report, s.verbose);
    }
    return report.passed() ? 0 : 1;
  }
  const auto episodes = tr::ReadTraceFile(s.traces_file);
  const tr::ConformanceReport report = tr::CheckTraces(episodes, s.check, s.traces_file);
  if (s.json) {
    std::cout << tr::ToJson(report).dump(2) << "\n";
  } else {
    std::cout << tr::FormatReport(report, s.verbose);
  }
  return report.passed() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  CLI::App app{"trace-check: compare the simulator with rcssserver 19 traces (PHYSICS.md §16)"};
  auto* file_opt = app.add_option("traces", s.traces_file,
                                  "noise-free traces file (.jsonl, data/traces/rcssserver-19/"
                                  "public.jsonl format)");
  auto* noisy_opt = app.add_option("--noisy", s.noisy_file,
                                   "run the noisy-statistics file instead (two-sample z test)");
  file_opt->excludes(noisy_opt);
  app.add_option("--tolerance-units", s.check.tolerance_units,
                 "tolerance in print units of each printed value (6th significant digit)")
      ->capture_default_str()
      ->check(CLI::Validator(PositiveNumber, "K>0"));
  app.add_option("--seed", s.noisy.seed, "seed of our RNG for --noisy")
      ->capture_default_str()
      ->check(CLI::Validator(Count, "N>=0"));
  app.add_flag("--json", s.json, "print the report as JSON");
  app.add_flag("--verbose,-v", s.verbose, "one line per episode (scenario)");
  try {
    app.parse(argc, argv);
    if (s.traces_file.empty() && s.noisy_file.empty()) {
      throw CLI::RequiredError("a traces file or --noisy FILE");
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other input error.
    std::cerr << "trace-check: " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    return Run(s);
  } catch (const std::exception& e) {
    std::cerr << "trace-check: " << e.what() << "\n";
    return 2;
  }
}
