// Runs child processes, at most N at once (posix_spawn). libsumo holds one simulation per
// process, so a suite runs every simulation in its own `lgt run` process.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace lgt::scenarios {

struct Job {
  std::vector<std::string> args;         // argv[1..]; argv[0] is the program
  std::string stdout_path, stderr_path;  // where the child's output goes (created/truncated)
};

struct JobResult {
  int exit_code = -1;  // the child's exit status; -1 when it could not start
  int signal = 0;      // the signal that killed it, 0 if none
  double wall_s = 0.0;
  std::string error;     // why it could not start, if it did not
  bool started = false;  // false: could not start, or never started (stopped before)
  bool ok() const { return exit_code == 0 && signal == 0; }
};

// Runs `jobs` in order, at most `parallel` (>= 1) at a time, and waits for all of them.
// on_done(index, result) is called from this thread as each job ends. A job that fails
// does not stop the others. Each child runs in a process group of its own (a terminal's
// Ctrl-C reaches only this process, which passes it on once) with `env` added to its
// environment ("NAME=value" entries).
// `stop` (not owned, may be null; a signal handler may set it) is polled while waiting:
// once it holds a signal number, no further job starts (those stay `started == false`),
// every running child gets that signal once, and run_jobs still waits for all of them.
std::vector<JobResult> run_jobs(const std::string& program, const std::vector<Job>& jobs,
                                int parallel,
                                const std::function<void(std::size_t, const JobResult&)>& on_done,
                                const std::atomic<int>* stop = nullptr,
                                const std::vector<std::string>& env = {});

// The running executable (/proc/self/exe resolved), to run the same binary as a child.
std::string self_executable();

// The last `max_lines` lines of a text file ("" when it cannot be read).
std::string tail_of_file(const std::string& path, std::size_t max_lines);

}  // namespace lgt::scenarios
