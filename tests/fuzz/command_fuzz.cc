// Fuzz target: command text through ParseCommand (libsim/command.h). A refused text must set a
// non-empty one-line error (it is embedded in trace-file messages); an accepted command must
// format (FormatCommand) to text that parses back to the identical command.
#include <optional>
#include <string>

#include "libsim/command.h"
#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {

void FuzzCommand(std::string_view data) {
  std::string error;
  const std::optional<sim::Command> command = sim::ParseCommand(data, &error);
  if (!command) {
    Check(!error.empty(), "ParseCommand refused a text without an error message");
    Check(error.find('\n') == std::string::npos, "ParseCommand error spans lines: " + error);
    return;
  }
  const std::string text = sim::FormatCommand(*command);
  if (text.empty() || text == "(dash)") return;  // the two documented commands without text
  std::string error2;
  const std::optional<sim::Command> again = sim::ParseCommand(text, &error2);
  Check(again.has_value(), "formatted command '" + text + "' does not parse: " + error2);
  Check(sim::FormatCommand(*again) == text, "command '" + text + "' does not round-trip");
}

}  // namespace stormer::fuzz
