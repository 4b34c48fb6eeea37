// The removal registry of removal.h: a fixed table, lock-free, async-signal-safe removal.
#include "libio/removal.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace stormer::io {
namespace {

constexpr int kSlots = 128;
constexpr size_t kMaxPath = 4096;

// Slot states: free, being written by a registering thread, holding a path.
enum : int { kFree = 0, kWriting = 1, kLive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kMaxPath];
};

Slot g_slots[kSlots];

void RemoveAndReraise(int sig) {
  RemoveRegisteredFiles();
  struct sigaction action = {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  sigaction(sig, &action, nullptr);
  raise(sig);
}

}  // namespace

int RegisterForRemoval(const std::string& path) noexcept {
  if (path.empty() || path.size() >= kMaxPath) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(kLive);
    return i;
  }
  return -1;
}

void UnregisterForRemoval(int slot) noexcept {
  if (slot < 0 || slot >= kSlots) return;
  g_slots[slot].state.store(kFree);
}

void RemoveRegisteredFiles() noexcept {
  for (Slot& s : g_slots) {
    if (s.state.load() == kLive) (void)::unlink(s.path);
  }
}

void InstallRemovalOnFatalSignals(bool also_sigint) {
  const int signals[] = {SIGTERM, SIGHUP, SIGQUIT, SIGINT};
  for (int sig : signals) {
    if (sig == SIGINT && !also_sigint) continue;
    struct sigaction old = {};
    if (sigaction(sig, nullptr, &old) != 0) continue;
    if (old.sa_handler != SIG_DFL) continue;  // the program's own, or ignored (nohup)
    struct sigaction action = {};
    action.sa_handler = RemoveAndReraise;
    sigemptyset(&action.sa_mask);
    sigaction(sig, &action, nullptr);
  }
}

}  // namespace stormer::io
