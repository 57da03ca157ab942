#include "lgt/scenarios/slurm.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "lgt/maps/atomic_file.h"
#include "lgt/maps/error.h"

extern char** environ;

namespace lgt::scenarios {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Captured {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a Slurm command (found on PATH) and returns its exit code and output.
Captured capture(const std::vector<std::string>& command) {
  int fds[2];
  if (pipe(fds) != 0) throw Error(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&fa, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addclose(&fa, fds[1]);
  std::vector<std::string> args = command;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0].c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  Captured c;
  if (rc != 0) {
    ::close(fds[0]);
    c.output = "cannot start " + args[0] + ": " + std::strerror(rc);
    return c;
  }
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(fds[0], buf, sizeof(buf));
    if (n > 0) {
      c.output.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return c;
}

std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& ch : s) ch = ch == '\n' ? ';' : ch;
  return s;
}

// An exit file's content: "<code> <start> <end>".
bool read_exit_file(const std::string& path, JobResult& r) {
  std::ifstream in(path);
  int code = -1;
  double start = 0.0, end = 0.0;
  if (!(in >> code >> start >> end)) return false;
  r.started = true;
  r.exit_code = code;
  r.wall_s = end >= start ? end - start : 0.0;
  return true;
}

}  // namespace

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

std::string slurm_script_path(const SlurmOptions& o) {
  return (fs::path(o.work_dir) / "job.sbatch").string();
}
std::string slurm_task_log(const SlurmOptions& o, std::size_t task) {
  return (fs::path(o.work_dir) / ("task-" + std::to_string(task) + ".log")).string();
}
std::string slurm_task_exit(const SlurmOptions& o, std::size_t task) {
  return (fs::path(o.work_dir) / ("task-" + std::to_string(task) + ".exit")).string();
}

std::string slurm_array_script(const std::string& program, const std::vector<Job>& jobs,
                               int parallel, const std::vector<std::string>& env,
                               const SlurmOptions& o) {
  if (jobs.empty()) throw Error("slurm_array_script: no jobs");
  const std::string work = fs::absolute(o.work_dir).lexically_normal().string();
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# " << jobs.size() << " lgt tasks as one Slurm array job; submit with: sbatch "
    << shell_quote(work + "/job.sbatch") << "\n"
    << "#SBATCH --job-name=" << o.job_name << "\n"
    << "#SBATCH --array=0-" << jobs.size() - 1;
  if (parallel > 0) s << "%" << parallel;
  s << "\n#SBATCH --output=" << work << "/task-%a.log\n"
    << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
    << "#SBATCH --ntasks=1\n";
  if (!o.time_limit.empty()) s << "#SBATCH --time=" << o.time_limit << "\n";
  if (!o.memory.empty()) s << "#SBATCH --mem=" << o.memory << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  for (const auto& a : o.extra_args) s << "#SBATCH " << a << "\n";
  s << "set -u\n";
  for (const auto& e : env) {
    const auto eq = e.find('=');
    if (eq == std::string::npos || eq == 0) throw Error("slurm_array_script: bad env entry " + e);
    s << "export " << e.substr(0, eq) << "=" << shell_quote(e.substr(eq + 1)) << "\n";
  }
  s << "program=" << shell_quote(program) << "\n"
    << "case \"${SLURM_ARRAY_TASK_ID:?not a Slurm array task}\" in\n";
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& j = jobs[i];
    s << "  " << i
      << ")\n    out=" << shell_quote(j.stdout_path.empty() ? "/dev/null" : j.stdout_path)
      << " err=" << shell_quote(j.stderr_path.empty() ? "/dev/null" : j.stderr_path)
      << "\n    args=(";
    for (std::size_t a = 0; a < j.args.size(); ++a) s << (a ? " " : "") << shell_quote(j.args[a]);
    s << ") ;;\n";
  }
  s << "  *) echo \"lgt: this job has no task $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\n"
    << "esac\n"
    << "exit_file=" << shell_quote(work + "/task-") << "\"$SLURM_ARRAY_TASK_ID.exit\"\n"
    << "start=$(date +%s.%N)\n"
    << "# In the background so that a signal from scancel --batch reaches the trap at once;\n"
    << "# lgt then stops, writes what it has done and exits 128 + the signal.\n"
    << "\"$program\" \"${args[@]}\" < /dev/null > \"$out\" 2> \"$err\" &\n"
    << "child=$!\n"
    << "trap 'kill -TERM \"$child\" 2>/dev/null' TERM INT\n"
    << "while kill -0 \"$child\" 2>/dev/null; do wait \"$child\"; done\n"
    << "wait \"$child\"\n"
    << "code=$?\n"
    << "printf '%s %s %s\\n' \"$code\" \"$start\" \"$(date +%s.%N)\" > \"$exit_file.tmp\"\n"
    << "mv -f \"$exit_file.tmp\" \"$exit_file\"\n"
    << "exit \"$code\"\n";
  return s.str();
}

