#include "lgt/scenarios/process_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <map>

#include "lgt/maps/error.h"

extern char** environ;

namespace lgt::scenarios {
namespace {

using Clock = std::chrono::steady_clock;

struct Spawned {
  pid_t pid = -1;
  std::string error;
};

Spawned spawn(const std::string& program, const Job& job, const std::vector<std::string>& env) {
  std::vector<std::string> args = job.args;
  args.insert(args.begin(), program);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  const auto redirect = [&](int fd, const std::string& path) {
    posix_spawn_file_actions_addopen(&fa, fd, path.empty() ? "/dev/null" : path.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  };
  redirect(STDOUT_FILENO, job.stdout_path);
  redirect(STDERR_FILENO, job.stderr_path);
  // A process group of its own: a signal to the terminal's foreground group reaches only
  // the parent, which forwards it once (a run given the same signal twice would exit at
  // once, without writing its folder).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  std::vector<std::string> env_strings = env;
  std::vector<char*> envp;
  for (auto& e : env_strings) envp.push_back(e.data());
  for (char** e = environ; *e != nullptr; ++e) envp.push_back(*e);
  envp.push_back(nullptr);
  Spawned s;
  const int rc = posix_spawn(&s.pid, program.c_str(), &fa, &attr, argv.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    s.pid = -1;
    s.error = "cannot start " + program + ": " + std::strerror(rc);
  }
  return s;
}

}  // namespace

std::vector<JobResult> run_jobs(const std::string& program, const std::vector<Job>& jobs,
                                int parallel,
                                const std::function<void(std::size_t, const JobResult&)>& on_done,
                                const std::atomic<int>* stop, const std::vector<std::string>& env) {
  if (parallel < 1) throw Error("run_jobs: parallel must be >= 1");
  std::vector<JobResult> results(jobs.size());
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0;
  const auto finish = [&](std::size_t i) {
    if (on_done) on_done(i, results[i]);
  };
  int forwarded = 0;  // the signal passed on to the children, once
  const auto stopping = [&] {
    const int sig = stop != nullptr ? stop->load() : 0;
    if (sig != 0 && forwarded == 0) {
      forwarded = sig;
      for (const auto& [pid, job] : running) ::kill(pid, sig);
    }
    return sig != 0;
  };
  while ((next < jobs.size() && !stopping()) || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel && !stopping()) {
      const std::size_t i = next++;
      const auto start = Clock::now();
      const Spawned s = spawn(program, jobs[i], env);
      if (s.pid < 0) {
        results[i].error = s.error;
        finish(i);
      } else {
        results[i].started = true;
        running[s.pid] = {i, start};
      }
    }
    if (running.empty()) continue;
    // Wait only for our own children, one of them at a time. With a stop flag to watch,
    // poll every 20 ms: a signal that lands just before a blocking wait would not end it.
    int status = 0;
    pid_t pid = -1;
    while (true) {
      stopping();
      pid = waitpid(-1, &status, stop != nullptr ? WNOHANG : 0);
      if (pid > 0 && running.count(pid)) break;
      if (pid < 0 && errno != EINTR) throw Error(std::string("waitpid: ") + std::strerror(errno));
      if (pid == 0) {
        const timespec pause{0, 20'000'000};
        nanosleep(&pause, nullptr);
      }
    }
    const auto [i, start] = running[pid];
    running.erase(pid);
    JobResult& r = results[i];
    r.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    if (WIFEXITED(status)) {
      r.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
      r.signal = WTERMSIG(status);
      r.exit_code = 128 + r.signal;
    }
    finish(i);
  }
  return results;
}

std::string self_executable() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return "/proc/self/exe";
  std::string path(buf, static_cast<std::size_t>(n));
  // A binary rebuilt while we run shows up as "... (deleted)": the magic link still works.
  const std::string deleted = " (deleted)";
  if (path.size() > deleted.size() &&
      path.compare(path.size() - deleted.size(), deleted.size(), deleted) == 0) {
    return "/proc/self/exe";
  }
  return path;
}

std::string tail_of_file(const std::string& path, std::size_t max_lines) {
  std::ifstream in(path);
  if (!in) return "";
  std::deque<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    lines.push_back(line);
    if (lines.size() > max_lines) lines.pop_front();
  }
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

}  // namespace lgt::scenarios
