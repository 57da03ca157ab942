#include "lgt/scenarios/process_pool.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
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

Spawned spawn(const std::string& program, const Job& job) {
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
  Spawned s;
  const int rc = posix_spawn(&s.pid, program.c_str(), &fa, nullptr, argv.data(), environ);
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
                                const std::function<void(std::size_t, const JobResult&)>& on_done) {
  if (parallel < 1) throw Error("run_jobs: parallel must be >= 1");
  std::vector<JobResult> results(jobs.size());
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0;
  const auto finish = [&](std::size_t i) {
    if (on_done) on_done(i, results[i]);
  };
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const std::size_t i = next++;
      const auto start = Clock::now();
      const Spawned s = spawn(program, jobs[i]);
      if (s.pid < 0) {
        results[i].error = s.error;
        finish(i);
      } else {
        running[s.pid] = {i, start};
      }
    }
    if (running.empty()) continue;
    // Wait only for our own children, one of them at a time.
    int status = 0;
    pid_t pid = -1;
    while (true) {
      pid = waitpid(-1, &status, 0);
      if (pid > 0 && running.count(pid)) break;
      if (pid < 0 && errno != EINTR) throw Error(std::string("waitpid: ") + std::strerror(errno));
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