std::vector<JobResult> run_jobs_slurm(
    const std::string& program, const std::vector<Job>& jobs, int parallel,
    const std::function<void(std::size_t, const JobResult&)>& on_done, const std::atomic<int>* stop,
    const std::vector<std::string>& env, const SlurmOptions& o) {
  std::vector<JobResult> results(jobs.size());
  if (jobs.empty()) return results;
  if (o.work_dir.empty()) throw Error("run_jobs_slurm: no work folder");
  std::error_code ec;
  fs::create_directories(o.work_dir, ec);
  if (ec) throw InputError("cannot create " + o.work_dir + ": " + ec.message());
  for (const auto& entry : fs::directory_iterator(o.work_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("task-", 0) == 0) fs::remove(entry.path());
  }
  const std::string script = slurm_script_path(o);
  write_file_atomic(script, slurm_array_script(program, jobs, parallel, env, o));
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  if (o.dry_run) return results;

  const Captured sub = capture({"sbatch", "--parsable", script});
  if (sub.exit_code != 0) {
    throw InputError("sbatch " + script + ": " + one_line(sub.output));
  }
  // "<job id>" or "<job id>;<cluster>"
  const std::string job_id = one_line(sub.output.substr(0, sub.output.find_first_of(";\n")));
  if (job_id.empty() || job_id.find_first_not_of("0123456789") != std::string::npos) {
    throw Error("sbatch " + script + ": unexpected answer '" + one_line(sub.output) + "'");
  }

  std::set<std::size_t> open;  // tasks not yet reported
  for (std::size_t i = 0; i < jobs.size(); ++i) open.insert(i);
  std::map<std::size_t, Clock::time_point> gone;  // left the queue, no exit file yet
  std::map<std::size_t, std::string> last_state;
  int failures = 0, cancelled_with = 0;
  const auto finish = [&](std::size_t i) {
    open.erase(i);
    gone.erase(i);
    if (on_done) on_done(i, results[i]);
  };
  while (!open.empty()) {
    const int sig = stop != nullptr ? stop->load() : 0;
    if (sig != 0 && cancelled_with == 0) {
      cancelled_with = sig;
      capture({"scancel", "--state=PENDING", job_id});
      capture({"scancel", "--batch", "--signal=TERM", job_id});
    }
    // Every task still in the queue: "<array task id> <state>", one line each (-r).
    const Captured q = capture({"squeue", "-h", "-r", "-j", job_id, "-o", "%K %T"});
    std::map<std::size_t, std::string> queued;
    // A job that has left the queue entirely may be forgotten already: "Invalid job id".
    const bool answered = q.exit_code == 0 || q.output.find("Invalid job id") != std::string::npos;
    if (answered) {
      failures = 0;
      std::istringstream lines(q.output);
      std::string task, state;
      while (lines >> task >> state) {
        if (task.find_first_not_of("0123456789") == std::string::npos) {
          queued[std::stoul(task)] = state;
        }
      }
    } else if (++failures >= 30) {
      throw Error("squeue -j " + job_id + " keeps failing: " + one_line(q.output));
    }
    if (answered) {
      std::size_t pending = 0, running = 0;
      for (const auto& [task, state] : queued) {
        last_state[task] = state;
        (state == "PENDING" ? pending : running) += 1;
      }
      for (const std::size_t i : std::vector<std::size_t>(open.begin(), open.end())) {
        if (read_exit_file(slurm_task_exit(o, i), results[i])) {
          finish(i);
          continue;
        }
        if (queued.count(i)) {
          gone.erase(i);
          continue;
        }
        // Out of the queue without an exit file: give shared storage a moment to show it,
        // unless it never ran (cancelled while pending).
        const std::string state = last_state.count(i) ? last_state[i] : "never seen";
        results[i].started = last_state.count(i) && last_state[i] != "PENDING";
        const auto now = Clock::now();
        const auto it = gone.emplace(i, now).first;
        const bool never_ran = cancelled_with != 0 && !results[i].started;
        if (!never_ran && now - it->second < std::chrono::seconds(10)) continue;
        results[i].error = never_ran ? "cancelled before it started"
                                     : "Slurm task " + job_id + "_" + std::to_string(i) +
                                           " ended without an exit status (last state " + state +
                                           "; cancelled, out of time or memory?), see " +
                                           slurm_task_log(o, i);
        finish(i);
      }
      if (!open.empty() && o.on_poll) o.on_poll(pending, running);
    }
    if (open.empty()) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(o.poll_s));
  }
  // Every task has reported (its exit file is written just before its script ends), but
  // Slurm may still be completing the job: wait, up to 60 s, for it to leave the queue,
  // so that nothing of the suite is left on the cluster when lgt returns.
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (true) {
    const Captured q = capture({"squeue", "-h", "-j", job_id, "-o", "%i"});
    const bool left = (q.exit_code == 0 && one_line(q.output).empty()) ||
                      q.output.find("Invalid job id") != std::string::npos;
    if (left || Clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(o.poll_s, 0.5)));
  }
  return results;
}

}  // namespace lgt::scenarios
