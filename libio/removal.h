// Files to remove if the process is ended by a signal: the temporary files of writers still
// writing and the lock files of runs still holding them. Every writer of libio registers its
// temporary file for as long as it exists, every output claim its lock files, so that Ctrl-C, a
// second Ctrl-C, `kill` or a closed terminal leaves nothing behind. (SIGKILL cannot be caught:
// what it leaves, the next run on the same file removes; see atomic_file.h.)
//
// The registry is a fixed table of path buffers with atomic slot states, so that the removal can
// run inside a signal handler (it calls only unlink, which is async-signal-safe) while other
// threads register and unregister.
#pragma once

#include <string>

namespace stormer::io {

/// Registers *path* for removal at a fatal signal; returns the slot to unregister, or -1 if the
/// table is full or the path too long (then only the next run's clean-up removes it).
int RegisterForRemoval(const std::string& path) noexcept;

/// Forgets a slot RegisterForRemoval returned (-1: nothing). The file is not touched.
void UnregisterForRemoval(int slot) noexcept;

/// Removes every registered file now. Async-signal-safe; for a signal handler that is about to
/// end the process (and for tests).
void RemoveRegisteredFiles() noexcept;

/// Installs handlers for SIGTERM, SIGHUP and SIGQUIT (and SIGINT when *also_sigint*) that remove
/// the registered files and then end the process by the same signal (default action), so the
/// exit status still says which signal ended it. Signals whose handler is already installed by
/// the program (not SIG_DFL) are left alone.
void InstallRemovalOnFatalSignals(bool also_sigint);

}  // namespace stormer::io
