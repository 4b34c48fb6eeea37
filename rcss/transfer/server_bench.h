// What the benchmarks on the real server share (skill_transfer.h, attack_transfer.h): the
// server's side of the settings, and the check that the server runs the preset's physics.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "libsim/params.h"
#include "rcss/server.h"
#include "rcss/session.h"

namespace stormer::rcss {

/// The server side of a benchmark on the server.
struct ServerBenchSettings {
  std::string binary;  // the rcssserver executable (FindServer)
  bool noise = true;   // false: the server without noise, every episode checked against libsim
  // After each server episode: the row ("kick-2.5 learned", "2v1 greedy"), episodes done,
  // episodes of the row.
  std::function<void(const std::string& row, int done, int total)> progress;
  const std::atomic<bool>* stop = nullptr;  // set: stop after the current episode
  bool Stopped() const { return stop != nullptr && stop->load(); }
};

/// Throws ServerError unless the server reports `preset`'s physics as its arguments change it
/// (noise off, no halves, ...), naming the first parameter that differs.
void CheckServerPhysics(const sim::Params& preset, const std::string& preset_name,
                        const ServerProcess& process, const Session& session);

}  // namespace stormer::rcss
