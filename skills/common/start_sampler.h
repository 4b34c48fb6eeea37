// What the rejection samplers of start states share (the moves' Reset, the attack task's
// SampleAttackStart): a cap on their draws and the one-line error they throw when the
// parameters or settings leave no (or almost no) room for a start state, so that no sampler can
// loop forever. The cap is far beyond what any valid default needs (a few draws on average).
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace stormer::skills {

/// Draws a start sampler makes before it gives up.
inline constexpr int kMaxStartDraws = 100000;

/// A start sampler found no start state in kMaxStartDraws draws. what() is one line naming the
/// sampler, what it could not draw and the parameters and settings involved.
class StartStateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A number as the samplers' messages print it (%g).
inline std::string StartNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// Throws StartStateError "<sampler> start sampler: no <what> in 100000 draws (<why>)".
[[noreturn]] inline void ThrowNoStartState(const std::string& sampler, const std::string& what,
                                           const std::string& why) {
  throw StartStateError(sampler + " start sampler: no " + what + " in " +
                        std::to_string(kMaxStartDraws) + " draws (" + why + ")");
}

}  // namespace stormer::skills
