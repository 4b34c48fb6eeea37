// The fuzz targets: one entry point per input a user can hand stormer (conf files, net files,
// checkpoints, trace-file lines, command text, .rcg logs, learning-curve CSV, and what
// rcssserver sends the client). Each takes the
// raw bytes, calls the parser and returns normally when the parser accepts the input or refuses
// it with its documented exception; anything else (another exception, a broken invariant of an
// accepted input, a crash, a sanitizer report) is a finding.
//
// The same functions are driven two ways: by libFuzzer (libfuzzer_entry.cc, built with clang
// under -DSTORMER_FUZZ=ON by scripts/fuzz.sh) and by the GoogleTest replay of every file in
// tests/fuzz/corpus/<target>/ and tests/fuzz/regressions/<target>/ (replay_test.cc, part of the
// normal build).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace stormer::fuzz {

/// A broken promise of an accepted input (e.g. a listing that does not read back, a multi-line
/// error message). Never caught by a target, so libFuzzer reports it as a crash.
class FuzzFinding : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Throws FuzzFinding(what) unless ok.
inline void Check(bool ok, const std::string& what) {
  if (!ok) throw FuzzFinding(what);
}

/// Checks the project's error style: a non-empty one-line message starting with `prefix`.
inline void CheckOneLineError(std::string_view message, std::string_view prefix) {
  Check(message.substr(0, prefix.size()) == prefix,
        "error message does not start with '" + std::string(prefix) + "': " + std::string(message));
  Check(message.find('\n') == std::string_view::npos,
        "error message spans several lines: " + std::string(message));
}

/// Checks that an error message quoting the input stays short (the parsers cut what they quote),
/// whatever the size of the input.
inline void CheckShortError(std::string_view message) {
  Check(message.size() <= 1000, "error message of " + std::to_string(message.size()) +
                                    " characters: " + std::string(message.substr(0, 200)) + "...");
}

/// ApplyConf on the text (libsim/params.h); ParamsError is documented.
void FuzzConf(std::string_view data);
/// DecodeNetFile (librl/net_file.h); FileError is documented. First byte even: the rest is the
/// whole file; odd: the rest is the payload, framed with a valid container and checksum.
void FuzzNetFile(std::string_view data);
/// DecodeCheckpoint (librl/checkpoint.h); same framing choice as FuzzNetFile.
void FuzzCheckpoint(std::string_view data);
/// ParseEpisode on one traces-file line (libsim/trace/trace_file.h); TraceError is documented.
void FuzzTraceEpisode(std::string_view data);
/// ParseCommand (libsim/command.h); no exception is documented.
void FuzzCommand(std::string_view data);
/// ParseRcg (libsim/rcg_writer.h); std::runtime_error is documented.
void FuzzRcg(std::string_view data);
/// ParseCurveCsv (librl/learning_curve.h) with no extra columns or the skills' two (first byte
/// chooses); FileError is documented.
void FuzzCurveCsv(std::string_view data);
/// A datagram from rcssserver through the client's parsers (rcss/protocol.h); rcss::ProtocolError
/// is documented.
void FuzzRcssMessage(std::string_view data);

/// A target by name: the name is its folder under tests/fuzz/corpus/ and regressions/.
struct FuzzTarget {
  const char* name;
  void (*run)(std::string_view data);
};

/// Every target, in the order scripts/fuzz.sh runs them.
inline const std::vector<FuzzTarget>& FuzzTargets() {
  static const std::vector<FuzzTarget> targets = {
      {"conf", FuzzConf},
      {"net_file", FuzzNetFile},
      {"checkpoint", FuzzCheckpoint},
      {"trace_episode", FuzzTraceEpisode},
      {"command", FuzzCommand},
      {"rcg", FuzzRcg},
      {"curve_csv", FuzzCurveCsv},
      {"rcss_message", FuzzRcssMessage},
  };
  return targets;
}

}  // namespace stormer::fuzz
