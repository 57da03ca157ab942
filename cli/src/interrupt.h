// Stopping a command cleanly on SIGINT or SIGTERM. The first signal only sets a flag (a
// lock-free atomic: async-signal-safe) that the command's loop polls; the command then
// stops its work, writes what it has, and exits with 128 + the signal (130 for SIGINT, 143
// for SIGTERM, the shell's convention). A second signal ends the process at once
// (_exit(128 + signal)): files not yet committed stay behind as "<name>.tmp.<pid>.<n>",
// and the next run into that folder removes them (lgt::remove_stale_temporaries).
#pragma once

#include <atomic>

#include "lgt/core/error.h"

namespace lgt::cli {

// Owns the SIGINT and SIGTERM handlers for its lifetime and restores the earlier ones
// after. A signal that was ignored when it was made (SIG_IGN, e.g. SIGINT of a background
// job started by a script) stays ignored. One guard at a time per process.
class InterruptGuard {
 public:
  // `command` prefixes the one line written to stderr on the first signal ("lgt run").
  explicit InterruptGuard(const char* command);
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // 0, or the number of the first signal received (for LoopOptions::stop and run_jobs).
  const std::atomic<int>& flag() const;
  int signal() const { return flag().load(); }
  int exit_code() const { return interrupted_exit_code(signal()); }
};

// For a process started by `lgt suite` (the environment variable LGT_SUITE_PID names the
// suite): asks the kernel to send SIGTERM when the suite dies, even by SIGKILL, so no run
// outlives it; a suite that is already gone is treated as that SIGTERM. Call it after the
// InterruptGuard is made. Does nothing (and returns at once) for any other process.
void stop_with_suite();

// The environment variable `lgt suite` sets in its children to its own pid.
inline constexpr const char* kSuitePidVariable = "LGT_SUITE_PID";

}  // namespace lgt::cli
