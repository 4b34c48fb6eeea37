// What steps an attack episode's cycles: libsim (sim::Step with noise and the referee on, the
// default) or another engine, such as the real rcssserver (rcss/transfer/attack_transfer.h).
// tactics/ knows only this interface, so the server client can sit above it.
#pragma once

#include <atomic>
#include <functional>
#include <span>
#include <string>

#include "libsim/command.h"
#include "libsim/step.h"
#include "libsim/world_state.h"

namespace stormer::tactics {

/// An engine that steps an attack episode (see the file comment).
class AttackEngine {
 public:
  virtual ~AttackEngine() = default;
  /// An episode starts from `start` (the engine places its ball and players).
  virtual void Begin(const sim::WorldState& start) = 0;
  /// Steps one cycle under `commands` (one per player of *world): *world becomes the world after
  /// it as the engine shows it; returns the step's events as far as the engine shows them (the
  /// ones the episode's end rules read: goals, ball out, the play mode).
  virtual sim::StepEvents Step(sim::WorldState* world, std::span<const sim::Command> commands) = 0;
  /// A pause may follow (other work, before the next Begin); see skills::MoveEngine::Pause.
  virtual void Pause() {}
};

/// A second engine for the attack benchmark: every row is also played on it, one episode at a
/// time from the same starts, beside the libsim row.
struct AttackEngineBench {
  AttackEngine* engine = nullptr;
  std::string name = "rcssserver";  // the rows' engine
  // The physics is noise-free: count the episodes that end on the engine as in libsim (same
  // outcome and cycle count).
  bool agree = false;
  // With agree: the libsim run the engine's episodes are checked against, played one at a time
  // from the same starts (e.g. libsim as the server's clients see it, deciding on the numbers
  // the server prints: rcss/transfer/attack_transfer.h). Null: the libsim row's own episodes.
  AttackEngine* reference = nullptr;
  // After each engine episode: the row ("2v1 greedy"), episodes done, episodes of the row.
  std::function<void(const std::string& row, int done, int total)> progress;
  // When set, the engine rows stop after the current episode (partial rows).
  const std::atomic<bool>* stop = nullptr;
  bool Stopped() const { return stop != nullptr && stop->load(); }
};

}  // namespace stormer::tactics
