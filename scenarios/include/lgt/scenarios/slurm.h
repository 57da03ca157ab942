// The Slurm backend of the process pool: the same jobs run_jobs (process_pool.h) runs
// locally, as one sbatch array job (one task per job, at most `parallel` at once), followed
// with squeue until every task has ended. Each task writes its exit status and wall time
// to a file of its own beside its Slurm log (the cluster may keep no accounting), so the
// results come back exactly as a local run_jobs gives them, and the caller merges them the
// same way. The work folder and the jobs' output paths must be on storage the compute nodes
// share with the submitting machine. Docs: docs/cluster.md.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "lgt/scenarios/process_pool.h"

namespace lgt::scenarios {

struct SlurmOptions {
  std::string work_dir;  // the script, task logs and exit files (created)
  std::string job_name = "lgt";
  std::string partition;               // "" = the cluster's default partition
  std::string time_limit = "1:00:00";  // per task (sbatch --time)
  std::string memory = "4G";           // per task (sbatch --mem)
  int cpus_per_task = 1;
  std::vector<std::string> extra_args;  // more sbatch options, one "#SBATCH" line each
  bool dry_run = false;                 // write the script, do not submit it
  double poll_s = 2.0;                  // seconds between two squeue calls
  // After each poll, while tasks remain: how many are pending and how many running.
  std::function<void(std::size_t pending, std::size_t running)> on_poll;
};

// The array job script for `jobs`: task i runs `program jobs[i].args...` with its stdout
// and stderr in jobs[i]'s paths and `env` ("NAME=value") exported, forwards SIGTERM/SIGINT
// from Slurm to it (scancel --batch), and writes "<exit code> <start> <end>" (epoch
// seconds) to task-<i>.exit in the work folder. `parallel` <= 0: no concurrency limit.
std::string slurm_array_script(const std::string& program, const std::vector<Job>& jobs,
                               int parallel, const std::vector<std::string>& env,
                               const SlurmOptions& options);

// Where slurm_array_script's files go.
std::string slurm_script_path(const SlurmOptions& options);                 // <work_dir>/job.sbatch
std::string slurm_task_log(const SlurmOptions& options, std::size_t task);  // task-<i>.log
std::string slurm_task_exit(const SlurmOptions& options, std::size_t task);  // task-<i>.exit

// Writes the script (clearing the work folder's exit files and logs of an earlier job),
// submits it with sbatch (unless dry_run: then every result stays not started) and waits
// until every task has ended, calling on_done(index, result) as each one does. A task that
// leaves the queue without an exit file (cancelled, out of time or memory, node failure)
// fails with an error naming its Slurm log. `stop` as in run_jobs: once it holds a signal
// number, pending tasks are cancelled and running ones get SIGTERM (their lgt then writes
// what it has done), and the call still waits for them. Throws lgt::InputError when sbatch
// refuses the job (its message), lgt::Error when squeue keeps failing.
std::vector<JobResult> run_jobs_slurm(
    const std::string& program, const std::vector<Job>& jobs, int parallel,
    const std::function<void(std::size_t, const JobResult&)>& on_done, const std::atomic<int>* stop,
    const std::vector<std::string>& env, const SlurmOptions& options);

// Single-quoted for bash (for scripts and for the commands lgt prints).
std::string shell_quote(const std::string& s);

}  // namespace lgt::scenarios
