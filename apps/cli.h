// What every command-line tool shares: parse the flags or exit with a one-line error (exit 2),
// settings-table flags (rl::SettingsTable entries become CLI11 options whose values reach the
// settings through the table's own parser), list flags, a Ctrl-C stop flag, and a guarded run
// that turns bad input into a one-line error with exit 2 and anything else into exit 1, and
// makes sure that a fatal signal (Ctrl-C where the tool does not stop gracefully, kill, a closed
// terminal) leaves no temporary or lock file behind (libio/removal.h).
#pragma once

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "libio/files.h"
#include "libio/removal.h"
#include "librl/settings_table.h"

namespace stormer::apps {

/// Parses the command line; on --help prints it and returns 0, on a parse error prints one line
/// "PROGRAM: message" and returns 2; otherwise returns -1 (go on).
inline int ParseOrExit(CLI::App& app, int argc, char** argv, const char* program) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    if (what.size() > 200) what = what.substr(0, 197) + "...";
    std::fprintf(stderr, "%s: %s (see --help)\n", program, what.c_str());
    return 2;
  }
  return -1;
}

/// A CLI11 check that a number is finite and in [lo, hi] (CLI::Range lets NaN through: every
/// comparison with NaN is false).
inline CLI::Validator FiniteRange(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v < lo || v > hi) {
          return "Value " + rl::Clip(text) + " is not a finite number in [" + rl::ExactText(lo) +
                 ", " + rl::ExactText(hi) + "]";
        }
        return std::string();
      },
      "FINITE in [" + rl::ExactText(lo) + ", " + rl::ExactText(hi) + "]");
}

/// The flags of a settings table, registered on a CLI11 app; Apply sets the values given.
template <typename S>
class TableFlags {
 public:
  /// Registers every entry of `table` with a flag; `skip` names keys not to register.
  TableFlags(CLI::App& app, const rl::SettingsTable<S>& table, const S& defaults,
             const std::vector<std::string>& skip = {})
      : table_(table) {
    texts_.resize(table_.size());
    options_.resize(table_.size(), nullptr);
    for (size_t i = 0; i < table_.size(); ++i) {
      const rl::Setting<S>& e = table_[i];
      bool skipped = e.flag.empty();
      for (const std::string& k : skip) skipped = skipped || k == e.key;
      if (skipped) continue;
      if (e.is_switch) {
        options_[i] = app.add_flag(e.flag, flags_[i], e.help);
      } else {
        options_[i] = app.add_option(e.flag, texts_[i], e.help)->default_str(e.get(defaults));
      }
    }
  }

  /// Sets every given flag's value on *s* through the table; throws std::invalid_argument
  /// ("--flag value: message") for a bad value.
  void Apply(S* s) const {
    for (size_t i = 0; i < table_.size(); ++i) {
      if (options_[i] == nullptr || options_[i]->count() == 0) continue;
      const rl::Setting<S>& e = table_[i];
      const std::string text = e.is_switch ? "1" : texts_[i];
      try {
        e.set(s, text);
      } catch (const rl::SettingError& err) {
        const std::string name = e.flag.substr(0, e.flag.find(','));
        throw std::invalid_argument(name + " " + rl::Clip(text) + ": " + err.what());
      }
    }
  }

 private:
  rl::SettingsTable<S> table_;
  std::vector<std::string> texts_;
  std::map<size_t, bool> flags_;
  std::vector<CLI::Option*> options_;
};

/// The stop flag set by Ctrl-C (SIGINT); a second Ctrl-C exits at once with 130.
inline std::atomic<bool>& StopFlag() {
  static std::atomic<bool> flag{false};
  return flag;
}

/// Installs the SIGINT handler: the first Ctrl-C sets StopFlag() and prints `message`; a second
/// one removes the temporary and lock files being written and exits at once with 130.
inline void InstallStopOnSigint(const char* message) {
  static const char* text = nullptr;
  text = message;
  struct sigaction action = {};
  action.sa_handler = [](int) {
    if (StopFlag().exchange(true)) {
      io::RemoveRegisteredFiles();
      _exit(130);
    }
    if (text != nullptr) {
      const ssize_t ignored = write(STDERR_FILENO, text, std::char_traits<char>::length(text));
      (void)ignored;
    }
  };
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

/// Splits a comma-separated list flag ("2v1,2v2"); refuses an empty item, an item given twice
/// (its rows would be printed twice) and, unless *allow_empty*, an empty list, naming *flag*.
inline std::vector<std::string> ListFlag(const std::string& text, const std::string& flag,
                                         bool allow_empty) {
  std::vector<std::string> items;
  if (text.empty()) {
    if (allow_empty) return items;
    throw std::invalid_argument(flag + ": empty list");
  }
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (item.empty()) throw std::invalid_argument(flag + " " + io::Clip(text) + ": an empty item");
    for (const std::string& seen : items) {
      if (seen == item) {
        throw std::invalid_argument(flag + " " + io::Clip(text) + ": " + io::Clip(item) +
                                    " is given twice");
      }
    }
    items.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

/// Runs `body`, turning exceptions into one-line errors: bad input (std::runtime_error: a conf,
/// net or checkpoint file, settings; std::invalid_argument: a flag value) exits 2, an allocation
/// failure or anything else exits 1. Returns body's exit code otherwise. Before the body, the
/// fatal signals (SIGINT included; a trainer replaces it by InstallStopOnSigint) are set to
/// remove the temporary and lock files being written.
inline int GuardedRun(const char* program, const std::function<int()>& body) {
  io::InstallRemovalOnFatalSignals(/*also_sigint=*/true);
  try {
    return body();
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory (a count too large for this machine?)\n", program);
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace stormer::apps
